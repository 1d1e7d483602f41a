// Inverse dynamics of the 3PTT-2R per trajectory point: pkm's fixed-size Kane path (one and
// two threads) against a straightforward baseline in the same run (dynamic-size Eigen: form
// every body's Jacobians as MatrixXd, assemble M and the bias force, solve J_a^T tau = Q by LU).
// Goal (issue 3): >= 1 million points per second on two cores.
// And the generic path of any format-1 machine on machines/3ptt-2r.yaml (pkm/dynamics/machine.hpp:
// loop closure warm-started along the path, the velocity and acceleration closure, Kane's sums
// over the file's bodies), whole and without the closure. Goal (the dynamics issue): within 3x of
// the dedicated model, and >= 0.5 M points/s on two cores.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <Eigen/Dense>
#include <cmath>
#include <ctime>
#include <vector>

#include "pkm/dynamics/machine.hpp"
#include "pkm/machines/ptt3_2r/dynamics.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"

namespace {

namespace ptt = pkm::machines::ptt3_2r;

// CPU time of the whole process (all threads), s.
double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Counters: wall-clock rate, and the core time per point summed over all threads, which gives
// the rate two otherwise idle cores would reach (the wall rate suffers when the machine is shared).
void set_counters(benchmark::State& state, std::size_t n, double cpu_s) {
  const double pts = static_cast<double>(n) * static_cast<double>(state.iterations());
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["core_ns_per_point"] = 1e9 * cpu_s / pts;
  state.counters["points_per_s_2_idle_cores"] = 2.0 * pts / cpu_s;
}
using ptt::Vec5;

struct Point {
  Vec5 x, xd, xdd;
  pkm::Vec3 F;
};

// A spiral with varying height and head angles over the workspace disc.
const std::vector<Point>& points() {
  static const std::vector<Point> pts = [] {
    std::vector<Point> p(100000);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double t = 1e-3 * static_cast<double>(i), r = 20 + 2.2 * t, w = 1.1;
      auto& q = p[i];
      q.x << r * std::cos(w * t), r * std::sin(w * t), 500 + 30 * std::sin(0.5 * t), w * t, 0.4 * std::sin(0.3 * t);
      q.xd << 2.2 * std::cos(w * t) - r * w * std::sin(w * t), 2.2 * std::sin(w * t) + r * w * std::cos(w * t),
          15 * std::cos(0.5 * t), w, 0.12 * std::cos(0.3 * t);
      q.xdd << -2 * 2.2 * w * std::sin(w * t) - r * w * w * std::cos(w * t),
          2 * 2.2 * w * std::cos(w * t) - r * w * w * std::sin(w * t), -7.5 * std::sin(0.5 * t), 0,
          -0.036 * std::sin(0.3 * t);
      q.F << 12 * std::cos(w * t), 12 * std::sin(w * t), 27.5;
    }
    return p;
  }();
  return pts;
}

// Baseline: the same physics written the plain way, with dynamic-size matrices.
Eigen::VectorXd baseline_point(const ptt::Model& m, const ptt::Bodies& bodies, const Point& pt) {
  const ptt::Kinematics k = ptt::inverse_kinematics(m, pt.x);
  ptt::Motions mo;
  ptt::body_motions(m, k, pt.xd, mo);
  const Eigen::VectorXd u = pt.xd, ud = pt.xdd;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(5, 5);
  Eigen::VectorXd bias = Eigen::VectorXd::Zero(5), grav = Eigen::VectorXd::Zero(5);
  for (std::size_t b = 0; b < ptt::kBodies; ++b) {
    const Eigen::MatrixXd Jv = mo[b].Jv, Jw = mo[b].Jw;
    const Eigen::MatrixXd Iw = mo[b].R * bodies[b].inertia * mo[b].R.transpose();
    M += bodies[b].mass * Jv.transpose() * Jv + Jw.transpose() * Iw * Jw;
    const Eigen::Vector3d w = Jw * u;
    bias += Jv.transpose() * (bodies[b].mass * mo[b].a_bias) +
            Jw.transpose() * (Iw * mo[b].alpha_bias + w.cross(Eigen::Vector3d(Iw * w)));
    grav += Jv.transpose() * (bodies[b].mass * m.gravity);
  }
  const Eigen::MatrixXd Jtip = k.J_tip;
  const Eigen::VectorXd Q = M * ud + bias - grav - Jtip.transpose() * pt.F;
  Eigen::MatrixXd Ja = Eigen::MatrixXd::Identity(5, 5);
  Ja.topLeftCorner(3, 3) = k.J;
  return Ja.transpose().partialPivLu().solve(Q);
}

void BM_baseline_dynamic_eigen(benchmark::State& state) {
  const ptt::Model m = ptt::Model::defaults();
  const ptt::Bodies bodies = ptt::bodies(m);
  const auto& pts = points();
  const double c0 = process_cpu_s();
  for (auto _ : state) {
    double acc = 0;
    for (const auto& p : pts) acc += baseline_point(m, bodies, p)(0);
    benchmark::DoNotOptimize(acc);
  }
  set_counters(state, pts.size(), process_cpu_s() - c0);
}

void BM_pkm_fixed_size(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const ptt::Model m = ptt::Model::defaults();
  const ptt::Bodies bodies = ptt::bodies(m);
  const auto& pts = points();
  const long n = static_cast<long>(pts.size());
  std::vector<double> out(pts.size());
  const double c0 = process_cpu_s();
  for (auto _ : state) {
#pragma omp parallel num_threads(threads)
    {
      ptt::Motions work;
      ptt::Effort e;
#pragma omp for schedule(static)
      for (long i = 0; i < n; ++i) {
        const auto& p = pts[static_cast<std::size_t>(i)];
        const ptt::Kinematics k = ptt::inverse_kinematics(m, p.x);
        ptt::inverse_dynamics(m, bodies, k, p.xd, p.xdd, p.F, work, e);
        out[static_cast<std::size_t>(i)] = e.total(0);
      }
    }
    benchmark::DoNotOptimize(out.data());
  }
  set_counters(state, pts.size(), process_cpu_s() - c0);
}

// The generic path: close_loops (warm start), task_terms, efforts. With closure = false the
// closure is skipped and every point reuses the configuration of the first: the rates and Kane
// part alone.
void generic(benchmark::State& state, bool closure) {
  const int threads = static_cast<int>(state.range(0));
  const auto res = pkm::machines::resolve("3ptt-2r");
  const pkm::mechanism::Machine& m = res.machine;
  const pkm::dynamics::MachineModel model = pkm::dynamics::dynamics_model(m);
  const auto& pts = points();
  const long n = static_cast<long>(pts.size());
  std::vector<double> out(pts.size());
  const double c0 = process_cpu_s();
  for (auto _ : state) {
#pragma omp parallel num_threads(threads)
    {
      pkm::mechanism::PoseData d;
      pkm::mechanism::reset_to_home(m, d);
      pkm::dynamics::Workspace ws;
      pkm::dynamics::reset(m, model, d, ws);
      pkm::dynamics::Efforts e;
      std::vector<double> x(5);
      const auto& p0 = pts[0];
      for (int c = 0; c < 5; ++c) x[static_cast<std::size_t>(c)] = p0.x(c);
      pkm::mechanism::close_loops(m, x, d);
      pkm::Vec6 W = pkm::Vec6::Zero();
#pragma omp for schedule(static)
      for (long i = 0; i < n; ++i) {
        const auto& p = pts[static_cast<std::size_t>(i)];
        if (closure) {
          for (int c = 0; c < 5; ++c) x[static_cast<std::size_t>(c)] = p.x(c);
          pkm::mechanism::close_loops(m, x, d);
        }
        W.head<3>() = p.F;
        pkm::dynamics::task_terms(m, model, d, p.xd.data(), p.xdd.data(), W, ws);
        pkm::dynamics::efforts(model, ws, e);
        out[static_cast<std::size_t>(i)] = e.total(0);
      }
    }
    benchmark::DoNotOptimize(out.data());
  }
  set_counters(state, pts.size(), process_cpu_s() - c0);
}
void BM_generic_format1(benchmark::State& state) { generic(state, true); }
void BM_generic_format1_without_closure(benchmark::State& state) { generic(state, false); }

}  // namespace

BENCHMARK(BM_generic_format1)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_generic_format1_without_closure)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_baseline_dynamic_eigen)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_pkm_fixed_size)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
