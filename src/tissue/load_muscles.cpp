// The muscle-set JSON loader. Every key is checked: an unknown key is an error (a misspelt field would
// otherwise fall back to a default silently), every number must be finite and in range, and every
// message names the file, the muscle or frame, and the field.
#include "robossis/tissue/load_muscles.hpp"

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "robossis/core/euler.hpp"
#include "robossis/core/units.hpp"
#include "robossis/robot/load_robossis.hpp"

namespace robossis {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "robossis-muscle-set";
constexpr int kVersion = 1;
constexpr double kMaxCoordinate = 10.0;  // [m]: far outside a thigh, catches mm read as m

struct Frame {
  MuscleBody body;
  Pose X_body_frame;  // frame in {F} (proximal) or {M} (distal)
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InvalidArgument(where + ": " + what);
}

void check_keys(const Json& object, const std::string& where, std::initializer_list<const char*> required,
                std::initializer_list<const char*> optional = {}) {
  if (!object.is_object()) fail(where, "expected a JSON object, got " + std::string(object.type_name()));
  // Unknown keys first: a misspelt key is then reported as itself, not as the key it was meant to be.
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool known = false;
    for (const char* key : required) known = known || it.key() == key;
    for (const char* key : optional) known = known || it.key() == key;
    if (!known) fail(where, "unknown key '" + it.key() + "'");
  }
  for (const char* key : required) {
    if (!object.contains(key)) fail(where, std::string("missing key '") + key + "'");
  }
}

double number(const Json& object, const char* key, const std::string& where) {
  const Json& v = object.at(key);
  if (!v.is_number()) fail(where, std::string(key) + " is " + v.type_name() + "; expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(where, std::string(key) + " is not finite");
  return x;
}

std::string text(const Json& object, const char* key, const std::string& where) {
  const Json& v = object.at(key);
  if (!v.is_string()) fail(where, std::string(key) + " is " + v.type_name() + "; expected a string");
  return v.get<std::string>();
}

Vector3d vector3(const Json& object, const char* key, const std::string& where, double bound) {
  const Json& v = object.at(key);
  if (!v.is_array() || v.size() != 3) fail(where, std::string(key) + " must be an array of 3 numbers");
  Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!v[static_cast<std::size_t>(i)].is_number()) fail(where, std::string(key) + " must be an array of 3 numbers");
    out[i] = v[static_cast<std::size_t>(i)].get<double>();
    if (!std::isfinite(out[i]) || std::abs(out[i]) > bound) {
      std::ostringstream s;
      s << key << "[" << i << "] = " << out[i] << "; expected a finite value within +-" << bound;
      fail(where, s.str());
    }
  }
  return out;
}

MuscleCurveParameters parse_curves(const Json& j, const std::string& where) {
  check_keys(j, where, {},
             {"active_shape", "passive_shape", "passive_strain_at_one", "force_velocity_shape", "max_lengthening_force",
              "tendon_strain_at_one", "max_contraction_velocity", "activation_time_constant",
              "deactivation_time_constant"});
  MuscleCurveParameters c;
  const std::pair<const char*, double*> fields[] = {{"active_shape", &c.active_shape},
                                                    {"passive_shape", &c.passive_shape},
                                                    {"passive_strain_at_one", &c.passive_strain_at_one},
                                                    {"force_velocity_shape", &c.force_velocity_shape},
                                                    {"max_lengthening_force", &c.max_lengthening_force},
                                                    {"tendon_strain_at_one", &c.tendon_strain_at_one},
                                                    {"max_contraction_velocity", &c.max_contraction_velocity},
                                                    {"activation_time_constant", &c.activation_time_constant},
                                                    {"deactivation_time_constant", &c.deactivation_time_constant}};
  for (const auto& f : fields) {
    if (j.contains(f.first)) *f.second = number(j, f.first, where);
  }
  c.validate(where.c_str());
  return c;
}

std::map<std::string, Frame> parse_frames(const Json& j, const FragmentMounts& mounts, const std::string& where) {
  if (!j.is_object() || j.empty()) fail(where, "expected a non-empty object of frames");
  std::map<std::string, Frame> frames;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string at = where + " '" + it.key() + "'";
    check_keys(it.value(), at, {"link", "xyz"}, {"rpy"});
    const std::string link = text(it.value(), "link", at);
    const Vector3d xyz = vector3(it.value(), "xyz", at, kMaxCoordinate);
    const Vector3d rpy = it.value().contains("rpy") ? vector3(it.value(), "rpy", at, 4.0 * kPi) : Vector3d::Zero();
    const Pose X_link_frame{xyz, rotation_from_rpy(rpy)};
    if (link == "proximal_bone") {
      frames[it.key()] = {MuscleBody::kProximal, mounts.X_F_proximal * X_link_frame};
    } else if (link == "distal_bone") {
      frames[it.key()] = {MuscleBody::kDistal, mounts.X_M_distal * X_link_frame};
    } else {
      fail(at, "link = '" + link + "'; expected 'proximal_bone' or 'distal_bone'");
    }
  }
  return frames;
}

Muscle parse_muscle(const Json& j, const std::map<std::string, Frame>& frames, std::string where) {
  // Name the muscle in every message once its name is known.
  if (j.is_object() && j.contains("name") && j.at("name").is_string()) {
    where += " ('" + j.at("name").get<std::string>() + "')";
  }
  check_keys(j, where,
             {"name", "max_isometric_force", "optimal_fiber_length", "tendon_slack_length", "pennation_angle", "path"},
             {"source"});
  Muscle m;
  m.parameters.name = text(j, "name", where);
  const std::string at = "muscle '" + m.parameters.name + "'";
  m.source = j.contains("source") ? text(j, "source", at) : std::string();
  m.parameters.max_isometric_force = number(j, "max_isometric_force", at);
  m.parameters.optimal_fiber_length = number(j, "optimal_fiber_length", at);
  m.parameters.tendon_slack_length = number(j, "tendon_slack_length", at);
  m.parameters.pennation_angle = number(j, "pennation_angle", at);
  const Json& path = j.at("path");
  if (!path.is_array()) fail(at, "path must be an array of points");
  for (std::size_t k = 0; k < path.size(); ++k) {
    const std::string point = at + " path point " + std::to_string(k);
    check_keys(path[k], point, {"frame", "xyz"});
    const std::string name = text(path[k], "frame", point);
    const auto frame = frames.find(name);
    if (frame == frames.end()) fail(point, "frame = '" + name + "' is not in 'frames'");
    const Vector3d xyz = vector3(path[k], "xyz", point, kMaxCoordinate);
    m.path.push_back({frame->second.body, frame->second.X_body_frame.transform_point(xyz)});
  }
  return m;
}

}  // namespace

MuscleSet parse_muscle_set(const std::string& json_text, const FragmentMounts& mounts, const std::string& source) {
  Json doc;
  try {
    doc = Json::parse(json_text);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for a number beyond a double
    throw FileError(source + ": not valid JSON: " + e.what());
  }
  check_keys(doc, source, {"format", "version", "frames", "muscles"},
             {"description", "sources", "curves", "resting_activation"});
  if (!doc.at("format").is_string() || doc.at("format").get<std::string>() != kFormat) {
    fail(source, std::string("format must be \"") + kFormat + "\"");
  }
  if (!doc.at("version").is_number_integer() || doc.at("version").get<int>() != kVersion) {
    fail(source, "version = " + doc.at("version").dump() + "; this robossis reads version " + std::to_string(kVersion));
  }
  (void)Pose::checked(mounts.X_F_proximal.position, mounts.X_F_proximal.rotation, source + ": mount of proximal_bone");
  (void)Pose::checked(mounts.X_M_distal.position, mounts.X_M_distal.rotation, source + ": mount of distal_bone");
  MuscleSet set;
  if (doc.contains("curves")) set.curves = parse_curves(doc.at("curves"), source + " curves");
  if (doc.contains("resting_activation")) set.resting_activation = number(doc, "resting_activation", source);
  const auto frames = parse_frames(doc.at("frames"), mounts, source + " frame");
  const Json& muscles = doc.at("muscles");
  if (!muscles.is_array() || muscles.empty()) fail(source, "muscles must be a non-empty array");
  for (std::size_t i = 0; i < muscles.size(); ++i) {
    set.muscles.push_back(parse_muscle(muscles[i], frames, source + " muscle " + std::to_string(i)));
  }
  try {
    set.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(source + ": " + e.what());
  }
  return set;
}

MuscleSet load_muscle_set(const std::string& path, const FragmentMounts& mounts) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path + ": cannot open the muscle-set file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError(path + ": cannot read the muscle-set file");
  return parse_muscle_set(text.str(), mounts, path);
}

std::string default_muscle_set_path() {
  return (std::filesystem::path(default_robossis_urdf_path()).parent_path() / "thigh_muscles.json").string();
}

MuscleSet load_default_muscle_set(const FragmentMounts& mounts) {
  return load_muscle_set(default_muscle_set_path(), mounts);
}

}  // namespace robossis
