#pragma once
/// \file The 3PTT-2R serial-parallel machine tool of seed 001 (Cai, Zhang, Yao, Trans. CSAM
/// 46(12), 2015): constant model.
///
/// World frame on the table, z up. Three vertical ball screws (P) at angles a_i = 90, 210,
/// 330 deg, outward unit vector u_i = (cos a_i, sin a_i, 0), tangent t_i = e_z x u_i. Each
/// saddle carries a Hooke-joint pair on a bracket reaching e_s toward the machine axis: saddle
/// joint centre B_i = (R_s - e_s) u_i + s_i e_z; platform joint centre A_i = p + r_p u_i. Each
/// leg is a parallelogram of two links of length L spaced w along t_i, so the platform only
/// translates. 2R head: C axis R1 = Rz(th1) vertical through p; A axis R2 = R1 Rx(th2) about
/// R1 e_x at p + R1 d2; tool tip at p + R1 d2 + R2 d_tip. Reading of Table 1 and all masses:
/// shared note seed001-model.md (see docs/3ptt-2r.md).
///
/// Units (internal, like the rest of pkm): mm, t (tonne), t*mm^2, rad, s, N, N*mm.
#include <array>

#include "pkm/core/units.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::machines::ptt3_2r {

/// Constant description of the machine. Inertias are principal moments about the body's COM
/// in the body frame (H1: R1, H2: R2).
struct Model {
  // ---- geometry (Table 1 and the note's reading), mm and rad ----
  std::array<double, 3> screw_angle = {90 * units::deg, 210 * units::deg, 330 * units::deg};  ///< a_i, rad
  double screw_radius = 814.0;    ///< R_s: radius of the screw axes, mm (Table 1 "static platform radius")
  double saddle_offset = 302.0;   ///< e_s: bracket from the screw axis toward the machine axis, mm
  double platform_radius = 312.0; ///< r_p: radius of the platform joint centres, mm (Table 1)
  double link_length = 495.0;     ///< L, mm (Table 1)
  double link_spacing = 120.0;    ///< w: spacing of the two links of a leg along t_i, mm
  double link_radius = 15.0;      ///< solid-rod radius of a link (inertia only), mm

  // ---- masses (t) and inertias (t*mm^2); the paper gives none: the note's defaults ----
  double saddle_mass = 15 * units::kg;    ///< each saddle with its upper joints: point mass on the screw axis
  double link_mass = 1.5 * units::kg;     ///< each of the 6 links: solid rod radius link_radius, length L
  double platform_mass = 20 * units::kg;  ///< platform with lower joints: point mass at p
  double h1_mass = 12 * units::kg;        ///< head body H1 (C axis)
  Vec3 h1_com{40, 0, -80};                ///< COM of H1 from p, in the R1 frame, mm
  Vec3 h1_inertia{80, 80, 50};            ///< principal inertia of H1 about its COM in R1, t*mm^2 (0.08, 0.08, 0.05 kg m^2)
  Vec3 d2{0, 0, -160};                    ///< A-axis point from p, in R1, mm
  double h2_mass = 10 * units::kg;        ///< head body H2 (A axis, spindle, tool)
  Vec3 h2_com{30, 0, -80};                ///< COM of H2 from the A-axis point, in R2, mm
  Vec3 h2_inertia{60, 60, 20};            ///< principal inertia of H2 about its COM in R2, t*mm^2
  Vec3 d_tip{0, 0, -220};                 ///< tool tip from the A-axis point, in R2, mm
  Vec3 gravity{0, 0, -units::standard_gravity};  ///< gravity acceleration, mm/s^2 (9.81 m/s^2 along -z)

  // ---- drives (reflected inertia, 0 by default) ----
  double screw_reflected_mass = 0;  ///< screw + rotor inertia reflected to each saddle, t (adds to M_ii)
  double rotor_inertia_C = 0;       ///< C-motor rotor inertia on the C axis, t*mm^2
  double rotor_inertia_A = 0;       ///< A-motor rotor inertia on the A axis, t*mm^2

  // ---- limits ----
  double hooke_limit = 90 * units::deg;  ///< maximum bend angle of every Hooke joint, rad (Table 1)
  double workspace_radius = 250.0;       ///< nominal workspace radius, mm (Table 1; informative, not enforced)
  double stroke_length = 850.0;          ///< slider stroke, mm (Table 1; informative unless has_stroke)
  bool has_stroke = false;               ///< when true, s_i must lie in [stroke_min, stroke_max]
  double stroke_min = 0;                 ///< mm (only with has_stroke)
  double stroke_max = 0;                 ///< mm (only with has_stroke)

  /// The note's machine (the built-in `3ptt-2r`).
  static Model defaults() { return Model{}; }

  /// R_eff = R_s - e_s - r_p: plan offset of the virtual sphere centres in eq. 3 (200 mm).
  double plan_offset() const { return screw_radius - saddle_offset - platform_radius; }
  /// u_i, outward unit vector of screw i (i = 0..2).
  Vec3 u(int i) const;
  /// t_i = e_z x u_i, tangent of screw i.
  Vec3 t(int i) const;

  /// Throws InvalidInput listing every problem (non-finite values, non-positive lengths or
  /// masses, negative inertias, R_eff <= 0, hooke_limit outside (0, 180) deg, stroke_min >=
  /// stroke_max, coincident screw angles).
  void validate() const;
};

/// The built-in name of this machine in machine files and on the command line.
inline constexpr const char* kName = "3ptt-2r";

}  // namespace pkm::machines::ptt3_2r
