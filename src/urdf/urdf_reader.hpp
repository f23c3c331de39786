/// @file
/// Internal URDF reading helpers shared by every loader in src/urdf (Robossis, Sigma.7, ...).
/// Not installed; urdfdom and tinyxml stay inside this directory.
///
/// Error policy (core/check.hpp):
/// - the file is missing or unreadable, or the text is not well-formed XML -> robossis::FileError naming
///   the path (and tinyxml's row/column);
/// - elements nested deeper than kMaxElementDepth (checked by a flat scan of the text before any parser
///   runs: TinyXML recurses per level and a deep document would overflow the stack) -> robossis::
///   InvalidArgument naming the source, line, element and depth;
/// - a well-formed file with bad content (missing link or joint by name, wrong joint type, a revolute or
///   prismatic joint without <limit>, an empty or non-finite numeric attribute, a joint whose parent/child
///   link does not exist, ...) -> robossis::InvalidArgument naming the element (link/joint name, tag,
///   attribute and line).
/// urdfdom prints and returns null for several malformed inputs, and silently accepts others (e.g. an empty
/// xyz). So read_urdf_* first checks the raw XML itself (tinyxml, the parser urdfdom is built on here), then
/// hands the text to urdfdom; every malformed case ends in one of the two exceptions, never a crash.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <urdf_model/model.h>
#include <urdf_model/types.h>
#include <urdf_world/types.h>

#include "robossis/core/pose.hpp"
#include "robossis/core/types.hpp"

namespace robossis::urdf_detail {

/// Deepest element nesting a URDF may have (the bundled files need 5: robot/link/collision/geometry/box;
/// the margin is for extension elements such as <gazebo> plugins). Deeper text is refused before parsing.
inline constexpr int kMaxElementDepth = 64;

/// A parsed URDF: the urdfdom model plus the name used in error messages (the path, or "<string>").
struct UrdfDocument {
  urdf::ModelInterfaceSharedPtr model;
  std::string source;
};

/// Read and parse a URDF file. Throws FileError if it cannot be read or is not XML, InvalidArgument if
/// the XML is not a valid URDF (message names the element).
[[nodiscard]] UrdfDocument read_urdf_file(const std::string& path);

/// Parse URDF text. `source` names it in error messages.
[[nodiscard]] UrdfDocument read_urdf_string(const std::string& xml, const std::string& source = "<string>");

/// The data directory holding the bundled URDF files: $ROBOSSIS_DATA_DIR if set and non-empty; else a
/// urdf/ directory next to the binary holding this code (the Python package ships its copy there); else an
/// installed <prefix>/share/robossis/urdf found relative to the library or program holding this code
/// (relocatable installs); else the configured install prefix's data dir if it exists; else the source
/// tree's urdf/ (a build tree).
[[nodiscard]] std::string data_dir();

/// data_dir() + "/" + file_name.
[[nodiscard]] std::string data_file(const std::string& file_name);

/// The link called `name`; InvalidArgument "<source>: missing link 'name' (needed for: why)".
[[nodiscard]] const urdf::Link& require_link(const UrdfDocument& doc, const std::string& name,
                                             const std::string& why = "");

/// The joint called `name`, of one of the `allowed` urdf::Joint types (e.g. {urdf::Joint::REVOLUTE});
/// InvalidArgument naming the joint when it is missing or of another type.
[[nodiscard]] const urdf::Joint& require_joint(const UrdfDocument& doc, const std::string& name,
                                               const std::vector<int>& allowed, const std::string& why = "");

/// True when a link / joint of that name exists.
[[nodiscard]] bool has_link(const UrdfDocument& doc, const std::string& name);
[[nodiscard]] bool has_joint(const UrdfDocument& doc, const std::string& name);

/// Joint limits as read from <limit> (SI units: m or rad, N or N*m, m/s or rad/s).
struct JointLimits {
  double lower = 0.0;
  double upper = 0.0;
  double effort = 0.0;
  double velocity = 0.0;
};

/// Largest |lower| / |upper| of a revolute joint's <limit> [rad]: one turn either way.
inline constexpr double kMaxRevoluteLimit = 6.283185307179586;
/// Largest |lower| / |upper| of a prismatic joint's <limit> [m]: far beyond any surgical robot's stroke, and
/// small enough that no length computed from it overflows.
inline constexpr double kMaxPrismaticTravel = 10.0;

/// The <limit> of a joint; InvalidArgument naming the joint, the attribute and its value if it has none, a
/// limit is not finite or beyond kMaxRevoluteLimit / kMaxPrismaticTravel, effort or velocity is negative or
/// not finite, or lower > upper.
[[nodiscard]] JointLimits require_limits(const UrdfDocument& doc, const urdf::Joint& joint);

/// Human-readable joint type ("revolute", "prismatic", ...).
[[nodiscard]] std::string joint_type_name(int type);

/// urdf::Pose -> robossis::Pose (X_parent_child).
[[nodiscard]] Pose to_pose(const urdf::Pose& p);
[[nodiscard]] Vector3d to_vector(const urdf::Vector3& v);

/// Joint origin X_parent_joint (= X_parent_child at zero joint value).
[[nodiscard]] Pose joint_origin(const urdf::Joint& joint);

/// Unit joint axis in the joint frame; InvalidArgument naming the joint if the axis is zero.
[[nodiscard]] Vector3d joint_axis(const UrdfDocument& doc, const urdf::Joint& joint);

/// Pose X_AL of link `link` in its ancestor `ancestor`, walking up through FIXED joints only.
/// InvalidArgument naming the first non-fixed joint met, or if `ancestor` is not an ancestor.
[[nodiscard]] Pose fixed_pose_in(const UrdfDocument& doc, const std::string& link, const std::string& ancestor);

/// The joint whose child is `link` (null for the root).
[[nodiscard]] const urdf::Joint* parent_joint(const UrdfDocument& doc, const std::string& link);

/// A <collision><box> of a link: pose of the box in the link frame and its full size [m].
struct CollisionBox {
  Pose X_LB;
  Vector3d size = Vector3d::Zero();
};

/// Every <collision> of `link`; each must be a <box> (InvalidArgument naming the link otherwise), and there
/// must be at least one.
[[nodiscard]] std::vector<CollisionBox> collision_boxes(const UrdfDocument& doc, const std::string& link);

}  // namespace robossis::urdf_detail
