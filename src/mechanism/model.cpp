#include "pkm/mechanism/model.hpp"

#include <fmt/format.h>

#include "work.hpp"

namespace pkm::mechanism {

std::string Place::str() const {
  if (file.empty() && line == 0) return "";
  if (line == 0) return file;
  return fmt::format("{}:{}:{}", file, line, column);
}

const char* to_string(JointType t) {
  switch (t) {
    case JointType::R: return "R";
    case JointType::P: return "P";
    case JointType::U: return "U";
    case JointType::S: return "S";
    case JointType::C: return "C";
  }
  return "?";
}

int Machine::parallel_task_count() const {
  int n = 0;
  for (const auto& t : task) n += t.pose_index >= 0 ? 1 : 0;
  return n;
}

int Machine::actuator_count() const {
  int n = 0;
  for (const auto& l : limbs) n += l.actuated >= 0 ? 1 : 0;
  return n;
}

int Machine::task_index(const std::string& n) const {
  for (std::size_t i = 0; i < task.size(); ++i)
    if (task[i].name == n) return static_cast<int>(i);
  return -1;
}

int Machine::coordinate_index(const std::string& n) const {
  for (std::size_t i = 0; i < coordinate_names.size(); ++i)
    if (coordinate_names[i] == n) return static_cast<int>(i);
  return -1;
}

bool Machine::has_limits() const {
  for (const auto& l : limbs)
    for (const auto& j : l.joints)
      if (j.limits.present) return true;
  for (const auto& j : head.joints)
    if (j.limits.present) return true;
  return false;
}

Mat3 platform_rotation(const Machine& m, const Vec3& angles) {
  Mat3 R = Mat3::Identity();
  for (int k = 0; k < 3; ++k) R = R * axis_rotation(m.rotation_axes[static_cast<std::size_t>(k)], angles(k));
  return R;
}

}  // namespace pkm::mechanism
