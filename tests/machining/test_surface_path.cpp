// Machining benchmark of seed 001, machine-independent parts: surface, spiral time law, tool state,
// cutting force.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pkm/core/error.hpp"
#include "pkm/machining/cases.hpp"
#include "support/near.hpp"

using namespace pkm;
using namespace pkm::machining;

namespace {
const EvenAsphere kSurf = EvenAsphere::benchmark();
}

// sag', sag'', sag''' against central differences; the slope and normal against differences of z(x, y).
TEST(Asphere, DerivativesMatchFiniteDifferences) {
  kSurf.validate();
  const double h = 1e-4;
  for (double r : {0.0, 1.0, 17.3, 50.0, 81.2, 100.0}) {
    SCOPED_TRACE(testing::Message() << "r = " << r);
    const SagDerivs d = sag(kSurf, r), dp = sag(kSurf, r + h), dm = sag(kSurf, std::abs(r - h));
    if (r > 0) {
      EXPECT_NEAR(d.s1, (dp.s - dm.s) / (2 * h), 1e-7);
      EXPECT_NEAR(d.s2, (dp.s1 - dm.s1) / (2 * h), 1e-7);
      EXPECT_NEAR(d.s3, (dp.s2 - dm.s2) / (2 * h), 1e-7);
    }
  }
  // Vertex curvature 1/400 mm and the sag at the aperture (closed form).
  EXPECT_NEAR(sag(kSurf, 0).s2, 1.0 / 400.0, 1e-15);
  const double c = 1.0 / 400, r = 100;
  EXPECT_NEAR(sag(kSurf, r).s, c * r * r / (1 + std::sqrt(1 + 0.5 * c * c * r * r)) + 2e-9 * std::pow(r, 4), 1e-12);
}

TEST(Asphere, SlopeAndNormalMatchFiniteDifferences) {
  const double h = 1e-5;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {30.0, -12.0}, {-70.0, 65.0}, {0.0, 99.0}}) {
    SCOPED_TRACE(testing::Message() << "(x, y) = " << x << ", " << y);
    const Eigen::Vector2d g = slope(kSurf, x, y);
    const double gx = (height(kSurf, x + h, y) - height(kSurf, x - h, y)) / (2 * h);
    const double gy = (height(kSurf, x, y + h) - height(kSurf, x, y - h)) / (2 * h);
    EXPECT_NEAR(g.x(), gx, 1e-7);
    EXPECT_NEAR(g.y(), gy, 1e-7);
    const Vec3 n = normal(kSurf, x, y);
    EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    EXPECT_GT(n.z(), 0);
    // Normal is orthogonal to both surface tangents (1, 0, gx) and (0, 1, gy).
    EXPECT_NEAR(n.dot(Vec3(1, 0, gx)), 0, 1e-7);
    EXPECT_NEAR(n.dot(Vec3(0, 1, gy)), 0, 1e-7);
  }
}

TEST(Asphere, RejectsBadParameters) {
  EvenAsphere s;
  s.radius_of_curvature = -1;
  EXPECT_THROW(s.validate(), InvalidInput);
  s = EvenAsphere{};
  s.conic = 10;  // (1 + k) c^2 r^2 > 1 at r = 100: undefined
  s.radius_of_curvature = 50;
  EXPECT_THROW(s.validate(), InvalidInput);
}

TEST(Spiral, ReachesEndRadiusWithPitch5mm) {
  for (const auto& name : case_names()) {
    SCOPED_TRACE(name);
    const MachiningCase mc = named_case(name);
    const auto pts = sample_spiral(mc.law);
    ASSERT_GT(pts.size(), 100u);
    EXPECT_NEAR(pts.back().r, 100.0, 1e-9);
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) ASSERT_LT(pts[k].r, 100.0);
    // Samples every 10 ms except the exact end.
    EXPECT_NEAR(pts[1].t - pts[0].t, 0.01, 1e-15);
    EXPECT_LE(pts.back().t - pts[pts.size() - 2].t, 0.01 + 1e-12);
    // Pitch: r grows by 5 mm per turn of psi.
    EXPECT_NEAR(mc.law.b() * 2 * std::numbers::pi, 5.0, 1e-14);
    EXPECT_NEAR(pts.back().psi / (2 * std::numbers::pi), 20.0, 1e-9);  // 100 mm / 5 mm
  }
}

// The integrated psi agrees with the closed-form time after the ramp: t(psi) - t(psi1) =
// (1 / v_f) int sqrt(b^2 psi^2 + a^2) dpsi.
TEST(Spiral, RK4MatchesClosedFormTime) {
  const MachiningCase mc = named_case("nominal");
  const auto pts = sample_spiral(mc.law);
  const double b = mc.law.b(), a = mc.law.feed / mc.law.c_rate_max;
  auto F = [&](double psi) {
    const double r = b * psi, q = std::sqrt(r * r + a * a);
    return (0.5 * r * q + 0.5 * a * a * std::log(r + q)) / (b * mc.law.feed);
  };
  const auto& p1 = pts[200];  // t = 2 s, after the ramp
  const auto& p2 = pts.back();
  EXPECT_NEAR(p2.t - p1.t, F(p2.psi) - F(p1.psi), 1e-9);
}

TEST(Spiral, FeedAndCRate) {
  for (const auto& name : case_names()) {
    SCOPED_TRACE(name);
    const MachiningCase mc = named_case(name);
    const auto pts = sample_spiral(mc.law);
    const double vf = mc.law.feed, a = vf / mc.law.c_rate_max;
    for (const auto& p : pts) {
      ASSERT_LE(p.psi_dot, mc.law.c_rate_max * (1 + 1e-12));
      ASSERT_GE(p.psi_dot, 0);
      if (p.t >= mc.law.ramp_time) {
        // Plan feed: psi_dot sqrt(r^2 + b^2) = v_f sqrt(r^2 + b^2) / sqrt(r^2 + a^2) -> v_f.
        const double plan = p.psi_dot * std::hypot(p.r, mc.law.b());
        ASSERT_NEAR(plan, vf * std::hypot(p.r, mc.law.b()) / std::hypot(p.r, a), 1e-9 * vf);
      }
    }
    // Away from the pole (r >> a) the plan feed tends to v_f: check the limit of the law.
    PathPoint far = evaluate_law(mc.law, 10.0, 1e6 / mc.law.b());
    EXPECT_NEAR(far.psi_dot * far.r, vf, 1e-4 * vf);
    // Near the pole the C rate is the limit.
    PathPoint pole = evaluate_law(mc.law, 10.0, 0.0);
    EXPECT_NEAR(pole.psi_dot, mc.law.c_rate_max, 1e-12);
  }
}

TEST(Spiral, QuinticRamp) {
  double s, sd;
  ramp(0.0, 1.0, s, sd);
  EXPECT_EQ(s, 0);
  ramp(0.5, 1.0, s, sd);
  EXPECT_NEAR(s, 0.5, 1e-15);
  EXPECT_NEAR(sd, 30 * 0.0625, 1e-14);
  ramp(1.0, 1.0, s, sd);
  EXPECT_EQ(s, 1);
  EXPECT_EQ(sd, 0);
}

// psi_dot and psi_ddot from the law match differences of the integrated psi samples (central
// differences over 10 ms: error psi''' h^2 / 6, up to ~3e-4 rad/s inside the ramp of the fast case).
TEST(Spiral, RatesConsistentWithSamples) {
  const MachiningCase mc = named_case("fast");
  const auto pts = sample_spiral(mc.law);
  for (std::size_t k : {30u, 80u, 150u, 1000u, 4000u}) {
    const double h = pts[k + 1].t - pts[k].t;
    EXPECT_NEAR(pts[k].psi_dot, (pts[k + 1].psi - pts[k - 1].psi) / (2 * h), 1e-3 * (1 + pts[k].psi_dot));
    EXPECT_NEAR(pts[k].psi_ddot, (pts[k + 1].psi_dot - pts[k - 1].psi_dot) / (2 * h),
                1e-2 * (1 + std::abs(pts[k].psi_ddot)));
  }
}

TEST(ToolState, TipOnSurfaceAndDerivativesConsistent) {
  for (const auto& name : case_names()) {
    SCOPED_TRACE(name);
    const MachiningCase mc = named_case(name);
    const auto pts = sample_spiral(mc.law);
    for (std::size_t k = 1; k + 1 < pts.size(); k += 97) {
      const ToolState ts = tool_state(mc.surface, mc.law, pts[k], mc.axes);
      ASSERT_NEAR(ts.p_tip.z(), height(mc.surface, ts.p_tip.x(), ts.p_tip.y()), 1e-12);
      ASSERT_NEAR(ts.v_tip.dot(ts.n), 0, 1e-9 * (1 + ts.v_tip.norm()));  // velocity in the tangent plane
      // Analytic time derivatives against the law evaluated at t +- h along the exact ODE (psi +- h psi_dot ...).
      const double h = 1e-5;
      auto at = [&](double dt) {
        const auto& p = pts[k];
        const double psi = p.psi + p.psi_dot * dt + 0.5 * p.psi_ddot * dt * dt;
        return tool_state(mc.surface, mc.law, evaluate_law(mc.law, p.t + dt, psi), mc.axes);
      };
      const ToolState tp = at(h), tm = at(-h);
      EXPECT_TRUE(test::near_rel(Vec3((tp.p_tip - tm.p_tip) / (2 * h)), ts.v_tip, 1e-6, 1e-6));
      EXPECT_TRUE(test::near_rel(Vec3((tp.v_tip - tm.v_tip) / (2 * h)), ts.a_tip, 1e-4, 1e-4));
      EXPECT_TRUE(test::near_rel(Eigen::Vector2d((tp.th - tm.th) / (2 * h)), ts.th_dot, 1e-6, 1e-8));
      EXPECT_TRUE(test::near_rel(Eigen::Vector2d((tp.th_dot - tm.th_dot) / (2 * h)), ts.th_ddot, 1e-4, 1e-6));
      if (mc.axes == ToolAxes::five_axis) {
        // Tool along the normal: R2 e_z = Rz(th1) Rx(th2) e_z.
        const Mat3 R2 = (Eigen::AngleAxisd(ts.th(0), Vec3::UnitZ()) * Eigen::AngleAxisd(ts.th(1), Vec3::UnitX()))
                            .toRotationMatrix();
        EXPECT_TRUE(test::near_rel(Vec3(R2.col(2)), ts.n, 1e-12, 1e-12));
      } else {
        EXPECT_EQ(ts.th.norm(), 0.0);
      }
    }
  }
}

TEST(CuttingForce, MagnitudeAndSplit) {
  const MachiningCase mc = named_case("nominal");
  mc.force.validate();
  const auto pts = sample_spiral(mc.law);
  for (std::size_t k : std::vector<std::size_t>{10, 50, 100, 500, 5000, pts.size() - 1}) {
    const ToolState ts = tool_state(mc.surface, mc.law, pts[k], mc.axes);
    const CuttingForce f = cutting_force(mc.force, pts[k].t, pts[k].sigma, ts);
    SCOPED_TRACE(testing::Message() << "t = " << pts[k].t);
    EXPECT_NEAR(f.total.norm(), 30.0 * pts[k].sigma, 1e-12);
    EXPECT_NEAR(f.tangential.norm(), 12.0 * pts[k].sigma, 1e-12);
    EXPECT_NEAR(f.normal.norm(), std::sqrt(30.0 * 30.0 - 144.0) * pts[k].sigma, 1e-12);
    EXPECT_NEAR(f.normal.normalized().dot(ts.n), 1.0, 1e-12);
    // Tangential part opposes the tool-tip velocity.
    EXPECT_NEAR(f.tangential.normalized().dot(ts.v_tip.normalized()), -1.0, 1e-9);
  }
}

TEST(CuttingForce, RippleAtToothPassingFrequency) {
  MachiningCase mc = named_case("nominal");
  mc.force.ripple = 0.2;
  mc.force.validate();
  EXPECT_NEAR(mc.force.tooth_frequency(), 800.0 / 60.0 * 2, 1e-12);
  const auto pts = sample_spiral(mc.law);
  const ToolState ts = tool_state(mc.surface, mc.law, pts[300], mc.axes);
  const double t_quarter = 0.25 / mc.force.tooth_frequency();
  EXPECT_NEAR(cutting_force(mc.force, t_quarter, 1.0, ts).total.norm(), 36.0, 1e-9);
  EXPECT_NEAR(cutting_force(mc.force, 3 * t_quarter, 1.0, ts).total.norm(), 24.0, 1e-9);
  mc.force.ripple = 1.5;
  EXPECT_THROW(mc.force.validate(), InvalidInput);
}

TEST(Cases, NamesAndBadName) {
  EXPECT_NEAR(named_case("fast").law.feed, 200.0, 1e-12);
  EXPECT_NEAR(named_case("fast").law.c_rate_max, 3.0, 0);
  EXPECT_EQ(named_case("3axis").axes, ToolAxes::three_axis);
  EXPECT_THROW(named_case("slow"), InvalidInput);
}
