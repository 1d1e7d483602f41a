#pragma once
// Private parts of the format-1 loader, one per block of the file. Each reads its block into
// the machine and records every problem in the reader; none throws.
// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <map>
#include <string>

#include "format1_reader.hpp"
#include "pkm/mechanism/model.hpp"

namespace pkm::io::detail {

/// Where a joint name was first defined (limb index, or -1 for the head; joint index).
struct JointRef {
  int limb = -1;
  int joint = -1;
};
using JointNames = std::map<std::string, JointRef>;

/// `body: {mass, com, inertia}` (kg, mm, kg*m^2 about the COM) -> t, mm, t*mm^2 tensor.
std::optional<mechanism::Body> read_body(Format1Reader& r, const YAML::Node& node, const std::string& where);

/// Item `index` of the joint list `list_where` (e.g. "limbs[leg1].joints" or "head.joints").
/// Always returns a joint (defaults where the file is wrong) so that later checks can go on;
/// `head`: R or P only, actuated implicitly. `point_ok` (optional): set to whether the joint's
/// point was read without a problem (segment checks skip joints whose point is unknown).
mechanism::Joint read_joint(Format1Reader& r, const YAML::Node& node, const std::string& list_where, std::size_t index,
                            bool head, bool* point_ok = nullptr);

/// `limbs:` (needs m.home, m.rotation_axes for platform points). Fills m.limbs.
void read_limbs(Format1Reader& r, const YAML::Node& node, mechanism::Machine& m, JointNames& names);

/// `head:`. Fills m.head.
void read_head(Format1Reader& r, const YAML::Node& node, mechanism::Machine& m, JointNames& names);

}  // namespace pkm::io::detail
