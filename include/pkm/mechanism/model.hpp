#pragma once
/// \file The generic machine model (format `pkm-machine/1`, docs/machine-format.md): a constant
/// description of any parallel or hybrid machine as limbs of joints from the base to the
/// platform, their elastic segments, bodies and the coordinates a user sets. Built once by the
/// loader (io/machine_format1.hpp) or from a dedicated machine; never changed afterwards.
///
/// Internal units, as everywhere in pkm: mm, rad, N, N*mm, MPa, t, t*mm^2, mm/s^2.
/// Every point and axis is in the base frame B at home (all joint values zero).
/// Convention (product of exponentials): a limb's platform pose is
///   T_limb(theta) = exp([xi_1] theta_1) ... exp([xi_n] theta_n) T_home,
/// with xi_j the home twist of joint freedom j (about O of B), T_home the platform pose at home.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "pkm/beam/section.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::mechanism {

/// Where something was written (for messages): "file:line:column", or empty.
struct Place {
  std::string file;
  int line = 0, column = 0;  ///< 1-based; 0 when unknown
  std::string str() const;   ///< "file:line:column" (or "file" or "")
};

enum class JointType { R, P, U, S, C };
const char* to_string(JointType t);
/// Number of scalar freedoms: R 1, P 1, U 2, S 3, C 2. (Inline: every walk along a limb asks it
/// a joint.)
constexpr int freedoms(JointType t) {
  switch (t) {
    case JointType::R:
    case JointType::P: return 1;
    case JointType::U:
    case JointType::C: return 2;
    case JointType::S: return 3;
  }
  return 0;
}
/// Most joint freedoms one limb may have (the per-limb rank tests are fixed-size); the loader
/// rejects a file with more, naming the limb (docs/machine-format.md, "Limits on inputs").
inline constexpr int max_limb_freedoms = 24;

/// Rigid body data (dynamics; carried by the model, not used by stiffness).
struct Body {
  double mass = 0;                ///< t
  Vec3 com = Vec3::Zero();        ///< centre of mass, mm, B at home
  Mat3 inertia = Mat3::Zero();    ///< inertia tensor about the COM, t*mm^2, B's axes at home
};

/// The travel a real joint allows (format 1 `limits`), internal units. Checked after the loop
/// closure (a pose outside is status `limit`):
///  - R, P: min[0] <= value <= max[0] on the reported value (rad or mm; an actuated joint's value
///    is its actuator value, offset applied);
///  - U: min[k] <= angle k <= max[k] (rad, zero at home), k = 0, 1;
///  - C: angle (rad) in [min[0], max[0]], slide (mm) in [min[1], max[1]], from home;
///  - S: the angle between `axis` carried by the link before the joint and by the link after it
///    (both `axis` at home) at most `cone` (rad, in (0, pi]).
struct JointLimits {
  bool present = false;
  std::array<double, 2> min{0, 0}, max{0, 0};
  Vec3 axis = Vec3::UnitZ();  ///< S only: unit axis in B at home
  double cone = 0;            ///< S only: rad
};

/// One joint at home (base frame).
struct Joint {
  std::string name;
  JointType type = JointType::R;
  Vec3 at = Vec3::Zero();      ///< joint point, mm (R, U, S, C; unused for P)
  Vec3 axis = Vec3::UnitZ();   ///< unit axis (R, P, C); for U the first axis (nearer the base)
  Vec3 axis2 = Vec3::UnitX();  ///< U only: unit second axis
  bool actuated = false;       ///< only R or P, at most one per limb
  double offset = 0;           ///< actuator reading at home: mm (P) or rad (R)
  double stiffness = 0;        ///< lumped actuator spring, N/mm (P) or N*mm/rad (R); 0 = rigid drive
  std::optional<Body> body;    ///< the link this joint moves (dynamics)
  double drive_inertia = 0;    ///< reflected drive inertia: t (P) or t*mm^2 (R)
  JointLimits limits;          ///< travel (none unless limits.present)
  Place place;
  bool has_point() const { return type != JointType::P; }
};

/// An end of an elastic segment: a joint of the same limb that has a point, or a point fixed
/// to the platform (platform frame, mm).
struct SegmentEnd {
  int joint = -1;                       ///< index into Limb::joints, or -1 for a platform point
  Vec3 platform_point = Vec3::Zero();   ///< mm, platform frame (when joint < 0)
};

/// A straight elastic beam between two points of a limb, taken at the current configuration.
/// Its section frame: x along from -> to, y = `y` (at home) carried by the link that follows
/// the `from` joint (by the platform for a platform point), with its x component removed,
/// z = x cross y. In the beam's local frame (beam::Segment) that is beam z = x, beam x = y,
/// beam y = z: section.Ix resists bending about y, section.Iy about z, Asx is the shear area
/// along y, Asy along z.
struct Segment {
  SegmentEnd from, to;
  beam::Section section;   ///< A, shear areas (default A), I (both bending axes), J
  beam::Material material;
  /// Unit direction of the section's y at home (B), normal to the segment at home; zero for an
  /// axisymmetric section (circle, tube, {A, I, J}), which takes any normal.
  Vec3 y = Vec3::Zero();
  Place place;
  bool oriented() const { return y.squaredNorm() > 0; }
};

struct Limb {
  std::string name;
  std::vector<Joint> joints;      ///< base to platform
  std::vector<Segment> segments;  ///< in file order
  int actuated = -1;              ///< index of the actuated joint, or -1 (passive limb)
  Place place;
};

/// A task coordinate: one of the six pose coordinates, or a head joint.
struct TaskCoordinate {
  std::string name;
  int pose_index = -1;   ///< 0..5 into [x, y, z, angle1, angle2, angle3], or -1 for a head joint
  int head_joint = -1;   ///< index into Head::joints, or -1
  bool angular = false;  ///< deg in files and outputs (rad inside); mm otherwise
  bool has_range = false;
  double min = 0, max = 0;  ///< default map extent, internal units (mm or rad)
};

/// A serial chain carried by the platform (hybrid machines): R or P joints, all actuated.
struct Head {
  std::vector<Joint> joints;       ///< platform to tool, at home
  Vec3 tool = Vec3::Zero();        ///< tool tip at home, mm, B
  bool present() const { return !joints.empty(); }
};

/// The whole machine, constant.
struct Machine {
  std::string name, description, source;
  std::string file;  ///< where it was read from ("" for built-in descriptions)

  /// Names of the six pose coordinates: "x", "y", "z", then the three angle names.
  std::array<std::string, 6> coordinate_names{"x", "y", "z", "", "", ""};
  /// Axes of the three rotations (0 x, 1 y, 2 z): R = R_a0(q3) R_a1(q4) R_a2(q5), intrinsic.
  std::array<int, 3> rotation_axes{0, 1, 2};
  std::vector<TaskCoordinate> task;  ///< in file order: pose coordinates, then head joints
  Vec6 home = Vec6::Zero();          ///< pose coordinates at home: mm, mm, mm, rad, rad, rad
  Vec3 point = Vec3::Zero();         ///< reference point o, mm, platform frame
  std::vector<Limb> limbs;
  std::optional<Body> platform_body;
  Head head;
  Vec3 gravity{0, 0, -9810.0};       ///< mm/s^2, B

  /// Parameter values after --set and evaluation, in file order (name, value), for reports.
  std::vector<std::pair<std::string, double>> parameters;

  /// Number of task coordinates of the parallel part (pose_index >= 0).
  int parallel_task_count() const;
  /// Number of actuated limb joints.
  int actuator_count() const;
  /// Index of the task coordinate named `name`, or -1.
  int task_index(const std::string& name) const;
  /// Index (0..5) of the pose coordinate named `name`, or -1.
  int coordinate_index(const std::string& name) const;
  /// True when any limb or head joint has `limits`.
  bool has_limits() const;
};

/// Platform rotation R from the three angles (rad) with the machine's axes (intrinsic order).
Mat3 platform_rotation(const Machine& m, const Vec3& angles);

}  // namespace pkm::mechanism
