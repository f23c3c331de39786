/// @file
/// Internal URDF reading helpers (see urdf_reader.hpp for the error policy).
#include "urdf_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#if defined(__unix__) || defined(__APPLE__)
#include <dlfcn.h>
#endif

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "robossis/core/check.hpp"
#include "robossis/core/tolerances.hpp"

#if !defined(ROBOSSIS_DEFAULT_DATA_DIR) || !defined(ROBOSSIS_INSTALLED_DATA_DIR) || \
    !defined(ROBOSSIS_DATA_DIR_FROM_LIBDIR) || !defined(ROBOSSIS_DATA_DIR_FROM_BINDIR)
#error "the ROBOSSIS_*DATA_DIR* macros must be defined by src/urdf/CMakeLists.txt"
#endif

namespace robossis::urdf_detail {
namespace {

/// "joint 'leg1_theta'" / "link 'x'" / "<robot>" for the nearest named link/joint around `e`.
std::string owner_of(const TiXmlElement* e) {
  for (const TiXmlNode* n = e; n != nullptr; n = n->Parent()) {
    const TiXmlElement* el = n->ToElement();
    if (el == nullptr) continue;
    const std::string tag = el->ValueStr();
    if (tag == "link" || tag == "joint") {
      const char* name = el->Attribute("name");
      return tag + " '" + (name ? name : "") + "'";
    }
  }
  return "<robot>";
}

std::string where(const std::string& source, const TiXmlElement* e) {
  std::ostringstream s;
  s << source << ":" << e->Row() << ": " << owner_of(e) << " <" << e->ValueStr() << ">";
  return s.str();
}

/// Split on whitespace and parse each token as a finite double (locale-independent).
/// Returns false (and a reason) on any problem.
bool parse_numbers(const std::string& text, std::vector<double>& out, std::string& reason) {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= n) break;
    std::size_t j = i;
    while (j < n && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    const std::string token = text.substr(i, j - i);
    const char* first = token.data();
    const char* last = first + token.size();
    if (*first == '+') ++first;  // from_chars does not accept a leading '+'
    double v = 0.0;
    const auto res = std::from_chars(first, last, v);
    if (res.ec != std::errc() || res.ptr != last) {
      reason = "'" + token + "' is not a number";
      return false;
    }
    if (!std::isfinite(v)) {
      reason = "'" + token + "' is not a finite number";
      return false;
    }
    out.push_back(v);
    i = j;
  }
  return true;
}

struct NumericAttribute {
  const char* element;
  const char* attribute;
  int count;  ///< expected number of values
};

// Every numeric attribute urdfdom reads (urdf_model 1.0 / urdfdom 3.0).
constexpr NumericAttribute kNumericAttributes[] = {
    {"origin", "xyz", 3},
    {"origin", "rpy", 3},
    {"axis", "xyz", 3},
    {"limit", "lower", 1},
    {"limit", "upper", 1},
    {"limit", "effort", 1},
    {"limit", "velocity", 1},
    {"box", "size", 3},
    {"cylinder", "radius", 1},
    {"cylinder", "length", 1},
    {"sphere", "radius", 1},
    {"mesh", "scale", 3},
    {"mass", "value", 1},
    {"inertia", "ixx", 1},
    {"inertia", "ixy", 1},
    {"inertia", "ixz", 1},
    {"inertia", "iyy", 1},
    {"inertia", "iyz", 1},
    {"inertia", "izz", 1},
    {"dynamics", "damping", 1},
    {"dynamics", "friction", 1},
    {"color", "rgba", 4},
    {"mimic", "multiplier", 1},
    {"mimic", "offset", 1},
    {"calibration", "rising", 1},
    {"calibration", "falling", 1},
    {"safety_controller", "soft_lower_limit", 1},
    {"safety_controller", "soft_upper_limit", 1},
    {"safety_controller", "k_position", 1},
    {"safety_controller", "k_velocity", 1},
};

void check_numeric_attributes(const std::string& source, const TiXmlElement* e) {
  const std::string tag = e->ValueStr();
  for (const auto& na : kNumericAttributes) {
    if (tag != na.element) continue;
    const char* raw = e->Attribute(na.attribute);
    if (raw == nullptr) continue;  // absence is checked where it matters (limits) or defaulted by URDF
    const std::string text(raw);
    std::vector<double> values;
    std::string reason;
    ROBOSSIS_THROW_UNLESS(text.find_first_not_of(" \t\r\n") != std::string::npos,
                          where(source, e) << ": attribute " << na.attribute << "=\"" << text
                                           << "\" is empty; expected " << na.count << " finite number(s)");
    ROBOSSIS_THROW_UNLESS(parse_numbers(text, values, reason),
                          where(source, e) << ": attribute " << na.attribute << "=\"" << text << "\": " << reason
                                           << "; expected " << na.count << " finite number(s)");
    ROBOSSIS_THROW_UNLESS(static_cast<int>(values.size()) == na.count,
                          where(source, e) << ": attribute " << na.attribute << "=\"" << text << "\" has "
                                           << values.size() << " value(s); expected " << na.count);
  }
  for (const TiXmlElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    check_numeric_attributes(source, c);
  }
}

struct RequiredAttribute {
  const char* element;
  const char* attribute;
};

// Attributes urdfdom needs when the element is present (it logs and fails, or skips, without them).
constexpr RequiredAttribute kRequiredAttributes[] = {
    {"box", "size"},    {"cylinder", "radius"}, {"cylinder", "length"}, {"sphere", "radius"}, {"mesh", "filename"},
    {"mass", "value"},  {"inertia", "ixx"},     {"inertia", "ixy"},     {"inertia", "ixz"},   {"inertia", "iyy"},
    {"inertia", "iyz"}, {"inertia", "izz"},     {"color", "rgba"},      {"material", "name"},
};

void check_required_elements(const std::string& source, const TiXmlElement* e) {
  const std::string tag = e->ValueStr();
  for (const auto& ra : kRequiredAttributes) {
    if (tag != ra.element) continue;
    ROBOSSIS_THROW_UNLESS(e->Attribute(ra.attribute) != nullptr, where(source, e)
                                                                     << ": missing attribute " << ra.attribute
                                                                     << "; expected " << ra.attribute << "=\"...\"");
  }
  if (tag == "geometry") {
    const TiXmlElement* shape = e->FirstChildElement();
    ROBOSSIS_THROW_UNLESS(shape != nullptr, where(source, e)
                                                << ": no shape element; expected one of <box>, <cylinder>, "
                                                   "<sphere>, <mesh>");
    const std::string s = shape->ValueStr();
    ROBOSSIS_THROW_UNLESS(s == "box" || s == "cylinder" || s == "sphere" || s == "mesh",
                          where(source, e)
                              << ": shape <" << s << ">; expected one of <box>, <cylinder>, <sphere>, <mesh>");
  }
  if (tag == "inertial") {
    ROBOSSIS_THROW_UNLESS(e->FirstChildElement("mass") != nullptr && e->FirstChildElement("inertia") != nullptr,
                          where(source, e) << ": expected both <mass value=\"...\"/> and <inertia .../>");
  }
  for (const TiXmlElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    check_required_elements(source, c);
  }
}

/// A <material name="m"/> inside a <visual> without <color>/<texture> must name a top-level material.
void check_materials(const std::string& source, const TiXmlElement* robot) {
  std::set<std::string> defined;
  for (const TiXmlElement* m = robot->FirstChildElement("material"); m; m = m->NextSiblingElement("material")) {
    if (const char* n = m->Attribute("name")) defined.insert(n);
  }
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    for (const TiXmlElement* v = l->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual")) {
      const TiXmlElement* m = v->FirstChildElement("material");
      if (m == nullptr || m->FirstChildElement("color") || m->FirstChildElement("texture")) continue;
      const char* n = m->Attribute("name");
      ROBOSSIS_THROW_UNLESS(n != nullptr && defined.count(n) == 1,
                            where(source, m) << ": material '" << (n ? n : "")
                                             << "' has no <color>/<texture> and no top-level <material> of that name");
    }
  }
}

const std::set<std::string> kJointTypes{"revolute", "continuous", "prismatic", "fixed", "floating", "planar"};

/// Structural checks urdfdom would only print about (and then return null) or let through.
void check_raw_structure(const std::string& source, const TiXmlElement* robot) {
  std::set<std::string> links;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    ROBOSSIS_THROW_UNLESS(name != nullptr && *name != '\0',
                          source << ":" << l->Row() << ": <link> without a name attribute; expected name=\"...\"");
    ROBOSSIS_THROW_UNLESS(links.insert(name).second, source << ":" << l->Row() << ": link '" << name
                                                            << "' is defined twice; expected unique names");
  }
  std::set<std::string> joints;
  std::set<std::string> children;
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    ROBOSSIS_THROW_UNLESS(name != nullptr && *name != '\0',
                          source << ":" << j->Row() << ": <joint> without a name attribute; expected name=\"...\"");
    ROBOSSIS_THROW_UNLESS(joints.insert(name).second, source << ":" << j->Row() << ": joint '" << name
                                                             << "' is defined twice; expected unique names");
    const char* type = j->Attribute("type");
    ROBOSSIS_THROW_UNLESS(type != nullptr && kJointTypes.count(type) == 1,
                          source << ":" << j->Row() << ": joint '" << name << "' has type=\"" << (type ? type : "")
                                 << "\"; expected one of revolute, continuous, prismatic, fixed, floating, planar");
    for (const char* side : {"parent", "child"}) {
      const TiXmlElement* s = j->FirstChildElement(side);
      ROBOSSIS_THROW_UNLESS(s != nullptr, source << ":" << j->Row() << ": joint '" << name << "' has no <" << side
                                                 << "> element; expected <" << side << " link=\"...\"/>");
      const char* link = s->Attribute("link");
      ROBOSSIS_THROW_UNLESS(link != nullptr && links.count(link) == 1,
                            source << ":" << s->Row() << ": joint '" << name << "' <" << side << " link=\""
                                   << (link ? link : "") << "\">: no such link");
    }
    const char* child = j->FirstChildElement("child")->Attribute("link");
    ROBOSSIS_THROW_UNLESS(children.insert(child).second, source << ":" << j->Row() << ": joint '" << name << "': link '"
                                                                << child
                                                                << "' is already the child of another "
                                                                   "joint; expected one parent per link");
    parent_of[child] = j->FirstChildElement("parent")->Attribute("link");
    const std::string t(type);
    if (t == "revolute" || t == "prismatic") {
      const TiXmlElement* lim = j->FirstChildElement("limit");
      ROBOSSIS_THROW_UNLESS(lim != nullptr, source << ":" << j->Row() << ": joint '" << name << "' (" << t
                                                   << ") has no <limit> element; expected <limit lower=\"...\" "
                                                      "upper=\"...\" effort=\"...\" velocity=\"...\"/>");
      for (const char* a : {"lower", "upper", "effort", "velocity"}) {
        ROBOSSIS_THROW_UNLESS(lim->Attribute(a) != nullptr,
                              where(source, lim) << ": missing attribute " << a << "; expected a finite number");
      }
    }
  }
  std::string roots;
  int n_roots = 0;
  for (const std::string& l : links) {
    if (children.count(l) != 0) continue;
    roots += (n_roots++ ? ", '" : "'") + l + "'";
  }
  ROBOSSIS_THROW_UNLESS(n_roots == 1, source << ": " << (n_roots ? "links " + roots : std::string("no link"))
                                             << " without a parent joint; expected exactly one root link");
  // One parent per link and one root still allow a cycle away from the root (a -> b -> a, or a joint
  // whose parent is its child). urdfdom would link such links into a cycle of shared pointers (leaked; found
  // by fuzz_urdf): every link must reach the root.
  // Each walk up stops at the root or at a link an earlier walk saw reach it, so a long chain of links costs
  // one walk, not one per link.
  std::set<std::string> reaches_root;
  std::vector<const std::string*> walked;
  for (const auto& entry : parent_of) {
    const std::string& link = entry.first;
    walked.clear();
    for (auto at = parent_of.find(link); at != parent_of.end() && reaches_root.count(at->first) == 0;
         at = parent_of.find(at->second)) {
      walked.push_back(&at->first);
      ROBOSSIS_THROW_UNLESS(walked.size() <= links.size(),
                            source << ": link '" << link
                                   << "' is in a cycle of joints "
                                      "(its parents never reach the root); expected a tree");
    }
    for (const std::string* w : walked) reaches_root.insert(*w);
  }
}

/// Lines ('\n') in xml[from, to).
int lines_in(const std::string& xml, std::size_t from, std::size_t to) {
  return static_cast<int>(
      std::count(xml.begin() + static_cast<std::ptrdiff_t>(from), xml.begin() + static_cast<std::ptrdiff_t>(to), '\n'));
}

/// TinyXML (and urdfdom's own parse on top of it) recurses once per nesting level, so a deep enough
/// document overflows the stack. One flat pass over the text counts the element depth first, splitting the
/// markup as TinyXML does: comments end at "-->", CDATA at "]]>", a start tag (a letter, '_' or a non-ASCII
/// byte after '<') at the first '>' outside quotes (deeper unless it ends in "/>"), and anything else
/// (end tags, processing instructions, declarations) at the first '>', an end tag one level up. Where the
/// two could differ the scan ends a construct no later than TinyXML, so it may count more levels, never
/// fewer. Malformed markup is left for TinyXML to report.
void check_depth(const std::string& xml, const std::string& source) {
  const std::size_t n = xml.size();
  std::size_t i = 0;
  int line = 1;
  int depth = 0;
  // Moves i past the next `end` (or to the end of the text), counting lines.
  const auto skip_past = [&](const char* end) {
    const std::size_t k = xml.find(end, i);
    const std::size_t stop = k == std::string::npos ? n : k + std::strlen(end);
    line += lines_in(xml, i, stop);
    i = stop;
  };
  while (i < n) {
    const std::size_t lt = xml.find('<', i);
    if (lt == std::string::npos) break;
    line += lines_in(xml, i, lt);
    i = lt;
    if (xml.compare(i, 4, "<!--") == 0) {
      i += 4;
      skip_past("-->");
      continue;
    }
    if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i += 9;
      skip_past("]]>");
      continue;
    }
    const unsigned char next = i + 1 < n ? static_cast<unsigned char>(xml[i + 1]) : 0;
    if (!(next >= 127 || std::isalpha(next) || next == '_')) {
      if (next == '/') depth = std::max(0, depth - 1);
      i += 1;
      skip_past(">");
      continue;
    }
    const int tag_line = line;
    char quote = 0;
    std::size_t k = i + 1;
    for (; k < n; ++k) {
      const char c = xml[k];
      if (c == '\n') ++line;
      if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      }
    }
    if (!(k < n && xml[k - 1] == '/') && ++depth > kMaxElementDepth) {
      std::size_t e = i + 1;
      while (e < n && e < i + 64 && !std::isspace(static_cast<unsigned char>(xml[e])) && xml[e] != '>' && xml[e] != '/')
        ++e;
      ROBOSSIS_THROW_UNLESS(false, source << ":" << tag_line << ": element <" << xml.substr(i + 1, e - i - 1)
                                          << "> is nested " << depth << " elements deep; expected at most "
                                          << kMaxElementDepth << " (a URDF is a flat list of links and joints)");
    }
    i = k + 1;
  }
}

void check_raw(const std::string& xml, const std::string& source) {
  check_depth(xml, source);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    std::ostringstream s;
    s << source << " is not well-formed XML: " << doc.ErrorDesc() << " (row " << doc.ErrorRow() << ", column "
      << doc.ErrorCol() << ")";
    throw FileError(s.str());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr) throw FileError(source + " is not well-formed XML: no root element");
  ROBOSSIS_THROW_UNLESS(robot->ValueStr() == "robot",
                        source << ": root element is <" << robot->ValueStr() << ">; expected <robot>");
  const char* robot_name = robot->Attribute("name");
  ROBOSSIS_THROW_UNLESS(robot_name != nullptr && *robot_name != '\0',
                        source << ":" << robot->Row() << ": <robot> has no name attribute; expected name=\"...\"");
  check_raw_structure(source, robot);
  check_required_elements(source, robot);
  check_numeric_attributes(source, robot);
  check_materials(source, robot);
}

std::string why_suffix(const std::string& why) { return why.empty() ? std::string() : " (needed for " + why + ")"; }

}  // namespace

UrdfDocument read_urdf_string(const std::string& xml, const std::string& source) {
  check_raw(xml, source);
  UrdfDocument doc;
  doc.source = source;
  doc.model = urdf::parseURDF(xml);
  ROBOSSIS_THROW_UNLESS(doc.model != nullptr,
                        source << ": urdfdom rejected the model (its reason is logged above); expected a valid URDF");
  return doc;
}

UrdfDocument read_urdf_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError("URDF file '" + path + "' does not exist");
  if (std::filesystem::is_directory(path, ec)) throw FileError("URDF file '" + path + "' is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("URDF file '" + path + "' cannot be opened for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError("URDF file '" + path + "' could not be read");
  return read_urdf_string(text.str(), path);
}

namespace {

bool is_dir(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_directory(p, ec);
}

/// The file holding this code: the shared library it is linked into, or the program (static linking).
std::filesystem::path this_binary() {
#if defined(__unix__) || defined(__APPLE__)
  static const char marker = 0;  // any object defined in this binary
  Dl_info info{};
  if (dladdr(&marker, &info) != 0 && info.dli_fname != nullptr && std::strchr(info.dli_fname, '/') != nullptr) {
    std::error_code ec;
    const auto p = std::filesystem::canonical(info.dli_fname, ec);
    if (!ec) return p;
  }
#endif
#if defined(__linux__)
  // The main program: glibc's dladdr reports argv[0], which may be a bare name.
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) return exe;
#endif
  return {};
}

}  // namespace

std::string data_dir() {
  const char* env = std::getenv("ROBOSSIS_DATA_DIR");
  if (env != nullptr && *env != '\0') return env;
  // A package that carries its own copy (the Python package: <package>/urdf next to the extension), then
  // an installed tree, wherever it was installed to: <prefix>/lib/... or <prefix>/bin/... next to
  // <prefix>/share/robossis/urdf.
  const std::filesystem::path binary = this_binary();
  if (!binary.empty()) {
    for (const char* rel : {"urdf", ROBOSSIS_DATA_DIR_FROM_LIBDIR, ROBOSSIS_DATA_DIR_FROM_BINDIR}) {
      const auto candidate = (binary.parent_path() / rel).lexically_normal();
      if (is_dir(candidate) && std::filesystem::exists(candidate / "robossis.urdf")) return candidate.string();
    }
  }
  if (is_dir(ROBOSSIS_INSTALLED_DATA_DIR)) return ROBOSSIS_INSTALLED_DATA_DIR;
  return ROBOSSIS_DEFAULT_DATA_DIR;
}

std::string data_file(const std::string& file_name) { return data_dir() + "/" + file_name; }

bool has_link(const UrdfDocument& doc, const std::string& name) { return doc.model->getLink(name) != nullptr; }

bool has_joint(const UrdfDocument& doc, const std::string& name) { return doc.model->getJoint(name) != nullptr; }

const urdf::Link& require_link(const UrdfDocument& doc, const std::string& name, const std::string& why) {
  const auto link = doc.model->getLink(name);
  ROBOSSIS_THROW_UNLESS(link != nullptr, doc.source << ": missing link '" << name << "'" << why_suffix(why));
  return *link;
}

std::string joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

const urdf::Joint& require_joint(const UrdfDocument& doc, const std::string& name, const std::vector<int>& allowed,
                                 const std::string& why) {
  const auto joint = doc.model->getJoint(name);
  ROBOSSIS_THROW_UNLESS(joint != nullptr, doc.source << ": missing joint '" << name << "'" << why_suffix(why));
  bool ok = allowed.empty();
  for (int t : allowed) ok = ok || joint->type == t;
  if (!ok) {
    std::ostringstream expected;
    for (std::size_t k = 0; k < allowed.size(); ++k) expected << (k ? " or " : "") << joint_type_name(allowed[k]);
    ROBOSSIS_THROW_UNLESS(false, doc.source << ": joint '" << name << "' has type " << joint_type_name(joint->type)
                                            << "; expected " << expected.str() << why_suffix(why));
  }
  return *joint;
}

JointLimits require_limits(const UrdfDocument& doc, const urdf::Joint& joint) {
  ROBOSSIS_THROW_UNLESS(joint.limits != nullptr,
                        doc.source << ": joint '" << joint.name << "' has no <limit>; expected lower/upper limits");
  JointLimits l{joint.limits->lower, joint.limits->upper, joint.limits->effort, joint.limits->velocity};
  auto limit_text = [&](const char* attribute, double value) {
    std::ostringstream o;
    o << doc.source << ": joint '" << joint.name << "' <limit " << attribute << "=\"" << value << "\">";
    return o.str();
  };
  // Values that make no physical sense are refused here, once for every loader: a limit is a finite number,
  // a rating (effort, velocity) is not negative, and a range is one a real joint can have (an angle within
  // one turn either way, a travel within kMaxPrismaticTravel).
  ROBOSSIS_THROW_UNLESS(std::isfinite(l.lower), limit_text("lower", l.lower) << ": expected a finite number");
  ROBOSSIS_THROW_UNLESS(std::isfinite(l.upper), limit_text("upper", l.upper) << ": expected a finite number");
  ROBOSSIS_THROW_UNLESS(std::isfinite(l.effort) && l.effort >= 0.0,
                        limit_text("effort", l.effort) << ": expected a finite rating >= 0 [N or N m]");
  ROBOSSIS_THROW_UNLESS(std::isfinite(l.velocity) && l.velocity >= 0.0,
                        limit_text("velocity", l.velocity) << ": expected a finite rating >= 0 [m/s or rad/s]");
  const bool angular = joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS;
  const double bound = angular ? kMaxRevoluteLimit : kMaxPrismaticTravel;
  for (const auto& [attribute, value] : {std::pair<const char*, double>{"lower", l.lower}, {"upper", l.upper}}) {
    ROBOSSIS_THROW_UNLESS(std::abs(value) <= bound, limit_text(attribute, value)
                                                        << ": expected |" << attribute << "| <= " << bound
                                                        << (angular ? " rad (one turn)" : " m"));
  }
  ROBOSSIS_THROW_UNLESS(l.lower <= l.upper, doc.source << ": joint '" << joint.name << "' <limit lower=\"" << l.lower
                                                       << "\" upper=\"" << l.upper << "\">: expected lower <= upper");
  return l;
}

Vector3d to_vector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Pose to_pose(const urdf::Pose& p) {
  double x = 0, y = 0, z = 0, w = 1;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Quaterniond q(w, x, y, z);
  q.normalize();
  return {to_vector(p.position), q.toRotationMatrix()};
}

Pose joint_origin(const urdf::Joint& joint) { return to_pose(joint.parent_to_joint_origin_transform); }

Vector3d joint_axis(const UrdfDocument& doc, const urdf::Joint& joint) {
  const Vector3d a = to_vector(joint.axis);
  ROBOSSIS_THROW_UNLESS(a.norm() > kUrdfAxisNormFloor, doc.source << ": joint '" << joint.name << "' <axis xyz=\""
                                                                  << a.transpose()
                                                                  << "\"> is zero; expected a non-zero direction");
  return a.normalized();
}

const urdf::Joint* parent_joint(const UrdfDocument& doc, const std::string& link) {
  const auto l = doc.model->getLink(link);
  if (l == nullptr) return nullptr;
  return l->parent_joint.get();
}

Pose fixed_pose_in(const UrdfDocument& doc, const std::string& link, const std::string& ancestor) {
  (void)require_link(doc, link);
  (void)require_link(doc, ancestor);
  Pose X = Pose::identity();  // X_current_link
  std::string current = link;
  while (current != ancestor) {
    const urdf::Joint* j = parent_joint(doc, current);
    ROBOSSIS_THROW_UNLESS(j != nullptr, doc.source << ": link '" << link << "' is not a descendant of link '"
                                                   << ancestor << "'; expected it to be attached to '" << ancestor
                                                   << "' by fixed joints");
    ROBOSSIS_THROW_UNLESS(j->type == urdf::Joint::FIXED,
                          doc.source << ": joint '" << j->name << "' between link '" << link << "' and link '"
                                     << ancestor << "' has type " << joint_type_name(j->type)
                                     << "; expected fixed (the link must be rigidly attached)");
    X = joint_origin(*j) * X;
    current = j->parent_link_name;
  }
  return X;
}

std::vector<CollisionBox> collision_boxes(const UrdfDocument& doc, const std::string& link) {
  const urdf::Link& l = require_link(doc, link);
  std::vector<CollisionBox> boxes;
  std::vector<urdf::CollisionSharedPtr> all = l.collision_array;
  if (all.empty() && l.collision) all.push_back(l.collision);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const auto& c = all[k];
    ROBOSSIS_THROW_UNLESS(c && c->geometry, doc.source << ": link '" << link << "' <collision> #" << k
                                                       << " has no <geometry>; expected <box size=\"...\"/>");
    ROBOSSIS_THROW_UNLESS(c->geometry->type == urdf::Geometry::BOX,
                          doc.source << ": link '" << link << "' <collision> #" << k
                                     << " is not a <box>; expected <box size=\"...\"/>");
    const auto* box = static_cast<const urdf::Box*>(c->geometry.get());
    const Vector3d size = to_vector(box->dim);
    ROBOSSIS_THROW_UNLESS((size.array() > 0.0).all(), doc.source << ": link '" << link << "' <collision> #" << k
                                                                 << " <box size=\"" << size.transpose()
                                                                 << "\">: expected three sizes > 0 m");
    boxes.push_back({to_pose(c->origin), size});
  }
  ROBOSSIS_THROW_UNLESS(!boxes.empty(),
                        doc.source << ": link '" << link << "' has no <collision><box>; expected at least one");
  return boxes;
}

}  // namespace robossis::urdf_detail
