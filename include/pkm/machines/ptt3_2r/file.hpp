#pragma once
/// \file The dedicated 3PTT-2R machine file (`machine: 3ptt-2r`, machines/dedicated/3ptt-2r.yaml),
/// the dynamics model of seed 001. Keys, in engineering units (converted to pkm's internal mm,
/// t, t*mm^2, rad):
///   machine: 3ptt-2r
///   geometry: screw_angles [deg x3], screw_radius, saddle_offset, platform_radius,
///             link_length, link_spacing, link_radius (mm)
///   masses:   saddle, link, platform (kg)
///   head:     h1_mass (kg), h1_com [mm x3, R1], h1_inertia [kg m^2 x3, principal, R1],
///             d2 [mm x3, R1], h2_mass (kg), h2_com [mm x3, R2], h2_inertia [kg m^2 x3, R2],
///             d_tip [mm x3, R2]
///   gravity:  g (m/s^2, along -z)
///   limits:   hooke_limit (deg), workspace_radius (mm), stroke_length (mm),
///             optional stroke: [min, max] (mm; enables the stroke check)
///   drives:   optional section; screw_reflected_mass (kg), rotor_inertia_C, rotor_inertia_A
///             (kg m^2), each optional, default 0
#include <string>

#include "pkm/machines/dedicated.hpp"
#include "pkm/machines/ptt3_2r/model.hpp"

namespace pkm::machines::ptt3_2r {

/// Loads a dedicated 3PTT-2R file. Every key but the optional ones is required. Throws
/// InvalidInput listing every problem with line:column (missing key, non-number, non-positive
/// length or mass, unknown key) and validates the model.
Model load_file(const std::string& path);

/// The dedicated file in format-1 terms: each row a parameter of machines/3ptt-2r.yaml, the key
/// of the dedicated file that gives it, and its unit. Not carried: the Hooke bend limit (a cone,
/// where the format-1 file bounds each U angle), the link spacing (stiffness only in the format-1
/// file: the parallelogram's two rods move alike), workspace_radius and stroke_length
/// (informative); the stroke only when the file gives one.
const std::vector<Format1Field<Model>>& format1_fields();

}  // namespace pkm::machines::ptt3_2r
