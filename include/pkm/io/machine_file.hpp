#pragma once
/// \file Machine files (YAML). Every machine file has a top-level key `machine:` naming its
/// type; the rest is that machine's parameters in engineering units (mm, deg, kg, kg*m^2, MPa).
#include <string>

#include "pkm/machines/ptt3_2r/model.hpp"
#include "pkm/machines/upr_pru/model.hpp"

namespace pkm::io {

/// The `machine:` key of a machine file. Throws InvalidInput if unreadable.
std::string machine_type(const std::string& path);

/// Loads a 2-UPR-PRU machine file (keys: machine, geometry{l1,l2,l3,l}, limbs{upr{d,E,G},
/// pru{d,E,G}}; all required; mm and N/mm^2). Throws InvalidInput listing every problem with
/// its line and column, and validates the model.
machines::upr_pru::Model load_upr_pru(const std::string& path);

/// `--machine` resolution for the 2-UPR-PRU: the built-in name "2upr-pru" (seed 000, Table 1)
/// or the path of a machine file of that type.
machines::upr_pru::Model resolve_upr_pru(const std::string& name_or_path);

}  // namespace pkm::io

// ---- 3PTT-2R (seed 001) ----

namespace pkm::io {

/// Loads a 3PTT-2R machine file (machines/3ptt-2r.yaml is the built-in machine). Keys, in
/// engineering units (converted to pkm's internal mm, t, t*mm^2, rad):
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
/// Every other key is required. Throws InvalidInput listing every problem with line:column
/// (missing key, non-number, non-positive length or mass, unknown key) and validates the model.
machines::ptt3_2r::Model load_ptt3_2r(const std::string& path);

/// `--machine` resolution for the 3PTT-2R: the built-in name "3ptt-2r" (the defaults of the
/// shared note on seed 001) or the path of a machine file of that type.
machines::ptt3_2r::Model resolve_ptt3_2r(const std::string& name_or_path);

}  // namespace pkm::io
