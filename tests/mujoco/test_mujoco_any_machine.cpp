// The dynamics of any format-1 machine (dynamics/machine.hpp) against MuJoCo on the gallery
// machines with masses: the machine written as MJCF (io/mjcf.hpp), pkm's closed state (joint
// values, rates, accelerations) set into MuJoCo, which must find its own loop-closing welds
// satisfied at position, velocity and acceleration level (an independent check of pkm's
// closure and rates); then the efforts from MuJoCo's mass matrix, bias forces (gravity,
// Coriolis, centrifugal), weld Jacobian and tool Jacobian by a solve of
//   M qacc + qfrc_bias = S^T tau + J_eq^T lambda + J_tool^T W
// against pkm's. docs/mujoco-check.md.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "pkm/core/units.hpp"
#include "pkm/dynamics/machine.hpp"
#include "pkm/io/mjcf.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
#include "load_mjcf.hpp"
#include "support/tolerances.hpp"

namespace {

using namespace pkm;
namespace mech = pkm::mechanism;
namespace dyn = pkm::dynamics;
using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using VecX = Eigen::VectorXd;
constexpr double kM = 1e-3;  // mm -> m

struct Mj {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  explicit Mj(const std::string& xml) {
    m = test::load_mjcf(xml);
    d = mj_makeData(m);
  }
  ~Mj() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  Mj(const Mj&) = delete;
  Mj& operator=(const Mj&) = delete;
  int joint(const std::string& n) const {
    const int i = mj_name2id(m, mjOBJ_JOINT, n.c_str());
    if (i < 0) throw std::runtime_error("no joint " + n);
    return i;
  }
  int body(const std::string& n) const {
    const int i = mj_name2id(m, mjOBJ_BODY, n.c_str());
    if (i < 0) throw std::runtime_error("no body " + n);
    return i;
  }
};

Eigen::Quaterniond quat(const Mat3& R) { return Eigen::Quaterniond(R).normalized(); }

/// pkm's closed state in MuJoCo's coordinates.
void set_state(const mech::Machine& m, const mech::PoseData& d, const mech::Rates& r, const VecX& xd, const VecX& xdd,
               Mj& mj, VecX& qvel, VecX& qacc) {
  const VecX ud = r.U * xdd + r.u_dot_bias;
  qvel.setZero(mj.m->nv);
  qacc.setZero(mj.m->nv);
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const auto& L = m.limbs[i];
    for (std::size_t j = 0; j < L.joints.size(); ++j) {
      const auto& J = L.joints[j];
      const int f0 = r.freedom_start[static_cast<std::size_t>(r.joint_start[i]) + j];
      const int local = f0 - r.freedom_start[static_cast<std::size_t>(r.joint_start[i])];
      const double* q = &d.q[i][static_cast<std::size_t>(local)];
      if (J.type == mech::JointType::S) {
        const int jid = mj.joint(J.name);
        const Vec3 s(q[0], q[1], q[2]);
        const Mat3 Rs = s.norm() > 0 ? Mat3(Eigen::AngleAxisd(s.norm(), s.normalized())) : Mat3::Identity();
        const Eigen::Quaterniond qq = quat(Rs);
        double* qp = mj.d->qpos + mj.m->jnt_qposadr[jid];
        qp[0] = qq.w(), qp[1] = qq.x(), qp[2] = qq.y(), qp[3] = qq.z();
        const int v = mj.m->jnt_dofadr[jid];
        qvel.segment<3>(v) = Rs.transpose() * r.u.segment<3>(f0);
        qacc.segment<3>(v) = Rs.transpose() * ud.segment<3>(f0);
        continue;
      }
      for (int k = 0; k < mech::freedoms(J.type); ++k) {
        const int jid = mj.joint(io::mjcf_joint_name(J, k));
        const bool slide = mj.m->jnt_type[jid] == mjJNT_SLIDE;
        const double s = slide ? kM : 1.0;
        mj.d->qpos[mj.m->jnt_qposadr[jid]] = q[k] * s;
        qvel(mj.m->jnt_dofadr[jid]) = r.u(f0 + k) * s;
        qacc(mj.m->jnt_dofadr[jid]) = ud(f0 + k) * s;
      }
    }
  }
  // the platform: free joint at the motion of B's origin
  const int fj = mj.joint("platform");
  const Mat3& R = r.platform_placement.R;
  const Vec3 t = r.platform_placement.t;
  const Vec6 V = r.platform * xd, A = r.platform * xdd + r.platform_acc_bias;
  const Vec3 w = V.tail<3>(), vo = V.head<3>() + w.cross(t);
  const Vec3 ao = A.head<3>() + A.tail<3>().cross(t) + w.cross(vo);
  double* qp = mj.d->qpos + mj.m->jnt_qposadr[fj];
  const Eigen::Quaterniond qq = quat(R);
  for (int c = 0; c < 3; ++c) qp[c] = t(c) * kM;
  qp[3] = qq.w(), qp[4] = qq.x(), qp[5] = qq.y(), qp[6] = qq.z();
  const int v = mj.m->jnt_dofadr[fj];
  qvel.segment<3>(v) = vo * kM;
  qvel.segment<3>(v + 3) = R.transpose() * w;
  qacc.segment<3>(v) = ao * kM;
  qacc.segment<3>(v + 3) = R.transpose() * A.tail<3>();
  for (std::size_t j = 0; j < m.head.joints.size(); ++j) {
    const int jid = mj.joint(m.head.joints[j].name);
    const double s = mj.m->jnt_type[jid] == mjJNT_SLIDE ? kM : 1.0;
    const int tj = r.head_task[j];
    mj.d->qpos[mj.m->jnt_qposadr[jid]] = d.head[j] * s;
    qvel(mj.m->jnt_dofadr[jid]) = xd(tj) * s;
    qacc(mj.m->jnt_dofadr[jid]) = xdd(tj) * s;
  }
}

struct Worst {
  double pos = 0, vel = 0, acc = 0, effort = 0;
};

/// One state of machine `name`: pkm's efforts against MuJoCo's; updates `w`.
void check_state(const mech::Machine& m, Mj& mj, std::mt19937& g, Worst& w, const std::string& name) {
  const dyn::MachineModel model = dyn::dynamics_model(m);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double L = mech::machine_size(m);
  const int k = model.k;
  std::vector<double> x;
  VecX xd(k), xdd(k);
  for (int c = 0; c < k; ++c) {
    const auto& t = m.task[static_cast<std::size_t>(c)];
    const double home = t.pose_index >= 0 ? m.home(t.pose_index) : 0.0;
    const double mid = t.has_range ? 0.5 * (t.min + t.max) : home, half = t.has_range ? 0.5 * (t.max - t.min) : 0.05 * L;
    x.push_back(mid + 0.5 * half * u(g));
    xd(c) = u(g) * (t.angular ? 0.5 : 0.2 * L);
    xdd(c) = u(g) * (t.angular ? 2.0 : 0.5 * L);
  }
  Vec6 W;
  W << 40 * u(g), 40 * u(g), 40 * u(g), 2e3 * u(g), 2e3 * u(g), 2e3 * u(g);  // N, N*mm
  mech::PoseData d;
  mech::reset_to_home(m, d);
  const PoseStatus st = mech::close_loops(m, x, d);
  ASSERT_TRUE(st == PoseStatus::ok || st == PoseStatus::ill_conditioned) << name << ": " << d.message;
  d.status = PoseStatus::ok;
  dyn::Workspace ws;
  dyn::reset(m, model, d, ws);
  ASSERT_EQ(dyn::task_terms(m, model, d, xd.data(), xdd.data(), W, ws), PoseStatus::ok);
  dyn::Efforts e;
  dyn::efforts(model, ws, e);

  VecX qvel, qacc;
  set_state(m, d, ws.rates, xd, xdd, mj, qvel, qacc);
  mjModel* mm = mj.m;
  mjData* md = mj.d;
  const int nv = mm->nv;
  mj_fwdPosition(mm, md);
  ASSERT_EQ(md->nefc, md->ne) << name;
  const VecX pos = Eigen::Map<const VecX>(md->efc_pos, md->ne);
  const MatX Jeq = Eigen::Map<const MatX>(md->efc_J, md->ne, nv);
  w.pos = std::max(w.pos, pos.cwiseAbs().maxCoeff() / (L * kM));
  w.vel = std::max(w.vel, (Jeq * qvel).cwiseAbs().maxCoeff() / (qvel.cwiseAbs().maxCoeff() + 1e-300));
  Eigen::Map<VecX>(md->qvel, nv) = qvel;
  mj_fwdVelocity(mm, md);
  Eigen::Map<VecX>(md->qacc, nv) = qacc;
  mj_rnePostConstraint(mm, md);
  // welded bodies move together: their accelerations at the (common) body frame origin agree
  const int pb = mj.body("platform");
  double acc_scale = qacc.cwiseAbs().maxCoeff();
  for (const auto& limb : m.limbs) {
    const int b = mj.body(io::mjcf_body_name(limb.name, limb.joints.back()));
    mjtNum a1[6], a2[6];
    mj_objectAcceleration(mm, md, mjOBJ_XBODY, b, a1, 0);
    mj_objectAcceleration(mm, md, mjOBJ_XBODY, pb, a2, 0);
    for (int c = 0; c < 6; ++c) w.acc = std::max(w.acc, std::abs(a1[c] - a2[c]) / acc_scale);
  }
  // efforts
  MatX M(nv, nv);
  mj_fullM(mm, M.data(), md->qM);
  const VecX bias = Eigen::Map<const VecX>(md->qfrc_bias, nv);
  const MatX S = Eigen::Map<const MatX>(md->actuator_moment, mm->nu, nv);
  const int tool_body = m.head.present() ? mj.body(io::mjcf_body_name("head", m.head.joints.back())) : pb;
  const int site = mj_name2id(mm, mjOBJ_SITE, "tool");
  MatX Jp(3, nv), Jr(3, nv);
  mj_jac(mm, md, Jp.data(), Jr.data(), md->site_xpos + 3 * site, tool_body);
  const VecX b = M * qacc + bias - Jp.transpose() * Vec3(W.head<3>()) - Jr.transpose() * Vec3(W.tail<3>() * 1e-3);
  MatX A(nv, mm->nu + md->ne);
  A << S.transpose(), Jeq.transpose();
  const Eigen::CompleteOrthogonalDecomposition<MatX> cod(A);
  const VecX z = cod.solve(b);
  ASSERT_LT((A * z - b).norm(), 1e-9 * b.norm()) << name << ": MuJoCo's equations have no solution";
  // MuJoCo's motors are in file order (limb actuators, then head), as pkm's efforts
  double worst = 0;
  for (int a = 0; a < k; ++a) {
    const double mj_tau = z(a) * (model.actuators[static_cast<std::size_t>(a)].angular ? units::N_m : 1.0);
    const double scale = e.total.cwiseAbs().maxCoeff();
    worst = std::max(worst, std::abs(mj_tau - e.total(a)) / scale);
  }
  w.effort = std::max(w.effort, worst);
  EXPECT_LT(worst, 1e4 * test::tol::eps) << name << ": pkm " << e.total.transpose();
}

}  // namespace

TEST(MujocoAnyMachine, GalleryMachinesWithMassesGiveMuJoCosEfforts) {
  std::mt19937 g(17);
  // four gallery machines and a file a new user wrote from the docs (a 3-UPU tripod with masses)
  const std::string user = std::string(PKM_TEST_DATA_DIR) + "/new_user_3upu_masses.yaml";
  for (const std::string name : {"3ptt-2r", "stewart", "tricept", "3-prs", user.c_str()}) {
    const mech::Machine m = machines::resolve(name).machine;
    io::MjcfOptions opt;
    opt.point_inertia = 1e-14;  // negligible next to every real body (MuJoCo needs > 1e-15)
    opt.point_mass = 1e-14;
    opt.visuals = false;
    Mj mj(io::to_mjcf(m, opt));
    Worst w;
    for (int s = 0; s < 5; ++s) check_state(m, mj, g, w, name);
    std::printf("%-8s closure: position %.2g (of the machine size), velocity %.2g, acceleration %.2g; efforts %.2g\n", m.name.c_str(),
                w.pos, w.vel, w.acc, w.effort);
    EXPECT_LT(w.pos, 1e3 * test::tol::eps) << name;  // round-off (measured below 1.2e-15)
    EXPECT_LT(w.vel, 1e3 * test::tol::eps) << name;
    EXPECT_LT(w.acc, 1e4 * test::tol::eps) << name;  // measured below 2.2e-14
  }
}

TEST(MujocoAnyMachine, AMachineWithoutMassesIsRefused) {
  EXPECT_THROW(io::to_mjcf(machines::resolve("2upr-pru").machine), InvalidInput);
}

TEST(MujocoAnyMachine, TheReferenceKeyframeIsAClosedPose) {
  // the keyframe written at a pose away from home: MuJoCo finds its welds satisfied there
  for (const char* name : {"3ptt-2r", "stewart", "tricept"}) {
    const mech::Machine m = machines::resolve(name).machine;
    io::MjcfOptions opt;
    opt.visuals = false;
    for (const auto& t : m.task) {
      const double home = t.pose_index >= 0 ? m.home(t.pose_index) : 0.0;
      opt.keyframe.push_back(t.has_range ? home + 0.3 * (t.max - home) : home);
    }
    Mj mj(io::to_mjcf(m, opt));
    ASSERT_EQ(mj.m->nkey, 1) << name;
    mj_resetDataKeyframe(mj.m, mj.d, 0);
    mj_fwdPosition(mj.m, mj.d);
    const VecX pos = Eigen::Map<const VecX>(mj.d->efc_pos, mj.d->ne);
    EXPECT_LT(pos.cwiseAbs().maxCoeff(), 1e3 * test::tol::eps * mech::machine_size(m) * kM) << name;
    // and it is not home
    double moved = 0;
    for (int i = 0; i < mj.m->nq; ++i) moved = std::max(moved, std::abs(mj.d->qpos[i] - mj.m->qpos0[i]));
    EXPECT_GT(moved, 1e-3) << name;
  }
}
