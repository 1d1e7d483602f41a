#pragma once
/// \file Kinematics of the 3PTT-2R (seed 001, eq. 3 with the note's plan offset R_eff).
///
/// Task state x = [x, y, z, th1, th2]: platform centre p (mm, world frame, z up) and the C
/// and A head angles (rad). Actuator coordinates q = [s1, s2, s3, th1, th2]: saddle heights
/// (mm along e_z) and the same head angles. The link vector of leg i is
/// d_i = B_i - A_i = (R_eff u_i - p_xy) + (s_i - z) e_z with |d_i| = L (eq. 3); the branch
/// used is the platform below the saddles: s_i = z + sqrt(L^2 - |p_xy - R_eff u_i|^2).
#include <array>
#include <string>

#include "pkm/core/error.hpp"
#include "pkm/machines/ptt3_2r/model.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::machines::ptt3_2r {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Mat35 = Eigen::Matrix<double, 3, 5>;

/// Hooke-joint angles of one link (both links of a leg are parallel and share them).
/// Upper joint (saddle): first axis t_i fixed in the saddle, angle alpha; second axis
/// a2 = cos(alpha) u_i - sin(alpha) e_z fixed in the link, angle beta. Link rotation
/// R_link = Q_i Ry(alpha) Rx(beta), Q_i = [u_i t_i e_z], link axis = R_link e_z = n_i.
/// Lower joint (platform, which only translates): angles (-beta about a2, -alpha about t_i).
struct HookeAngles {
  double alpha = 0;  ///< rotation about t_i, rad: n_i = (sin a cos b) u_i - (sin b) t_i + (cos a cos b) e_z
  double beta = 0;   ///< rotation about the link-fixed second axis, rad
  double bend = 0;   ///< bend angle of the joint = tilt of the link from e_z = acos(cos a cos b), rad
};

/// Per-pose kinematic data (world frame, mm, rad). Filled by inverse_kinematics().
struct Kinematics {
  PoseStatus status = PoseStatus::ok;
  std::string message;          ///< empty when ok; otherwise names the leg/limit and the values
  Vec5 x = Vec5::Zero();        ///< task position [x y z th1 th2]
  Vec3 p = Vec3::Zero();        ///< platform centre, mm
  Vec3 s = Vec3::Zero();        ///< saddle heights s_i, mm (eq. 3, lower branch)
  std::array<Vec3, 3> u;        ///< outward unit vectors u_i of the screws (copied from the model)
  std::array<Vec3, 3> t;        ///< tangents t_i = e_z x u_i
  std::array<Vec3, 3> B;        ///< saddle joint centres (R_s - e_s) u_i + s_i e_z (leg centre line)
  std::array<Vec3, 3> A;        ///< platform joint centres p + r_p u_i (leg centre line)
  std::array<Vec3, 3> d;        ///< link vectors B_i - A_i, |d_i| = L
  std::array<Vec3, 3> n;        ///< unit link directions d_i / L (from platform up to saddle)
  std::array<HookeAngles, 3> hooke;  ///< Hooke angles of leg i (both links)
  Mat3 J = Mat3::Zero();        ///< velocity Jacobian s_dot = J p_dot; row i = d_i^T / d_iz (1, mm/mm)
  Mat3 R1 = Mat3::Identity();   ///< C-axis body rotation Rz(th1)
  Mat3 R2 = Mat3::Identity();   ///< A-axis body rotation R1 Rx(th2)
  Vec3 a_axis = Vec3::UnitX();  ///< A axis direction R1 e_x
  Vec3 tip = Vec3::Zero();      ///< tool tip p + R1 d2 + R2 d_tip, mm
  Vec3 tool_axis = -Vec3::UnitZ();  ///< unit tool direction, from the A axis toward the tip (R2 d_tip / |d_tip|)
  Mat35 J_tip = Mat35::Zero();  ///< tip velocity wrt task rates: v_tip = J_tip x_dot (mm/s per mm/s and mm/rad)
};

/// Inverse kinematics at task position x (5, mm and rad). Never throws; status unreachable
/// when a leg cannot reach (|p_xy - R_eff u_i| >= L), a Hooke joint bends beyond
/// model.hooke_limit, or (with has_stroke) a saddle leaves its stroke; singular when the
/// link directions are (nearly) coplanar (|det[n1 n2 n3]| < 1e-6). Non-finite x: unreachable.
Kinematics inverse_kinematics(const Model& m, const Vec5& x);

/// Same, throwing PoseError (status, message naming the pose and the failing leg) when the
/// pose is not ok.
Kinematics inverse_kinematics_checked(const Model& m, const Vec5& x);

/// Status and message of a task position only (same checks as inverse_kinematics()).
struct PoseCheck {
  PoseStatus status = PoseStatus::ok;
  std::string message;
};
PoseCheck check_pose(const Model& m, const Vec5& x);

/// Forward kinematics of the parallel part: p from the saddle heights s (mm), closed form by
/// the intersection of the three spheres |p - (R_eff u_i + s_i e_z)| = L, lower branch (the
/// platform below the saddles). Returns the full Kinematics at [p, th1, th2] (status as
/// inverse_kinematics; unreachable when the spheres do not meet).
Kinematics forward_kinematics(const Model& m, const Vec3& s, double th1, double th2);

/// J_dot: time derivative of the velocity Jacobian at kin for platform velocity p_dot (mm/s);
/// s_ddot = J p_ddot + J_dot p_dot. Units 1/s.
Mat3 jacobian_dot(const Kinematics& kin, const Vec3& p_dot);

/// Actuator rates q_dot = J_a x_dot with J_a = blockdiag(J, I2) (mm/s, rad/s).
Vec5 actuator_rates(const Kinematics& kin, const Vec5& x_dot);
/// Actuator accelerations q_ddot = J_a x_ddot + J_a_dot x_dot (mm/s^2, rad/s^2).
Vec5 actuator_accelerations(const Kinematics& kin, const Vec5& x_dot, const Vec5& x_ddot);

/// Link rotation R_link = Q_i Ry(alpha) Rx(beta) of leg i (see HookeAngles).
Mat3 link_rotation(const Model& m, const Kinematics& kin, int leg);

/// Angular velocity of the links of leg i (rad/s, world) for platform velocity p_dot; includes
/// the spin about the link's own axis, -alpha_dot sin(beta) n_i.
Vec3 link_angular_velocity(const Model& m, const Kinematics& kin, int leg, const Vec3& p_dot);

/// Throws InvalidInput unless every entry of v is finite (`what` names the quantity).
void validate_finite(const Vec5& v, const char* what);

}  // namespace pkm::machines::ptt3_2r
