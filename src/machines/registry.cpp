// The one dispatch point of --machine (see include/pkm/machines/registry.hpp).
#include "pkm/machines/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>

#include "builtin_machines.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/machine_format1.hpp"
#include "pkm/machines/ptt3_2r/file.hpp"
#include "pkm/machines/upr_pru/accelerator.hpp"
#include "pkm/machines/upr_pru/file.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/spatial/screw.hpp"

#include <Eigen/SVD>

namespace pkm::machines {

namespace {

/// The dedicated 2-UPR-PRU model as parameters of machines/dedicated/2upr-pru.yaml.
io::Parameters upr_pru_parameters(const upr_pru::Model& m) {
  return {{"l1", m.l1},          {"l2", m.l2},          {"l3", m.l3},
          {"l", m.l},            {"d_upr", m.upr_section.d}, {"E_upr", m.upr_material.E},
          {"G_upr", m.upr_material.G}, {"d_pru", m.pru_section.d}, {"E_pru", m.pru_material.E},
          {"G_pru", m.pru_material.G}};
}

/// The geometry and masses of the dedicated 3PTT-2R model as format-1 parameters.
io::Parameters ptt3_2r_geometry_and_masses(const ptt3_2r::Model& m) {
  return {{"a1", m.screw_angle[0] / units::deg},
          {"a2", m.screw_angle[1] / units::deg},
          {"a3", m.screw_angle[2] / units::deg},
          {"screw_radius", m.screw_radius},
          {"saddle_offset", m.saddle_offset},
          {"platform_radius", m.platform_radius},
          {"link_length", m.link_length},
          {"link_radius", m.link_radius},
          {"d2_x", m.d2.x()},
          {"d2_y", m.d2.y()},
          {"d2_z", m.d2.z()},
          {"tip_x", m.d_tip.x()},
          {"tip_y", m.d_tip.y()},
          {"tip_z", m.d_tip.z()},
          {"saddle_mass", m.saddle_mass / units::kg},
          {"link_mass", m.link_mass / units::kg},
          {"platform_mass", m.platform_mass / units::kg},
          {"h1_mass", m.h1_mass / units::kg},
          {"h2_mass", m.h2_mass / units::kg}};
}

/// The dedicated 3PTT-2R model as parameters of machines/3ptt-2r.yaml (geometry, masses, head
/// bodies, drives, gravity, the saddle stroke when the file gives one). Not carried: the Hooke
/// bend limit (a cone, where the format-1 file bounds each U angle) and the link spacing
/// (stiffness only in the format-1 file: the parallelogram's two rods move alike).
io::Parameters ptt3_2r_parameters(const ptt3_2r::Model& m) {
  io::Parameters p = ptt3_2r_geometry_and_masses(m);
  p["h1_com_x"] = m.h1_com.x();
  p["h1_com_y"] = m.h1_com.y();
  p["h1_com_z"] = m.h1_com.z();
  p["h1_Ixx"] = m.h1_inertia.x() / units::kg_m2;
  p["h1_Iyy"] = m.h1_inertia.y() / units::kg_m2;
  p["h1_Izz"] = m.h1_inertia.z() / units::kg_m2;
  p["h2_com_x"] = m.h2_com.x();
  p["h2_com_y"] = m.h2_com.y();
  p["h2_com_z"] = m.h2_com.z();
  p["h2_Ixx"] = m.h2_inertia.x() / units::kg_m2;
  p["h2_Iyy"] = m.h2_inertia.y() / units::kg_m2;
  p["h2_Izz"] = m.h2_inertia.z() / units::kg_m2;
  p["screw_drive"] = m.screw_reflected_mass / units::kg;
  p["rotor_C"] = m.rotor_inertia_C / units::kg_m2;
  p["rotor_A"] = m.rotor_inertia_A / units::kg_m2;
  p["g"] = -m.gravity.z() / units::m;
  if (m.has_stroke) {
    p["stroke_min"] = m.stroke_min;
    p["stroke"] = m.stroke_max - m.stroke_min;
  }
  return p;
}

/// --set applied to the dedicated 2-UPR-PRU model; false when a name is not one of its own.
bool apply_set(const io::Parameters& set, upr_pru::Model& m) {
  for (const auto& [k, v] : set) {
    if (k == "l1") m.l1 = v;
    else if (k == "l2") m.l2 = v;
    else if (k == "l3") m.l3 = v;
    else if (k == "l") m.l = v;
    else if (k == "d_upr") m.upr_section = beam::Section::solid_circle(v);
    else if (k == "E_upr") m.upr_material.E = v;
    else if (k == "G_upr") m.upr_material.G = v;
    else if (k == "d_pru") m.pru_section = beam::Section::solid_circle(v);
    else if (k == "E_pru") m.pru_material.E = v;
    else if (k == "G_pru") m.pru_material.G = v;
    else return false;
  }
  m.validate();
  return true;
}

/// --set applied to the dedicated 3PTT-2R model; false when a name is not one of its own.
bool apply_set(const io::Parameters& set, ptt3_2r::Model& m) {
  for (const auto& [k, v] : set) {
    if (k == "a1") m.screw_angle[0] = v * units::deg;
    else if (k == "a2") m.screw_angle[1] = v * units::deg;
    else if (k == "a3") m.screw_angle[2] = v * units::deg;
    else if (k == "screw_radius") m.screw_radius = v;
    else if (k == "saddle_offset") m.saddle_offset = v;
    else if (k == "platform_radius") m.platform_radius = v;
    else if (k == "link_length") m.link_length = v;
    else if (k == "link_radius") m.link_radius = v;
    else if (k == "d2_x") m.d2.x() = v;
    else if (k == "d2_y") m.d2.y() = v;
    else if (k == "d2_z") m.d2.z() = v;
    else if (k == "tip_x") m.d_tip.x() = v;
    else if (k == "tip_y") m.d_tip.y() = v;
    else if (k == "tip_z") m.d_tip.z() = v;
    else if (k == "saddle_mass") m.saddle_mass = v * units::kg;
    else if (k == "link_mass") m.link_mass = v * units::kg;
    else if (k == "platform_mass") m.platform_mass = v * units::kg;
    else if (k == "h1_mass") m.h1_mass = v * units::kg;
    else if (k == "h2_mass") m.h2_mass = v * units::kg;
    else return false;
  }
  m.validate();
  return true;
}

/// A dedicated file's values, then the user's --set on top.
io::Parameters merged(io::Parameters base, const io::Parameters& set) {
  for (const auto& [k, v] : set) base[k] = v;
  return base;
}

/// The task coordinates must parametrise the motion the limbs allow at home: the counts of the
/// mobility check can agree while a task coordinate is one the limbs fix (a Tricept-like
/// machine with task [x, y, z, a, c] whose central leg blocks c).
void check_task_coordinates(const Resolved& r, const mechanism::PoseData& d, const std::vector<stiffness::Limb>& limbs) {
  const auto& m = r.machine;
  Eigen::Matrix<double, 6, Eigen::Dynamic> Cw(6, 0);
  for (std::size_t i = 0; i < limbs.size() && i < m.limbs.size(); ++i) {
    const Eigen::Index first = m.limbs[i].actuated >= 0 ? 1 : 0;  // the actuation wrench comes first
    for (Eigen::Index c = first; c < limbs[i].W_O.cols(); ++c) {
      Cw.conservativeResize(6, Cw.cols() + 1);
      Cw.col(Cw.cols() - 1) = limbs[i].W_O.col(c);
    }
  }
  const auto free_twists = spatial::reciprocal_wrenches(Cw);  // twists [v_O; w] doing no work on them
  std::vector<int> rows;
  for (const auto& t : m.task)
    if (t.pose_index >= 0) rows.push_back(t.pose_index);
  if (rows.empty() || free_twists.cols() != static_cast<Eigen::Index>(rows.size())) return;
  // rate of each pose coordinate per platform twist: x, y, z of p from v_p = v_O + w x p; the
  // angles from w = A(angles) angle rates, A's columns the rotation axes in B
  Mat3 A;
  Mat3 Rk = Mat3::Identity();
  for (int k = 0; k < 3; ++k) {
    A.col(k) = Rk * Vec3::Unit(m.rotation_axes[static_cast<std::size_t>(k)]);
    Rk = Rk * Eigen::AngleAxisd(d.pose(3 + k), Vec3::Unit(m.rotation_axes[static_cast<std::size_t>(k)])).toRotationMatrix();
  }
  if (std::abs(A.determinant()) < 1e-6) return;  // the angles are degenerate at home: no test
  const Mat3 Ainv = A.inverse();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), free_twists.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Vec6 g = Vec6::Zero();
    const int k = rows[i];
    if (k < 3) {
      g.head<3>() = Vec3::Unit(k);
      g.tail<3>() = d.p.cross(Vec3::Unit(k));
    } else {
      g.tail<3>() = Ainv.row(k - 3).transpose();
    }
    g.normalize();
    M.row(static_cast<Eigen::Index>(i)) = g.transpose() * free_twists;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  const auto& sv = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > 1e-8 * std::max(1.0, sv(0))) ++rank;
  if (rank == static_cast<int>(rows.size())) return;
  std::vector<std::string> names;
  for (const auto& t : m.task)
    if (t.pose_index >= 0) names.push_back(t.name);
  throw InvalidInput(fmt::format(
      "{}: the task coordinates {} cannot all be set: at home the limbs allow {} independent platform motions, "
      "but these move only {} independent combinations of the task coordinates (at least one of them is fixed "
      "by the limbs, or follows from the others: make it parasitic and pick another)",
      r.origin, fmt::join(names, ", "), free_twists.cols(), rank));
}

void check_machine(const Resolved& r) {
  const auto mob = mechanism::mobility(r.machine);
  if (!mob.ok())
    throw InvalidInput(fmt::format(
        "{}: the mobility check fails: 6 - rank of the constraint wrenches at home = {} (rank {}), but the file "
        "has {} task coordinates of the parallel part and {} actuated joints; the three must be equal",
        r.origin, mob.mobility, mob.constraint_rank, mob.task, mob.actuators));
  // a limb whose compliance is singular by construction (e.g. constraint wrenches but no segment)
  mechanism::PoseData d;
  mechanism::reset_to_home(r.machine, d);
  std::vector<stiffness::Limb> limbs;
  try {
    limbs = mechanism::stiffness_limbs(r.machine, d);
  } catch (const PoseError&) {
    return;  // a machine singular at home is a pose problem, reported by the commands that evaluate it
  } catch (const InvalidInput& e) {
    throw InvalidInput(fmt::format("{}: {}", r.origin, e.what()));
  }
  check_task_coordinates(r, d, limbs);
}

bool looks_like_path(const std::string& s) {
  return s.find('/') != std::string::npos || s.find('.') != std::string::npos || std::filesystem::exists(s);
}

}  // namespace

std::vector<std::string> builtin_names() {
  std::vector<std::string> n;
  for (const auto& [name, text] : detail::builtin_files()) n.push_back(name);
  std::sort(n.begin(), n.end());
  return n;
}

const std::string& builtin_text(const std::string& name) {
  for (const auto& [n, text] : detail::builtin_files())
    if (n == name) return text;
  throw InvalidInput(fmt::format("no built-in machine named '{}' (built-in: {})", name, fmt::join(builtin_names(), ", ")));
}

Resolved resolve(const std::string& name_or_path, const io::Parameters& set) {
  Resolved r;
  const bool builtin = !looks_like_path(name_or_path) &&
                       std::any_of(detail::builtin_files().begin(), detail::builtin_files().end(),
                                   [&](const auto& f) { return f.first == name_or_path; });
  std::string kind;  // dedicated machine name, or "pkm-machine/1"
  if (builtin) {
    r.origin = "built-in " + name_or_path;
    if (name_or_path == upr_pru::kName) r.upr_pru = upr_pru::Model::table1();
    if (name_or_path == ptt3_2r::kName) r.ptt3_2r = ptt3_2r::Model::defaults();
    r.machine = io::parse_format1(builtin_text(name_or_path), "machines/" + name_or_path + ".yaml (built-in)", set);
  } else {
    if (!std::filesystem::exists(name_or_path))
      throw InvalidInput(fmt::format("--machine: '{}' does not exist, and is not a built-in machine ({})", name_or_path,
                                     fmt::join(builtin_names(), ", ")));
    if (!std::filesystem::is_regular_file(name_or_path))
      throw InvalidInput(fmt::format("--machine: '{}' is not a regular file", name_or_path));
    kind = io::machine_file_kind(name_or_path);
    if (kind == "pkm-machine/1") {
      r.origin = "format-1 file " + name_or_path;
      r.machine = io::load_format1(name_or_path, set);
    } else if (kind == upr_pru::kName) {
      r.origin = fmt::format("dedicated file {} (machine: {})", name_or_path, kind);
      r.upr_pru = upr_pru::load_file(name_or_path);
      r.machine = io::parse_format1(builtin_text(upr_pru::kName), name_or_path + " (as machines/dedicated/2upr-pru.yaml)",
                                    merged(upr_pru_parameters(*r.upr_pru), set));
      r.machine.file = name_or_path;
    } else if (kind == ptt3_2r::kName) {
      r.origin = fmt::format("dedicated file {} (machine: {})", name_or_path, kind);
      r.ptt3_2r = ptt3_2r::load_file(name_or_path);
      r.machine = io::parse_format1(builtin_text(ptt3_2r::kName), name_or_path + " (as machines/dedicated/3ptt-2r.yaml)",
                                    merged(ptt3_2r_parameters(*r.ptt3_2r), set));
      r.machine.file = name_or_path;
    } else if (kind.empty()) {
      throw InvalidInput(fmt::format("{}: not a machine file: it has neither 'format: pkm-machine/1' nor a 'machine:' "
                                     "key naming a dedicated machine ({}, {})",
                                     name_or_path, upr_pru::kName, ptt3_2r::kName));
    } else {
      throw InvalidInput(fmt::format("{}: unknown machine file kind '{}': expected 'format: pkm-machine/1' or "
                                     "'machine: {}' / 'machine: {}'",
                                     name_or_path, kind, upr_pru::kName, ptt3_2r::kName));
    }
  }
  // --set reaches the dedicated models when it names only their own parameters; otherwise they
  // are dropped and the generic path computes (never a dedicated model of another machine)
  if (r.upr_pru && !apply_set(set, *r.upr_pru)) r.upr_pru.reset();
  if (r.ptt3_2r && !apply_set(set, *r.ptt3_2r)) r.ptt3_2r.reset();
  // the dedicated map kernel knows no joint limits: a machine with limits takes the generic path
  if (r.upr_pru && !r.machine.has_limits()) r.accelerator = upr_pru::make_vsi_accelerator(*r.upr_pru);
  check_machine(r);
  return r;
}

const ptt3_2r::Model& require_ptt3_2r(const Resolved& r, const std::string& command) {
  if (!r.ptt3_2r)
    throw InvalidInput(fmt::format(
        "pkm {}: {} has no dynamics model: this command needs the 3PTT-2R's dedicated dynamics (the built-in name "
        "'3ptt-2r' or a 'machine: 3ptt-2r' file such as machines/dedicated/3ptt-2r.yaml, with --set only of its "
        "own parameters); the dynamics of format-1 files is not implemented yet",
        command, r.origin));
  return *r.ptt3_2r;
}

}  // namespace pkm::machines
