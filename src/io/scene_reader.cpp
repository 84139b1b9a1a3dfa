// tvplan io — the scene reader: RobS-style XML (dissertation ch. 4) to the SI model of model.h.
//
// The RobS system of the dissertation described scenes in XML with a DTD (section 9.1.1); its
// DTD is not printed there, so this format is rebuilt from what chapter 4 says a scene holds:
// a robot as a tree of links and joints (section 4.1; joints move about/along their local z
// axis after a fixed origin transform, Def. 4.6 dependency functions f_j(x) = a·x + b), link
// boundaries and mass properties (section 4.1.2), obstacles with a pose o_i(t) =
// (x, y, z, yaw, pitch, roll) and a maximal speed vector σ (section 4.2), start and goal time
// configurations (section 4.5) and the parameters of Table 8.1. schemas/FORMAT.md documents
// every element; schemas/tvplan-scene.xsd states the same structure for xmllint.
//
// Reading happens in two passes. The first checks structure against a table of element rules
// that mirrors the XSD (allowed attributes, required attributes, which children in which
// order and how many), so the reader accepts what the schema accepts. The second converts
// values to SI and checks what a schema cannot: ranges, the link tree, dependencies, limits,
// formulas and σ. Every problem is one InputError `file:line: message`.
#include <muParser.h>
#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "io/input_file.h"
#include "io/io.h"
#include "io/limits.h"
#include "io/mesh_file.h"
#include "io/numbers.h"
#include "io/urdf_reader.h"
#include "io/xml_words.h"
#include "model/build.h"

namespace tvplan {
namespace {

using io_detail::echo;
using io_detail::format_short;
using io_detail::NumberStatus;
using io_detail::xml_error_words;
using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

constexpr double kPi = 3.14159265358979323846;
constexpr int kMany = std::numeric_limits<int>::max();

std::string tag(const char* name) { return std::string("<") + name + ">"; }
std::string tag(const XMLElement* e) { return tag(e->Name()); }

/// "1 value", "2 values".
std::string count(int n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? separator : "") + items[i];
  return s;
}

// ---------------------------------------------------------------------------------------------
// Structure rules: the XSD's content models as a table.

struct AttributeRule {
  std::string name;
  bool required = false;
};
/// Children of an element come in groups, in the order of the groups; members of one group
/// may interleave. `min`/`max` bound the number of children of the group.
struct GroupRule {
  std::vector<std::string> members;
  int min = 0;
  int max = kMany;
};
struct ElementRule {
  std::vector<AttributeRule> attributes;
  std::vector<GroupRule> groups;
};
using Rules = std::map<std::string, ElementRule>;

Rules make_rules() {
  const std::vector<std::string> shapes = {"box", "cylinder", "sphere", "mesh"};
  const std::vector<AttributeRule> pose_coordinates = {{"x"}, {"y"}, {"z"}, {"yaw"}, {"pitch"}, {"roll"}};
  auto with = [](std::vector<AttributeRule> a, const std::vector<AttributeRule>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  Rules r;
  r["scene"] = {{},
                {{{"units"}, 0, 1},
                 {{"gravity"}, 0, 1},
                 {{"parameters"}, 0, 1},
                 {{"camera"}, 0, 1},
                 {{"robot"}, 1, kMany},
                 {{"obstacle"}, 0, kMany},
                 {{"task"}, 1, kMany}}};
  r["units"] = {{{"length"}, {"angle"}}, {}};
  r["gravity"] = {{{"xyz", true}}, {}};
  r["parameters"] = {{{"trajectory_type"},
                      {"precision"},
                      {"collision_factor"},
                      {"collision_exponent"},
                      {"torque_factor"},
                      {"torque_exponent"},
                      {"epsilon"},
                      {"zero"},
                      {"step_size_revolute"},
                      {"step_size_prismatic"},
                      {"step_size_time"},
                      {"time_distance"},
                      {"search"},
                      {"random_start"},
                      {"max_random"},
                      {"random_set"},
                      {"time_limit"},
                      {"seed"},
                      {"optimise"},
                      {"optimise_budget"},
                      {"clearance"},
                      {"planner"},
                      {"dkp_mode"}},
                     {}};
  r["camera"] = {{{"eye"}, {"target"}, {"up"}, {"fov"}}, {}};
  r["robot"] = {{{"name", true}},
                {{{"origin"}, 0, 1},
                 {{"link"}, 1, kMany},
                 {{"joint"}, 0, kMany},
                 {{"self_collision"}, 0, 1},
                 {{"exclude_obstacle"}, 0, kMany},
                 {{"planar_base"}, 0, 1}}};
  // A robot from a URDF file (urdf_reader.h): what the file lacks, the scene adds or overrides.
  r["robot urdf"] = {{{"name", true}, {"urdf", true}},
                     {{{"origin"}, 0, 1},
                      {{"package"}, 0, kMany},
                      {{"srdf"}, 0, 1},
                      {{"link_override"}, 0, kMany},
                      {{"joint_override"}, 0, kMany},
                      {{"disable_collisions"}, 0, kMany},
                      {{"disable_obstacle_collisions"}, 0, kMany}}};
  r["disable_obstacle_collisions"] = {{{"link", true}, {"obstacle", true}}, {}};
  r["disable_collisions"] = {{{"link1", true}, {"link2", true}, {"reason"}}, {}};
  r["package"] = {{{"name", true}, {"path", true}}, {}};
  r["srdf"] = {{{"file", true}}, {}};
  r["link_override"] = {{{"name", true}, {"collision_centre", true}}, {}};
  r["joint_override"] = {{{"name", true}, {"lower"}, {"upper"}, {"effort"}, {"velocity"}, {"acceleration"}}, {}};
  r["origin"] = {{{"xyz"}, {"rpy"}}, {}};
  r["link"] = {{{"name", true}}, {{shapes, 0, kMany}, {{"inertial"}, 0, 1}, {{"collision_centre"}, 0, 1}}};
  r["box"] = {{{"size", true}, {"xyz"}, {"rpy"}}, {}};
  r["cylinder"] = {{{"radius", true}, {"length", true}, {"xyz"}, {"rpy"}, {"segments"}}, {}};
  r["sphere"] = {{{"radius", true}, {"xyz"}, {"segments"}}, {}};
  r["mesh"] = {{{"file", true}, {"scale"}, {"xyz"}, {"rpy"}}, {}};
  r["inertial"] = {{{"mass"}, {"com"}, {"inertia"}, {"density"}}, {}};
  r["collision_centre"] = {{{"xyz", true}}, {}};
  r["joint"] = {{{"name", true}, {"type", true}, {"parent", true}, {"child", true}},
                {{{"origin", "dh"}, 0, 1}, {{"limit"}, 1, 1}, {{"follows"}, 0, 1}}};
  r["dh"] = {{{"a"}, {"alpha"}, {"d"}, {"theta"}}, {}};
  r["limit"] = {{{"lower", true}, {"upper", true}, {"effort", true}, {"velocity"}, {"acceleration"}}, {}};
  r["follows"] = {{{"joint", true}, {"factor"}, {"offset"}}, {}};
  r["self_collision"] = {{{"exclude_adjacent"}}, {{{"exclude"}, 0, kMany}}};
  r["exclude"] = {{{"link1", true}, {"link2", true}}, {}};
  r["exclude_obstacle"] = {{{"link", true}, {"obstacle", true}}, {}};
  // Issue 16: a planar mobile base over prismatic joints x, y (and a revolute heading).
  r["planar_base"] = {{{"x", true}, {"y", true}, {"heading"}, {"max_speed", true}, {"max_acceleration", true}, {"max_turn_rate"}, {"drive"}},
                      {{{"wheels"}, 0, 1}}};
  r["wheels"] = {{{"separation", true}, {"max_speed", true}, {"max_acceleration", true}}, {}};
  r["obstacle"] = {{{"name", true}}, {{shapes, 1, kMany}, {{"pose", "formula", "keyframes"}, 0, 1}, {{"stream"}, 0, 1}}};
  r["stream"] = {{{"count", true}, {"interval", true}}, {}};
  r["pose"] = {pose_coordinates, {}};
  r["formula"] = {with(pose_coordinates, {{"period"}}), {{{"max_speed"}, 1, 1}}};
  r["max_speed"] = {{{"translational", true}, {"rotational", true}}, {}};
  r["keyframes"] = {{{"period"}}, {{{"keyframe"}, 1, kMany}}};
  r["keyframe"] = {with({{"t", true}}, pose_coordinates), {}};
  r["task"] = {{{"name", true}, {"robot"}, {"priority"}}, {{{"start"}, 1, 1}, {{"via"}, 0, kMany}, {{"goal"}, 1, 1}}};
  r["start"] = {{{"t", true}, {"q", true}, {"velocity"}}, {}};  // velocity: issue 16
  // Issue 17: a goal time window (t_min, t_max, or t="free"), a moving goal (<q_formula> per
  // configuration dimension instead of q) and via points.
  r["goal"] = {{{"t"}, {"t_min"}, {"t_max"}, {"q"}, {"velocity"}}, {{{"q_formula"}, 0, kMany}}};
  r["q_formula"] = {{{"dof", true}, {"q", true}}, {}};
  r["via"] = {{{"t"}, {"t_min"}, {"t_max"}, {"q", true}, {"velocity"}}, {}};
  return r;
}

// ---------------------------------------------------------------------------------------------

/// A formula obstacle waiting for the σ check, which needs the tasks' time span.
struct CompiledFormula {
  std::string attribute;
  std::unique_ptr<mu::Parser> parser;
  std::unique_ptr<double> t;  ///< the variable `t` the parser reads (stable address)
};
struct PendingSigmaCheck {
  const XMLElement* formula = nullptr;
  const XMLElement* max_speed = nullptr;
  std::vector<CompiledFormula> formulas;
  double period = 0;
  std::shared_ptr<const ObstacleMotion> motion;
  MaxSpeed declared;
  double lead = 0;  ///< [s] a <stream>'s last copy reads the formula this long before the tasks' span
};

/// A robot's elements by link and joint index, and its links and joints by name.
struct RobotElements {
  std::vector<const XMLElement*> links;
  std::vector<const XMLElement*> joints;
  std::map<std::string, int> link_index;
  std::map<std::string, int> joint_index;
};

class SceneParser {
 public:
  SceneParser(const std::string& path, const ReadOptions& options)
      : file_(path), options_(options), rules_(make_rules()) {
    if (options.max_sigma_samples < 1) throw InputError("ReadOptions: max_sigma_samples must be at least 1");
    dir_ = std::filesystem::path(path).parent_path();
  }

  Scene parse(const std::string& text);

 private:
  // --- failing ---
  [[noreturn]] void fail(int line, const std::string& message) const { throw InputError(file_, line, message); }
  [[noreturn]] void fail(const XMLElement* e, const std::string& message) const { fail(e->GetLineNum(), message); }
  [[noreturn]] void fail_attr(const XMLElement* e, const XMLAttribute* a, const std::string& message) const {
    fail(a->GetLineNum(), tag(e) + " attribute " + a->Name() + "=\"" + echo(a->Value()) + "\": " + message);
  }
  [[noreturn]] void fail_attr(const XMLElement* e, const char* name, const std::string& message) const {
    fail_attr(e, e->FindAttribute(name), message);
  }

  // --- structure ---
  void check_structure(const XMLElement* e) const;

  // --- attribute values ---
  const XMLAttribute* required(const XMLElement* e, const char* name) const {
    const XMLAttribute* a = e->FindAttribute(name);
    if (a == nullptr) fail(e, tag(e) + " needs attribute '" + name + "'");
    return a;
  }
  double number(const XMLElement* e, const XMLAttribute* a) const {
    double v = 0;
    switch (io_detail::parse_number(a->Value(), v)) {
      case NumberStatus::Ok: return v;
      case NumberStatus::NotANumber: fail_attr(e, a, "not a number");
      case NumberStatus::NotFinite: fail_attr(e, a, "not a finite number");
    }
    return v;
  }
  double number(const XMLElement* e, const char* name) const { return number(e, required(e, name)); }
  double number(const XMLElement* e, const char* name, double fallback) const {
    const XMLAttribute* a = e->FindAttribute(name);
    return a ? number(e, a) : fallback;
  }
  std::vector<double> numbers(const XMLElement* e, const XMLAttribute* a, int count) const;
  Eigen::Vector3d vec3(const XMLElement* e, const char* name, const Eigen::Vector3d& fallback) const {
    const XMLAttribute* a = e->FindAttribute(name);
    if (a == nullptr) return fallback;
    const std::vector<double> v = numbers(e, a, 3);
    return {v[0], v[1], v[2]};
  }
  std::uint64_t unsigned_integer(const XMLElement* e, const char* name, std::uint64_t fallback) const;
  bool boolean(const XMLElement* e, const char* name, bool fallback) const;
  std::string choice(const XMLElement* e, const char* name, const std::vector<std::string>& options,
                     const std::string& fallback) const;
  std::string name_of(const XMLElement* e, const char* attribute = "name") const;

  double positive(const XMLElement* e, const char* name, double fallback) const {
    const double v = number(e, name, fallback);
    if (e->FindAttribute(name) && !(v > 0)) fail_attr(e, name, "must be positive");
    return v;
  }
  double non_negative(const XMLElement* e, const char* name, double fallback) const {
    const double v = number(e, name, fallback);
    if (e->FindAttribute(name) && v < 0) fail_attr(e, name, "must not be negative");
    return v;
  }

  /// A length `si` [m] read from `a`, held to limits::kMaxLength: beyond it doubles no longer
  /// resolve the millimetres a robot needs (and FCL's bounding-volume fits overflow). Every
  /// length read widens the scene's extent, which bounds the precision from below.
  double length(const XMLElement* e, const XMLAttribute* a, double si) const {
    if (!(std::abs(si) <= limits::kMaxLength))
      fail_attr(e, a, format_short(si) + " m is beyond the limit of " + format_short(limits::kMaxLength) +
                          " m for any coordinate or size");
    extent_ = std::max(extent_, std::abs(si));
    return si;
  }
  double length(const XMLElement* e, const char* name, double fallback) const {
    const XMLAttribute* a = e->FindAttribute(name);
    return a ? length(e, a, number(e, a) * units_.length) : fallback;
  }
  /// An optional vector of lengths [m] (fallback already SI).
  Eigen::Vector3d length_vec3(const XMLElement* e, const char* name, const Eigen::Vector3d& fallback) const {
    const XMLAttribute* a = e->FindAttribute(name);
    if (a == nullptr) return fallback;
    const std::vector<double> v = numbers(e, a, 3);
    return {length(e, a, v[0] * units_.length), length(e, a, v[1] * units_.length), length(e, a, v[2] * units_.length)};
  }
  /// A time [s] read from `a`, held to limits::kMaxTime: the span a plan covers bounds its work.
  double time(const XMLElement* e, const XMLAttribute* a) const {
    const double t = number(e, a);
    if (!(std::abs(t) <= limits::kMaxTime))
      fail_attr(e, a, "beyond the limit of " + format_short(limits::kMaxTime) + " s for times and periods");
    return t;
  }

  /// xyz [length] and rpy = roll pitch yaw [angle], R = Rz(yaw)·Ry(pitch)·Rx(roll) as for obstacles.
  Pose xyz_rpy(const XMLElement* e) const {
    const Eigen::Vector3d xyz = length_vec3(e, "xyz", Eigen::Vector3d::Zero());
    const Eigen::Vector3d rpy = vec3(e, "rpy", Eigen::Vector3d::Zero()) * units_.angle;
    PoseCoordinates c;
    c.x = xyz.x(), c.y = xyz.y(), c.z = xyz.z(), c.roll = rpy.x(), c.pitch = rpy.y(), c.yaw = rpy.z();
    return to_pose(c);
  }
  PoseCoordinates pose_coordinates(const XMLElement* e) const {
    PoseCoordinates c;
    c.x = length(e, "x", 0);
    c.y = length(e, "y", 0);
    c.z = length(e, "z", 0);
    c.yaw = number(e, "yaw", 0) * units_.angle;
    c.pitch = number(e, "pitch", 0) * units_.angle;
    c.roll = number(e, "roll", 0) * units_.angle;
    return c;
  }

  // --- scene parts ---
  void parse_units(const XMLElement* e);
  void parse_parameters(const XMLElement* e, PlannerParameters& p) const;
  void parse_camera(const XMLElement* e, CameraSettings& c) const;
  RobotModel parse_robot(const XMLElement* e) const;
  /// <robot urdf="…">: the URDF robot (urdf_reader.h) with the scene's additions.
  RobotModel parse_urdf_robot(const XMLElement* e) const;
  io_detail::PackagePaths parse_packages(const XMLElement* e) const;
  void apply_overrides(const XMLElement* e, const io_detail::UrdfRobot& urdf, RobotModel& robot) const;
  /// Fails at the first <`child`> of `e` beyond `limit` of them.
  void check_count(const XMLElement* e, const char* child, int limit, const std::string& what) const;
  void parse_links(const XMLElement* e, RobotModel& robot, RobotElements& xml) const;
  void parse_joints(const XMLElement* e, RobotModel& robot, RobotElements& xml) const;
  JointType joint_type(const XMLElement* e) const;
  int link_named(const XMLElement* e, const char* attribute, const RobotModel& robot, const RobotElements& xml) const;
  void parse_limit(const XMLElement* limit, Joint& j) const;
  [[noreturn]] void fail_tree(const RobotModel& robot, const RobotElements& xml, const TreeFault& fault) const;
  void parse_dofs(RobotModel& robot, const RobotElements& xml) const;
  /// A robot's <self_collision>: whether adjacent links stay excluded, and the pairs it excludes.
  struct SelfCollision {
    bool exclude_adjacent = true;
    std::vector<std::pair<int, int>> excluded;  ///< link index pairs (a < b)
  };
  SelfCollision parse_self_collision(const XMLElement* e, const RobotModel& robot, const RobotElements& xml) const;
  static void apply_self_collision(const SelfCollision& sc, RobotModel& robot);
  Shape parse_shape(const XMLElement* e) const;
  /// Adds a shape's `n` triangles to the scene's, held to limits::kSceneTriangles.
  void count_triangles(const XMLElement* e, std::int64_t n) const;
  void parse_inertial(const XMLElement* e, Link& link) const;
  Obstacle parse_obstacle(const XMLElement* e, std::vector<PendingSigmaCheck>& pending) const;
  std::shared_ptr<const ObstacleMotion> parse_formula(const XMLElement* e, PendingSigmaCheck& check) const;
  void parse_optimisation(const XMLElement* p, OptimisationSettings& o) const {
    o.source_line = p->GetLineNum();
    if (const XMLAttribute* a = p->FindAttribute("optimise")) o.criteria = a->Value();
    if (const XMLAttribute* a = p->FindAttribute("optimise_budget")) {
      o.budget = time(p, a);
      if (!(o.budget >= 0)) fail_attr(p, a, "the optimisation budget must be at least 0 s");
    }
    if (const XMLAttribute* a = p->FindAttribute("clearance")) {
      o.clearance = number(p, a) * units_.length;
      if (!(o.clearance > 0)) fail_attr(p, a, "the clearance must be positive");
    }
  }
  void parse_task_timing(const XMLElement* goal, const XMLElement* start, const RobotModel& robot, Task& task) const;
  Via parse_via(const XMLElement* v, const RobotModel& robot, const Task& task) const;
  void parse_moving_goal(const XMLElement* goal, const RobotModel& robot, Task& task) const;
  void check_moving_goal(const XMLElement* goal, const RobotModel& robot, const Task& task) const;
  std::shared_ptr<const ObstacleMotion> parse_keyframes(const XMLElement* e, MaxSpeed& sigma) const;
  Task parse_task(const XMLElement* e, const Scene& scene) const;
  Eigen::VectorXd parse_configuration(const XMLElement* e, const RobotModel& robot, const std::string& task) const;
  void parse_planner_choice(const XMLElement* e, PlannerParameters& p) const;
  PlanarBase parse_planar_base(const XMLElement* e, const RobotModel& robot) const;
  void parse_drive(const XMLElement* e, PlanarBase& b) const;
  void parse_end_velocities(const XMLElement* start, const XMLElement* goal, const RobotModel& robot, Task& task) const;
  Eigen::VectorXd parse_velocity(const XMLElement* e, const RobotModel& robot, const std::string& task) const;
  void check_sigma(PendingSigmaCheck& check, double t0, double t1, int max_samples) const;
  void check_precision(const XMLElement* root, double precision) const;
  void add_obstacle(const XMLElement* e, Obstacle obstacle, std::vector<PendingSigmaCheck>& pending,
                    std::vector<Obstacle>& obstacles);
  void add_stream(const XMLElement* e, const XMLElement* stream, const Obstacle& obstacle,
                  std::vector<PendingSigmaCheck>& pending, std::vector<Obstacle>& obstacles) const;
  void parse_obstacle_exclusions(const XMLElement* root, Scene& scene) const;
  std::vector<int> obstacles_named(const XMLElement* e, const XMLAttribute* a, const Scene& scene) const;

  double unit_of(JointType type) const { return is_rotational(type) ? units_.angle : units_.length; }
  const std::string& unit_name(JointType type) const {
    return is_rotational(type) ? units_.angle_name : units_.length_name;
  }

  std::string file_;
  ReadOptions options_;
  std::filesystem::path dir_;
  Rules rules_;
  Units units_;
  /// Per <obstacle> element name: its first index in Scene::obstacles and how many it became
  /// (a <stream>'s copies, else 1).
  std::map<std::string, std::pair<int, int>> obstacle_elements_;
  mutable double extent_ = 0;          ///< the largest coordinate or size read so far [m]
  mutable std::int64_t triangles_ = 0;  ///< of all shapes read so far
  /// Per robot read so far: its link names besides its links' own (a URDF robot's links merged
  /// away by fixed joints), for <exclude_obstacle>.
  mutable std::vector<std::map<std::string, int>> link_aliases_;
};

std::vector<double> SceneParser::numbers(const XMLElement* e, const XMLAttribute* a, int count) const {
  const auto pieces = io_detail::split_whitespace(a->Value());
  if (count >= 0 && static_cast<int>(pieces.size()) != count)
    fail_attr(e, a, "needs " + std::to_string(count) + " numbers, found " + std::to_string(pieces.size()));
  std::vector<double> values;
  for (std::string_view piece : pieces) {
    double v = 0;
    switch (io_detail::parse_number(piece, v)) {
      case NumberStatus::Ok: break;
      case NumberStatus::NotANumber: fail_attr(e, a, "'" + echo(std::string(piece)) + "' is not a number");
      case NumberStatus::NotFinite: fail_attr(e, a, "'" + echo(std::string(piece)) + "' is not a finite number");
    }
    values.push_back(v);
  }
  return values;
}

std::uint64_t SceneParser::unsigned_integer(const XMLElement* e, const char* name, std::uint64_t fallback) const {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) return fallback;
  std::string_view s = io_detail::trim(a->Value());
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::uint64_t v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    fail_attr(e, a, "not a non-negative integer");
  return v;
}

bool SceneParser::boolean(const XMLElement* e, const char* name, bool fallback) const {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) return fallback;
  const std::string_view s = io_detail::trim(a->Value());
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  fail_attr(e, a, "expected true or false");
}

std::string SceneParser::choice(const XMLElement* e, const char* name, const std::vector<std::string>& options,
                                const std::string& fallback) const {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) return fallback;
  const std::string s(io_detail::trim(a->Value()));
  if (std::find(options.begin(), options.end(), s) != options.end()) return s;
  fail_attr(e, a, "expected one of " + join(options, ", "));
}

std::string SceneParser::name_of(const XMLElement* e, const char* attribute) const {
  const XMLAttribute* a = required(e, attribute);
  const std::string s = a->Value();
  // Names become CSV column names and file names: keep them to identifier-like characters.
  auto ok_first = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  auto ok_rest = [&](char c) { return ok_first(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-'; };
  if (s.empty() || !ok_first(s[0]) || !std::all_of(s.begin() + 1, s.end(), ok_rest))
    fail_attr(e, a, "a name starts with a letter or '_' and continues with letters, digits, '_', '.' or '-'");
  if (s.size() > limits::kNameCharacters)
    fail_attr(e, a, "a name has at most " + std::to_string(limits::kNameCharacters) + " characters, this one " + std::to_string(s.size()));
  return s;
}

void SceneParser::check_structure(const XMLElement* e) const {
  const bool urdf_robot = std::string(e->Name()) == "robot" && e->FindAttribute("urdf");
  const auto found = rules_.find(urdf_robot ? "robot urdf" : e->Name());
  const ElementRule& rule = found->second;  // callers check that the element is known
  std::vector<std::string> allowed_attributes;
  for (const AttributeRule& r : rule.attributes) allowed_attributes.push_back(r.name);
  for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    if (std::find(allowed_attributes.begin(), allowed_attributes.end(), a->Name()) == allowed_attributes.end())
      fail(a->GetLineNum(), "unknown attribute '" + echo(a->Name()) + "' of " + tag(e) +
                                (allowed_attributes.empty() ? " (it takes none)" : " (allowed: " + join(allowed_attributes, ", ") + ")"));
  }
  for (const AttributeRule& r : rule.attributes)
    if (r.required) required(e, r.name.c_str());

  std::vector<std::string> allowed_children;
  for (const GroupRule& g : rule.groups) allowed_children.insert(allowed_children.end(), g.members.begin(), g.members.end());
  std::vector<int> counts(rule.groups.size(), 0);
  int current_group = 0;
  std::string last_name;
  for (const XMLNode* n = e->FirstChild(); n; n = n->NextSibling()) {
    if (n->ToComment()) continue;
    if (const auto* text = n->ToText()) {
      const std::string_view s = io_detail::trim(text->Value());
      if (!s.empty()) fail(n->GetLineNum(), "unexpected text '" + std::string(s.substr(0, 40)) + "' in " + tag(e));
      continue;
    }
    const XMLElement* child = n->ToElement();
    if (child == nullptr) fail(n->GetLineNum(), "unexpected markup in " + tag(e));
    int group = -1;
    for (std::size_t g = 0; g < rule.groups.size(); ++g) {
      const auto& m = rule.groups[g].members;
      if (std::find(m.begin(), m.end(), child->Name()) != m.end()) group = static_cast<int>(g);
    }
    if (group < 0)
      fail(child, "unknown element <" + echo(child->Name()) + "> in " + tag(e) +
                      (allowed_children.empty() ? " (it takes no elements)" : " (allowed: " + join(allowed_children, ", ") + ")"));
    if (group < current_group) fail(child, tag(child) + " must come before " + tag(last_name.c_str()) + " in " + tag(e));
    if (group > current_group || last_name.empty()) last_name = child->Name();
    current_group = group;
    const GroupRule& g = rule.groups[group];
    if (++counts[group] > g.max) {
      std::vector<std::string> tags;
      for (const auto& m : g.members) tags.push_back(tag(m.c_str()));
      fail(child, tag(e) + " may have only one " + (tags.size() == 1 ? tags[0] : "of " + join(tags, ", ")));
    }
    check_structure(child);
  }
  for (std::size_t g = 0; g < rule.groups.size(); ++g) {
    const GroupRule& group = rule.groups[g];
    if (counts[g] >= group.min) continue;
    std::vector<std::string> tags;
    for (const auto& m : group.members) tags.push_back(tag(m.c_str()));
    if (tags.size() > 1)
      fail(e, tag(e) + " needs at least one of " + join(tags, ", "));
    fail(e, tag(e) + (group.max == 1 ? " needs a " : " needs at least one ") + tags[0]);
  }
}

// ---------------------------------------------------------------------------------------------

void SceneParser::parse_units(const XMLElement* e) {
  units_.length_name = choice(e, "length", {"m", "cm", "mm"}, "m");
  units_.angle_name = choice(e, "angle", {"rad", "deg"}, "rad");
  units_.length = units_.length_name == "m" ? 1 : units_.length_name == "cm" ? 0.01 : 0.001;
  units_.angle = units_.angle_name == "rad" ? 1 : kPi / 180;
}

void SceneParser::parse_parameters(const XMLElement* e, PlannerParameters& p) const {
  const std::string type = choice(e, "trajectory_type", {"cubic_point_to_point", "bang_bang_point_to_point", "bang_bang_path"},
                                  "bang_bang_path");
  p.trajectory_type = type == "cubic_point_to_point"       ? TrajectoryType::CubicPointToPoint
                      : type == "bang_bang_point_to_point" ? TrajectoryType::BangBangPointToPoint
                                                           : TrajectoryType::BangBangPath;
  // Table 8.1: the precision and the step sizes are given in the scene's units.
  p.precision = positive(e, "precision", p.precision / units_.length) * units_.length;
  p.collision_factor = non_negative(e, "collision_factor", p.collision_factor);
  p.collision_exponent = positive(e, "collision_exponent", p.collision_exponent);
  p.torque_factor = non_negative(e, "torque_factor", p.torque_factor);
  p.torque_exponent = positive(e, "torque_exponent", p.torque_exponent);
  p.epsilon = non_negative(e, "epsilon", p.epsilon);
  p.zero = non_negative(e, "zero", p.zero);
  p.step_size_revolute = positive(e, "step_size_revolute", p.step_size_revolute / units_.angle) * units_.angle;
  p.step_size_prismatic = positive(e, "step_size_prismatic", p.step_size_prismatic / units_.length) * units_.length;
  p.step_size_time = positive(e, "step_size_time", p.step_size_time);
  p.time_distance = positive(e, "time_distance", p.time_distance);
  const std::string search = choice(e, "search", {"bottom_up", "top_down", "best"}, "bottom_up");
  p.search = search == "bottom_up" ? SearchStrategy::BottomUp : search == "top_down" ? SearchStrategy::TopDown : SearchStrategy::Best;
  p.random_start = boolean(e, "random_start", p.random_start);
  // The random moves cost time and the random set memory: both are bounded (limits.h).
  const std::uint64_t max_random = unsigned_integer(e, "max_random", static_cast<std::uint64_t>(p.max_random));
  if (max_random > static_cast<std::uint64_t>(limits::kMaxRandom))
    fail_attr(e, "max_random", "must be at most " + std::to_string(limits::kMaxRandom));
  p.max_random = static_cast<int>(max_random);
  const std::uint64_t random_set = unsigned_integer(e, "random_set", static_cast<std::uint64_t>(p.random_set));
  if (random_set < 1 || random_set > static_cast<std::uint64_t>(limits::kMaxRandomSet))
    fail_attr(e, "random_set", "must be between 1 and " + std::to_string(limits::kMaxRandomSet) + " (trajectories held at once)");
  p.random_set = static_cast<int>(random_set);
  for (const char* name : {"step_size_time", "time_distance"})
    if (e->FindAttribute(name) && number(e, name) < limits::kMinTimeDistance)
      fail_attr(e, name, "must be at least " + format_short(limits::kMinTimeDistance) + " s");
  p.time_limit = positive(e, "time_limit", p.time_limit);
  p.seed = unsigned_integer(e, "seed", p.seed);
  parse_planner_choice(e, p);
}

// Issue 16: which planner, and DKP's mode (seed 002, IV-D).
void SceneParser::parse_planner_choice(const XMLElement* e, PlannerParameters& p) const {
  const std::string planner = choice(e, "planner", {"base_points", "dkp"}, "base_points");
  p.planner = planner == "dkp" ? PlannerKind::Dkp : PlannerKind::BasePoints;
  const std::string mode = choice(e, "dkp_mode", {"optimal", "greedy", "backtracking"}, "optimal");
  p.dkp_mode = mode == "greedy" ? DkpMode::Greedy : mode == "backtracking" ? DkpMode::Backtracking : DkpMode::Optimal;
}

void SceneParser::parse_camera(const XMLElement* e, CameraSettings& c) const {
  const bool has_eye = e->FindAttribute("eye") != nullptr, has_target = e->FindAttribute("target") != nullptr;
  if (has_eye != has_target) fail(e, "<camera> needs both eye and target, or neither (automatic framing)");
  c.automatic = !has_eye;
  c.eye = length_vec3(e, "eye", c.eye);
  c.target = length_vec3(e, "target", c.target);
  c.up = vec3(e, "up", c.up);
  const double fov = number(e, "fov", c.fov_deg * kPi / 180 / units_.angle) * units_.angle * 180 / kPi;
  if (!(fov > 0 && fov < 180)) fail_attr(e, "fov", "must lie between 0 and 180 degrees");
  c.fov_deg = fov;
  if (c.up.norm() == 0) fail_attr(e, "up", "must not be the zero vector");
  if (!c.automatic) {
    const Eigen::Vector3d view = c.target - c.eye;
    if (view.norm() == 0) fail_attr(e, "target", "must differ from eye");
    // sin of the angle between view and up; below 1e-9 no image plane orientation follows.
    if (view.normalized().cross(c.up.normalized()).norm() < 1e-9) fail_attr(e, "up", "is parallel to the viewing direction");
  }
}

Shape SceneParser::parse_shape(const XMLElement* e) const {
  Shape s;
  s.source_line = e->GetLineNum();
  s.X_FS = xyz_rpy(e);
  const std::string kind = e->Name();
  // The triangles of a tessellation (tessellate.cpp) are counted against the scene's budget
  // before they are made.
  auto segments = [&](bool sphere) {
    const std::uint64_t n = unsigned_integer(e, "segments", kDefaultSegments);
    if (n < 3 || n > static_cast<std::uint64_t>(limits::kMaxSegments))
      fail_attr(e, "segments", "must be between 3 and " + std::to_string(limits::kMaxSegments));
    const std::int64_t bands = std::max<std::int64_t>(2, static_cast<std::int64_t>(n) / 2);
    count_triangles(e, sphere ? 2 * static_cast<std::int64_t>(n) * (bands - 1) : 4 * static_cast<std::int64_t>(n));
    return static_cast<int>(n);
  };
  auto positive_length = [&](const char* name) { return length(e, required(e, name), positive(e, name, 0) * units_.length); };
  if (kind == "box") {
    const XMLAttribute* a = required(e, "size");
    const std::vector<double> size = numbers(e, a, 3);
    if (!(size[0] > 0 && size[1] > 0 && size[2] > 0)) fail_attr(e, a, "every edge length must be positive");
    s.kind = Shape::Kind::Box;
    s.box_size = length_vec3(e, "size", Eigen::Vector3d::Zero());
    count_triangles(e, 12);
    s.mesh = tessellate_box(s.box_size);
  } else if (kind == "cylinder") {
    s.kind = Shape::Kind::Cylinder;
    s.radius = positive_length("radius");
    s.length = positive_length("length");
    s.mesh = tessellate_cylinder(s.radius, s.length, segments(false));
  } else if (kind == "sphere") {
    s.kind = Shape::Kind::Sphere;
    s.radius = positive_length("radius");
    s.mesh = tessellate_sphere(s.radius, segments(true));
  } else {
    s.kind = Shape::Kind::Mesh;
    const XMLAttribute* file = required(e, "file");
    const double scale = positive(e, "scale", 1);
    const std::filesystem::path written(file->Value());
    if (written.empty()) fail_attr(e, file, "names no file");
    const std::filesystem::path resolved = written.is_absolute() ? written : (dir_ / written).lexically_normal();
    s.mesh_file = resolved.string();
    // A file that states its unit (COLLADA) arrives in metres; other formats are in the scene's
    // length unit. `scale` multiplies either.
    s.mesh_scale = io_detail::states_its_unit(s.mesh_file) ? scale : scale * units_.length;
    std::string why;
    if (!io_detail::read_mesh_file(s.mesh_file, s.mesh_scale, s.mesh, why)) fail_attr(e, file, "'" + s.mesh_file + "': " + why);
    count_triangles(e, static_cast<std::int64_t>(s.mesh.triangles.size()));
    double farthest = 0;
    for (const Eigen::Vector3d& v : s.mesh.vertices) farthest = std::max(farthest, v.cwiseAbs().maxCoeff());
    if (!(farthest <= limits::kMaxLength))
      fail_attr(e, file, "'" + s.mesh_file + "': a vertex lies " + format_short(farthest) +
                             " m from the mesh origin, beyond the limit of " + format_short(limits::kMaxLength) +
                             " m for any coordinate or size");
    extent_ = std::max(extent_, farthest);
  }
  return s;
}

void SceneParser::count_triangles(const XMLElement* e, std::int64_t n) const {
  triangles_ += n;
  if (triangles_ > limits::kSceneTriangles)
    fail(e, "the scene's shapes need " + std::to_string(triangles_) + " triangles up to this " + tag(e) + ", over the limit of " +
                std::to_string(limits::kSceneTriangles) + " per scene; use fewer segments or coarser meshes");
}

void SceneParser::parse_inertial(const XMLElement* e, Link& link) const {
  const XMLAttribute* density = e->FindAttribute("density");
  if (density) {
    if (e->FindAttribute("mass") || e->FindAttribute("com") || e->FindAttribute("inertia"))
      fail(e, "<inertial> takes either density or mass (with com and inertia), not both");
    const double rho = number(e, density);
    if (!(rho > 0)) fail_attr(e, density, "must be positive");
    if (link.shapes.empty()) fail_attr(e, density, "link '" + link.name + "' has no shape to fill");
    // Uniform density over all shapes of the link: closed forms for primitives, Mirtich's
    // polyhedral mass properties for meshes, combined in the link frame by the parallel-axis
    // theorem (section 4.1.2: m_i, g_i, I_i).
    std::vector<MassProperties> bodies;
    std::vector<Pose> poses;
    for (const Shape& s : link.shapes) {
      try {
        bodies.push_back(shape_mass_properties(s, rho));
      } catch (const InputError& error) {
        fail(s.source_line, "cannot compute the mass properties of this shape of link '" + link.name + "': " + error.message());
      }
      poses.push_back(s.X_FS);
    }
    link.mass = combine_mass_properties(bodies, poses);
    return;
  }
  const XMLAttribute* mass = e->FindAttribute("mass");
  if (mass == nullptr) fail(e, "<inertial> needs attribute 'mass' or 'density'");
  link.mass.mass = number(e, mass);
  if (link.mass.mass < 0) fail_attr(e, mass, "a mass must not be negative");
  link.mass.centre_of_mass = length_vec3(e, "com", Eigen::Vector3d::Zero());
  link.mass.inertia.setZero();  // without `inertia` a point mass
  if (const XMLAttribute* inertia = e->FindAttribute("inertia")) {
    const std::vector<double> v = numbers(e, inertia, 6);  // ixx ixy ixz iyy iyz izz [kg·m²]
    Eigen::Matrix3d I;
    I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
    if (!(moments[0] > 0))
      fail_attr(e, inertia, "the inertia tensor is not positive definite (principal moments " + format_short(moments[0]) + ", " +
                                format_short(moments[1]) + ", " + format_short(moments[2]) + " kg·m²)");
    // Principal moments of a real body satisfy I1 + I2 >= I3 (equality for a flat plate); the
    // relative 1e-9 allows rounding in the eigenvalues of such a plate.
    if (moments[0] + moments[1] < moments[2] * (1 - 1e-9))
      fail_attr(e, inertia, "the principal moments " + format_short(moments[0]) + ", " + format_short(moments[1]) + ", " +
                                format_short(moments[2]) + " kg·m² violate the triangle inequality of a rigid body");
    link.mass.inertia = I;
  }
}

JointType SceneParser::joint_type(const XMLElement* e) const {
  std::vector<std::string> names;
  for (JointType t : kJointTypes) names.push_back(to_string(t));
  const std::string name = choice(e, "type", names, "");
  for (JointType t : kJointTypes)
    if (name == to_string(t)) return t;
  fail(e, tag(e) + " needs attribute 'type'");
}

RobotModel SceneParser::parse_robot(const XMLElement* e) const {
  if (e->FindAttribute("urdf")) return parse_urdf_robot(e);
  link_aliases_.emplace_back();
  RobotModel robot;
  robot.name = name_of(e);
  robot.source_line = e->GetLineNum();
  if (const XMLElement* origin = e->FirstChildElement("origin")) robot.X_WB = xyz_rpy(origin);
  check_count(e, "link", limits::kLinksPerRobot, "links per robot");
  check_count(e, "joint", limits::kJointsPerRobot, "joints per robot");
  RobotElements xml;
  parse_links(e, robot, xml);
  parse_joints(e, robot, xml);
  if (const std::optional<TreeFault> fault = link_tree(robot)) fail_tree(robot, xml, *fault);
  parse_dofs(robot, xml);
  if (const std::optional<DofLimitFault> fault = intersect_dof_limits(robot)) {
    const Dof& dof = robot.dofs[fault->dof];
    fail(xml.joints[fault->joint], "no value of dimension '" + dof.name + "' keeps joint '" + robot.joints[fault->joint].name +
                                       "' and joint '" + robot.joints[dof.primary_joint].name + "' within their limits");
  }
  const SelfCollision self_collision = parse_self_collision(e, robot, xml);
  finalize_robot(robot, file_);
  apply_self_collision(self_collision, robot);
  if (const XMLElement* base = e->FirstChildElement("planar_base")) robot.planar_base = parse_planar_base(base, robot);
  return robot;
}

// --- Planar mobile bases (issue 16) ---

/// <planar_base x="jx" y="jy" heading="jh" max_speed=".." max_acceleration=".." max_turn_rate=".."/>:
/// x and y name independent prismatic joints, heading a revolute one; the bounds are on the norms
/// of the planar velocity and acceleration [length/s, length/s²] and on |heading rate| [angle/s],
/// positive, and no larger than the joints' own limits (which a norm bound implies).
PlanarBase SceneParser::parse_planar_base(const XMLElement* e, const RobotModel& robot) const {
  PlanarBase b;
  b.source_line = e->GetLineNum();
  auto dof_of = [&](const char* attribute, JointType type) {
    const XMLAttribute* a = required(e, attribute);
    const auto it = std::find_if(robot.joints.begin(), robot.joints.end(), [&](const Joint& j) { return j.name == a->Value(); });
    if (it == robot.joints.end()) fail_attr(e, a, "robot '" + robot.name + "' has no joint of that name");
    if (it->type != type) fail_attr(e, a, std::string("joint '") + it->name + "' must be " + to_string(type));
    if (robot.dofs[it->dof].primary_joint != static_cast<int>(it - robot.joints.begin()) || it->dep_a != 1 || it->dep_b != 0)
      fail_attr(e, a, "joint '" + it->name + "' must be an independent joint (it follows another)");
    return it->dof;
  };
  b.dof_x = dof_of("x", JointType::Prismatic);
  b.dof_y = dof_of("y", JointType::Prismatic);
  if (b.dof_x == b.dof_y) fail_attr(e, "y", "x and y must be two different joints");
  if (e->FindAttribute("heading")) b.dof_heading = dof_of("heading", JointType::Revolute);
  b.max_speed = positive(e, "max_speed", 0) * units_.length;
  b.max_acceleration = positive(e, "max_acceleration", 0) * units_.length;
  b.max_turn_rate = positive(e, "max_turn_rate", kInfinity) * units_.angle;
  for (int d : {b.dof_x, b.dof_y}) {
    const Dof& dof = robot.dofs[d];
    if (dof.max_velocity < b.max_speed * (1 - 1e-12))
      fail_attr(e, "max_speed", "is above the velocity limit of joint '" + dof.name + "', " +
                                    format_short(dof.max_velocity / units_.length) + " " + units_.length_name + "/s");
    if (dof.max_acceleration < b.max_acceleration * (1 - 1e-12))
      fail_attr(e, "max_acceleration", "is above the acceleration limit of joint '" + dof.name + "', " +
                                           format_short(dof.max_acceleration / units_.length) + " " + units_.length_name + "/s^2");
  }
  // (without max_turn_rate the heading joint's own velocity limit bounds the turn rate)
  if (b.dof_heading >= 0 && e->FindAttribute("max_turn_rate") && robot.dofs[b.dof_heading].max_velocity < b.max_turn_rate * (1 - 1e-12))
    fail_attr(e, "max_turn_rate", "is above the velocity limit of joint '" + robot.dofs[b.dof_heading].name + "'");
  parse_drive(e, b);
  return b;
}

/// drive="holonomic" (the default) or "differential"; a differential drive needs a heading and
/// its <wheels separation max_speed max_acceleration> (positive, in length units).
void SceneParser::parse_drive(const XMLElement* e, PlanarBase& b) const {
  const XMLElement* wheels = e->FirstChildElement("wheels");
  const std::string drive = e->Attribute("drive") ? e->Attribute("drive") : "holonomic";
  if (drive == "holonomic") {
    if (wheels) fail(wheels, tag(wheels) + " belong to a differential drive: give <planar_base drive=\"differential\">");
    return;
  }
  if (drive != "differential") fail_attr(e, "drive", "must be \"holonomic\" or \"differential\"");
  if (!wheels) fail(e, tag(e) + ": a differential drive without wheels: add <wheels separation=\"..\" max_speed=\"..\" max_acceleration=\"..\"/>");
  if (b.dof_heading < 0) fail(e, tag(e) + ": a differential drive needs a heading joint (its heading follows the direction of travel)");
  PlanarBase::DifferentialDrive d;
  d.wheel_separation = positive(wheels, "separation", 0) * units_.length;
  d.max_wheel_speed = positive(wheels, "max_speed", 0) * units_.length;
  d.max_wheel_acceleration = positive(wheels, "max_acceleration", 0) * units_.length;
  b.differential_drive = d;
}

void SceneParser::check_count(const XMLElement* e, const char* child, int limit, const std::string& what) const {
  int n = 0;
  for (const XMLElement* c = e->FirstChildElement(child); c; c = c->NextSiblingElement(child))
    if (++n > limit) fail(c, tag(c) + " beyond the limit of " + std::to_string(limit) + " " + what);
}

// Links: the first is the base L0 (section 4.1: the root of the tree, static in the world).
void SceneParser::parse_links(const XMLElement* e, RobotModel& robot, RobotElements& xml) const {
  for (const XMLElement* l = e->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    Link link;
    link.name = name_of(l);
    link.source_line = l->GetLineNum();
    if (xml.link_index.count(link.name))
      fail_attr(l, "name", "robot '" + robot.name + "' already has a link of that name (line " +
                               std::to_string(robot.links[xml.link_index[link.name]].source_line) + ")");
    for (const XMLElement* c = l->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string n = c->Name();
      if (n == "box" || n == "cylinder" || n == "sphere" || n == "mesh") link.shapes.push_back(parse_shape(c));
    }
    if (const XMLElement* inertial = l->FirstChildElement("inertial")) parse_inertial(inertial, link);
    // Collision centre (ch. 7): by default the link frame origin, i.e. the joint origin.
    if (const XMLElement* centre = l->FirstChildElement("collision_centre"))
      link.collision_centre = length_vec3(centre, "xyz", Eigen::Vector3d::Zero());
    xml.link_index[link.name] = static_cast<int>(robot.links.size());
    robot.links.push_back(std::move(link));
    xml.links.push_back(l);
  }
}

// Joints: parent and child by name, the fixed origin and the limits. The tree they form is
// checked afterwards (link_tree).
void SceneParser::parse_joints(const XMLElement* e, RobotModel& robot, RobotElements& xml) const {
  for (const XMLElement* je = e->FirstChildElement("joint"); je; je = je->NextSiblingElement("joint")) {
    Joint j;
    j.name = name_of(je);
    j.source_line = je->GetLineNum();
    if (xml.joint_index.count(j.name))
      fail_attr(je, "name", "robot '" + robot.name + "' already has a joint of that name (line " +
                                std::to_string(robot.joints[xml.joint_index[j.name]].source_line) + ")");
    j.type = joint_type(je);
    j.parent_link = link_named(je, "parent", robot, xml);
    j.child_link = link_named(je, "child", robot, xml);
    // Fixed origin X_PJ (section 4.1, iD_j at joint value 0): xyz + rpy, or modified DH.
    if (const XMLElement* origin = je->FirstChildElement("origin")) j.X_PJ = xyz_rpy(origin);
    if (const XMLElement* dh = je->FirstChildElement("dh"))
      j.X_PJ = dh_origin(length(dh, "a", 0), number(dh, "alpha", 0) * units_.angle, length(dh, "d", 0),
                         number(dh, "theta", 0) * units_.angle);
    parse_limit(je->FirstChildElement("limit"), j);
    xml.joint_index[j.name] = static_cast<int>(robot.joints.size());
    robot.joints.push_back(std::move(j));
    xml.joints.push_back(je);
  }
}

int SceneParser::link_named(const XMLElement* e, const char* attribute, const RobotModel& robot, const RobotElements& xml) const {
  const XMLAttribute* a = required(e, attribute);
  const auto it = xml.link_index.find(a->Value());
  if (it == xml.link_index.end()) fail_attr(e, a, "robot '" + robot.name + "' has no link of that name");
  return it->second;
}

void SceneParser::parse_limit(const XMLElement* limit, Joint& j) const {
  const double unit = unit_of(j.type);
  const XMLAttribute* lower = required(limit, "lower");
  const XMLAttribute* upper = required(limit, "upper");
  j.lower = number(limit, lower) * unit;
  j.upper = number(limit, upper) * unit;
  if (!is_rotational(j.type)) length(limit, lower, j.lower), length(limit, upper, j.upper);
  if (j.lower > j.upper) fail_attr(limit, lower, std::string("above upper=\"") + echo(upper->Value()) + "\"");
  j.max_effort = non_negative(limit, "effort", 0);  // [N·m | N], always SI
  j.max_velocity = positive(limit, "velocity", kInfinity) * unit;
  j.max_acceleration = positive(limit, "acceleration", kInfinity) * unit;
}

// A tree fault (Def. 4.1: every link but the base hangs from exactly one joint, and following
// parents from any link reaches the base) in the scene's terms, at the element that causes it.
void SceneParser::fail_tree(const RobotModel& robot, const RobotElements& xml, const TreeFault& fault) const {
  const std::string robot_name = "robot '" + robot.name + "'";
  const auto link = [&](int l) { return "link '" + robot.links[l].name + "'"; };
  switch (fault.kind) {
    case TreeFault::Kind::NoLinks:
    case TreeFault::Kind::UnknownParent:
    case TreeFault::Kind::UnknownChild: throw tree_error(robot, fault, file_);  // names are resolved already
    case TreeFault::Kind::SelfLoop:
      fail_attr(xml.joints[fault.joint], "child", "a joint cannot connect " + link(fault.link) + " to itself");
    case TreeFault::Kind::BaseAsChild:
      fail_attr(xml.joints[fault.joint], "child",
                link(0) + " is the base of " + robot_name + " (its first link) and cannot be the child of a joint");
    case TreeFault::Kind::TwoParents: {
      const Joint& first = robot.joints[fault.first_parent];
      fail_attr(xml.joints[fault.joint], "child",
                link(fault.link) + " already is the child of joint '" + first.name + "' (line " +
                    std::to_string(first.source_line) + "); a link has one parent");
    }
    case TreeFault::Kind::NoParent:
      fail(xml.links[fault.link], link(fault.link) + " is not the child of any joint; every link but the base '" +
                                      robot.links[0].name + "' needs a parent joint");
    case TreeFault::Kind::Cycle: {
      std::vector<std::string> names;
      for (int l : fault.path) names.push_back(robot.links[l].name);
      fail(xml.links[fault.link], link(fault.link) + " is not connected to the base '" + robot.links[0].name +
                                      "': its parent joints form a cycle through links " + join(names, ", "));
    }
  }
  throw tree_error(robot, fault, file_);
}

// Configuration dimensions (Def. 4.6): one per independent joint, in file order; a joint
// with <follows> takes the dimension of the joint it follows, θ_j = a·x + b.
void SceneParser::parse_dofs(RobotModel& robot, const RobotElements& xml) const {
  std::vector<double> dof_unit;
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    if (xml.joints[j]->FirstChildElement("follows")) continue;
    Joint& joint = robot.joints[j];
    joint.dof = robot.num_dofs();
    joint.dep_a = 1;
    joint.dep_b = 0;
    Dof dof;
    dof.name = joint.name;
    dof.primary_joint = static_cast<int>(j);
    robot.dofs.push_back(dof);
    dof_unit.push_back(unit_of(joint.type));
  }
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const XMLElement* follows = xml.joints[j]->FirstChildElement("follows");
    if (follows == nullptr) continue;
    Joint& joint = robot.joints[j];
    const XMLAttribute* target = required(follows, "joint");
    const auto it = xml.joint_index.find(target->Value());
    if (it == xml.joint_index.end()) fail_attr(follows, target, "robot '" + robot.name + "' has no joint of that name");
    if (it->second == static_cast<int>(j)) fail_attr(follows, target, "a joint cannot follow itself");
    const Joint& primary = robot.joints[it->second];
    if (primary.dof < 0) {
      const XMLAttribute* next = xml.joints[it->second]->FirstChildElement("follows")->FindAttribute("joint");
      fail_attr(follows, target, "joint '" + primary.name + "' itself follows joint '" + next->Value() +
                                     "'; name the independent joint");
    }
    const double factor = number(follows, "factor", 1);
    if (factor == 0) fail_attr(follows, "factor", "must not be 0 (a joint that never moves needs no dimension)");
    const double offset = number(follows, "offset", 0);
    // factor is [unit of this joint per unit of the followed joint], offset [unit of this joint].
    joint.dof = primary.dof;
    joint.dep_a = factor * unit_of(joint.type) / dof_unit[primary.dof];
    joint.dep_b = offset * unit_of(joint.type);
  }
}

// Self-collision: adjacent links are excluded unless exclude_adjacent="false".
SceneParser::SelfCollision SceneParser::parse_self_collision(const XMLElement* e, const RobotModel& robot,
                                                             const RobotElements& xml) const {
  SelfCollision sc;
  const XMLElement* element = e->FirstChildElement("self_collision");
  if (element == nullptr) return sc;
  sc.exclude_adjacent = boolean(element, "exclude_adjacent", true);
  for (const XMLElement* x = element->FirstChildElement("exclude"); x; x = x->NextSiblingElement("exclude")) {
    int ends[2];
    for (int k = 0; k < 2; ++k) {
      const XMLAttribute* a = required(x, k == 0 ? "link1" : "link2");
      const auto it = xml.link_index.find(a->Value());
      if (it == xml.link_index.end()) fail_attr(x, a, "robot '" + robot.name + "' has no link of that name");
      ends[k] = it->second;
    }
    if (ends[0] == ends[1]) fail_attr(x, "link2", "a link is never tested against itself");
    sc.excluded.emplace_back(std::min(ends[0], ends[1]), std::max(ends[0], ends[1]));
  }
  return sc;
}

/// finalize_robot excludes every adjacent pair; this takes them out again if the scene says so
/// and adds the scene's own exclusions.
void SceneParser::apply_self_collision(const SelfCollision& sc, RobotModel& robot) {
  auto& list = robot.self_collision_excluded;
  if (!sc.exclude_adjacent) {
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](const std::pair<int, int>& p) {
                                for (const Joint& j : robot.joints)
                                  if (std::make_pair(std::min(j.parent_link, j.child_link), std::max(j.parent_link, j.child_link)) == p) return true;
                                return false;
                              }),
               list.end());
  }
  list.insert(list.end(), sc.excluded.begin(), sc.excluded.end());
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
}

// ---------------------------------------------------------------------------------------------
// Robots from URDF (schemas/FORMAT.md, "Robots from URDF"): the file gives links, joints, limits,
// inertia and collision geometry in metres and radians; the scene's elements inside <robot>
// (in the scene's units) add what URDF lacks.

io_detail::PackagePaths SceneParser::parse_packages(const XMLElement* e) const {
  io_detail::PackagePaths packages;
  for (const XMLElement* p = e->FirstChildElement("package"); p; p = p->NextSiblingElement("package")) {
    const XMLAttribute* name = required(p, "name");
    const std::string n = name->Value();
    if (n.empty() || n.find('/') != std::string::npos) fail_attr(p, name, "a package name is not empty and holds no '/'");
    const std::filesystem::path written(required(p, "path")->Value());
    if (written.empty()) fail_attr(p, "path", "names no folder");
    const std::filesystem::path folder = written.is_absolute() ? written : (dir_ / written).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) fail_attr(p, "path", "'" + folder.string() + "' is not a folder");
    if (!packages.scene.emplace(n, folder.string()).second) fail_attr(p, name, "this robot already names that package");
  }
  packages.ros_package_path = io_detail::split_ros_package_path(std::getenv("ROS_PACKAGE_PATH"));
  return packages;
}

RobotModel SceneParser::parse_urdf_robot(const XMLElement* e) const {
  const XMLAttribute* urdf_attribute = required(e, "urdf");
  const std::filesystem::path written(urdf_attribute->Value());
  if (written.empty()) fail_attr(e, urdf_attribute, "names no file");
  const std::string path = (written.is_absolute() ? written : (dir_ / written).lexically_normal()).string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail_attr(e, urdf_attribute, "'" + path + "': file not found");
  io_detail::UrdfRobot urdf = io_detail::read_urdf_robot(path, parse_packages(e));
  RobotModel robot = std::move(urdf.robot);
  robot.urdf_file = path;
  robot.name = name_of(e);
  robot.source_line = e->GetLineNum();
  if (const XMLElement* origin = e->FirstChildElement("origin")) robot.X_WB = xyz_rpy(origin);
  if (robot.num_links() > limits::kLinksPerRobot || robot.num_joints() > limits::kJointsPerRobot)
    fail_attr(e, urdf_attribute, "the robot has more than " + std::to_string(limits::kLinksPerRobot) + " links or joints");
  for (const Link& l : robot.links)
    for (const Shape& s : l.shapes) {
      count_triangles(e, static_cast<std::int64_t>(s.mesh.triangles.size()));
      for (const Eigen::Vector3d& v : s.mesh.vertices) extent_ = std::max(extent_, (s.X_FS * v).cwiseAbs().maxCoeff());
    }
  apply_overrides(e, urdf, robot);
  // <disable_collisions link1= link2=/> (SRDF's element) name URDF links, also those merged into
  // another by a fixed joint; adjacent links stay excluded.
  std::map<std::string, int> aliases;
  for (const auto& [name, place] : urdf.links) aliases[name] = place.link;
  SelfCollision self_collision;
  for (const XMLElement* x = e->FirstChildElement("disable_collisions"); x; x = x->NextSiblingElement("disable_collisions")) {
    int ends[2];
    for (int k = 0; k < 2; ++k) {
      const XMLAttribute* a = required(x, k == 0 ? "link1" : "link2");
      const auto it = aliases.find(a->Value());
      if (it == aliases.end()) fail_attr(x, a, "the URDF robot has no link of that name");
      ends[k] = it->second;
    }
    if (ends[0] != ends[1]) self_collision.excluded.emplace_back(std::min(ends[0], ends[1]), std::max(ends[0], ends[1]));
  }
  if (const XMLElement* srdf = e->FirstChildElement("srdf")) {
    const std::filesystem::path file(required(srdf, "file")->Value());
    const std::string srdf_path = (file.is_absolute() ? file : (dir_ / file).lexically_normal()).string();
    if (!std::filesystem::exists(srdf_path, ec)) fail_attr(srdf, "file", "'" + srdf_path + "': file not found");
    for (const auto& pair : io_detail::read_srdf_disabled_pairs(srdf_path, urdf)) self_collision.excluded.push_back(pair);
  }
  finalize_robot(robot, path);
  apply_self_collision(self_collision, robot);
  link_aliases_.push_back(std::move(aliases));
  return robot;
}

/// <link_override name="…" collision_centre="x y z"/> (in the URDF link's frame) and
/// <joint_override name="…" lower= upper= effort= velocity= acceleration=/>.
void SceneParser::apply_overrides(const XMLElement* e, const io_detail::UrdfRobot& urdf, RobotModel& robot) const {
  for (const XMLElement* o = e->FirstChildElement("link_override"); o; o = o->NextSiblingElement("link_override")) {
    const XMLAttribute* name = required(o, "name");
    const auto it = urdf.links.find(name->Value());
    if (it == urdf.links.end()) fail_attr(o, name, "the URDF robot has no link of that name");
    robot.links[it->second.link].collision_centre = it->second.X_LU * length_vec3(o, "collision_centre", Eigen::Vector3d::Zero());
  }
  for (const XMLElement* o = e->FirstChildElement("joint_override"); o; o = o->NextSiblingElement("joint_override")) {
    const XMLAttribute* name = required(o, "name");
    const auto it = urdf.joints.find(name->Value());
    if (it == urdf.joints.end())
      fail_attr(o, name, urdf.joint_lines.count(name->Value()) ? "a fixed joint, merged into its parent link, has no limits"
                                                              : "the URDF robot has no joint of that name");
    Joint& j = robot.joints[it->second];
    const double unit = unit_of(j.type);
    j.lower = o->FindAttribute("lower") ? number(o, "lower") * unit : j.lower;
    j.upper = o->FindAttribute("upper") ? number(o, "upper") * unit : j.upper;
    if (j.lower > j.upper) fail(o, "<joint_override> makes joint '" + j.name + "''s lower limit exceed its upper limit");
    j.max_effort = non_negative(o, "effort", j.max_effort);  // [N·m | N], always SI
    j.max_velocity = o->FindAttribute("velocity") ? positive(o, "velocity", 0) * unit : j.max_velocity;
    j.max_acceleration = o->FindAttribute("acceleration") ? positive(o, "acceleration", 0) * unit : j.max_acceleration;
  }
  for (Dof& d : robot.dofs) {  // intersect_dof_limits narrows; start again from the primary joint's
    const Joint& p = robot.joints[d.primary_joint];
    d.lower = p.lower, d.upper = p.upper, d.max_velocity = p.max_velocity, d.max_acceleration = p.max_acceleration;
  }
  if (const std::optional<DofLimitFault> fault = intersect_dof_limits(robot))
    fail(e, "no value of dimension '" + robot.dofs[fault->dof].name + "' keeps joint '" + robot.joints[fault->joint].name +
                "' within its limits");
}

// ---------------------------------------------------------------------------------------------

std::shared_ptr<const ObstacleMotion> SceneParser::parse_formula(const XMLElement* e, PendingSigmaCheck& check) const {
  // Section 4.2: o_i(t) = (x, y, z, yaw, pitch, roll), each a formula of t. Each formula is
  // compiled here once to name the attribute in messages; make_formula_motion builds the motion.
  std::array<std::string, 6> formulas;
  const char* names[6] = {"x", "y", "z", "yaw", "pitch", "roll"};
  for (int k = 0; k < 6; ++k) {
    const XMLAttribute* a = e->FindAttribute(names[k]);
    formulas[k] = a ? a->Value() : "0";
    if (a == nullptr) continue;
    CompiledFormula f;
    f.attribute = names[k];
    f.t = std::make_unique<double>(0);
    f.parser = std::make_unique<mu::Parser>();
    try {
      f.parser->DefineVar("t", f.t.get());
      f.parser->DefineConst("pi", kPi);
      define_formula_functions(*f.parser);
      f.parser->SetExpr(formulas[k]);
      f.parser->Eval();
    } catch (const mu::Parser::exception_type& error) {
      const std::string token = error.GetToken();
      const bool is_name = !token.empty() && (std::isalpha(static_cast<unsigned char>(token[0])) || token[0] == '_');
      if (error.GetCode() == mu::ecUNASSIGNABLE_TOKEN && is_name)
        fail_attr(e, a, "unknown name '" + token + "' (a formula may use t [s], pi and muparser's functions)");
      fail_attr(e, a, "the formula does not parse: " + error.GetMsg());
    }
    if (f.parser->GetNumResults() != 1)
      fail_attr(e, a, "a formula gives one value, this one gives " + std::to_string(f.parser->GetNumResults()));
    check.formulas.push_back(std::move(f));
  }
  check.period = non_negative(e, "period", 0);
  if (check.period > 0) time(e, e->FindAttribute("period"));
  check.formula = e;
  const XMLElement* max_speed = e->FirstChildElement("max_speed");
  check.max_speed = max_speed;
  check.declared.translational = non_negative(max_speed, "translational", 0) * units_.length;
  check.declared.rotational = non_negative(max_speed, "rotational", 0) * units_.angle;
  check.motion = make_formula_motion(formulas, units_.length, units_.angle, check.period, file_, e->GetLineNum());
  return check.motion;
}

std::shared_ptr<const ObstacleMotion> SceneParser::parse_keyframes(const XMLElement* e, MaxSpeed& sigma) const {
  std::vector<Keyframe> keyframes;
  const XMLElement* last = nullptr;
  for (const XMLElement* k = e->FirstChildElement("keyframe"); k; k = k->NextSiblingElement("keyframe")) {
    Keyframe f;
    f.t = time(k, required(k, "t"));
    if (last && !(f.t > keyframes.back().t))
      fail_attr(k, "t", std::string("not after the previous keyframe's t=\"") + echo(last->Attribute("t")) + "\"");
    f.pose = pose_coordinates(k);
    keyframes.push_back(f);
    last = k;
  }
  const double period = positive(e, "period", 0);
  if (period > 0) time(e, e->FindAttribute("period"));
  if (period > 0) {
    // o(t) = o(fmod(t, period)): the keyframes must fit in one period and the last pose must be
    // the first, or the motion would jump where it repeats (σ would be infinite).
    if (keyframes.front().t < 0) fail_attr(e->FirstChildElement("keyframe"), "t", "with a period, keyframe times start at 0 or later");
    if (keyframes.back().t > period)
      fail_attr(last, "t", std::string("beyond the period=\"") + echo(e->Attribute("period")) + "\" of <keyframes>");
    const PoseCoordinates& a = keyframes.front().pose;
    const PoseCoordinates& b = keyframes.back().pose;
    const double da[6] = {a.x, a.y, a.z, a.yaw, a.pitch, a.roll}, db[6] = {b.x, b.y, b.z, b.yaw, b.pitch, b.roll};
    for (int i = 0; i < 6; ++i)
      // 1e-12 relative: the same number written twice converts to the same double; this only
      // forgives rounding of equal values written differently (e.g. 0.1 and 1e-1).
      if (std::abs(da[i] - db[i]) > 1e-12 * (1 + std::abs(da[i])))
        fail(last, std::string("<keyframes> period=\"") + echo(e->Attribute("period")) + "\": the last keyframe must repeat the pose of the first (line " +
                       std::to_string(e->FirstChildElement("keyframe")->GetLineNum()) + "), or the motion jumps where it repeats");
  }
  sigma = keyframe_max_speed(keyframes);  // exact for piecewise-linear motion
  return make_keyframe_motion(std::move(keyframes), period);
}

Obstacle SceneParser::parse_obstacle(const XMLElement* e, std::vector<PendingSigmaCheck>& pending) const {
  Obstacle o;
  o.name = name_of(e);
  o.source_line = e->GetLineNum();
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string n = c->Name();
    if (n == "box" || n == "cylinder" || n == "sphere" || n == "mesh") o.shapes.push_back(parse_shape(c));
  }
  if (const XMLElement* pose = e->FirstChildElement("pose")) {
    o.motion = make_static_motion(to_pose(pose_coordinates(pose)));
  } else if (const XMLElement* formula = e->FirstChildElement("formula")) {
    PendingSigmaCheck check;
    o.motion = parse_formula(formula, check);
    o.sigma = check.declared;
    pending.push_back(std::move(check));
  } else if (const XMLElement* keyframes = e->FirstChildElement("keyframes")) {
    o.motion = parse_keyframes(keyframes, o.sigma);
  } else {
    o.motion = make_static_motion(Pose::Identity());
  }
  return o;
}

void SceneParser::check_sigma(PendingSigmaCheck& check, double t0, double t1, int max_samples) const {
  // One sample per millisecond, at least 1000 (unless ReadOptions allow fewer) and at most
  // `max_samples` over the span: finer than any obstacle motion a planner with δ ≈ 0.03 s can
  // react to, and fast to evaluate.
  const double least = std::min(1000.0, static_cast<double>(max_samples));
  const int samples = static_cast<int>(std::clamp(std::ceil((t1 - t0) / 1e-3), least, static_cast<double>(max_samples)));
  for (CompiledFormula& f : check.formulas) {
    const bool is_position = f.attribute == "x" || f.attribute == "y" || f.attribute == "z";  // once, not per sample
    for (int i = 0; i <= samples; ++i) {
      const double t = t0 + (t1 - t0) * i / samples;
      *f.t = check.period > 0 ? std::fmod(t, check.period) : t;
      if (check.period > 0 && *f.t < 0) *f.t += check.period;
      const double v = f.parser->Eval();
      if (!std::isfinite(v))
        fail_attr(check.formula, f.attribute.c_str(), "the formula is not finite at t = " + format_short(t) + " s");
      if (is_position && !(std::abs(v * units_.length) <= limits::kMaxLength))
        fail_attr(check.formula, f.attribute.c_str(), "the formula reaches " + format_short(v * units_.length) + " m at t = " +
                                                          format_short(t) + " s, beyond the limit of " +
                                                          format_short(limits::kMaxLength) + " m for any coordinate");
    }
  }
  const MaxSpeed seen = sampled_max_speed(*check.motion, t0, t1, samples);
  // Finite differences of an exactly linear formula reproduce its speed up to rounding; the
  // relative 1e-9 forgives that rounding and nothing a real excess could hide in.
  const std::string span = " over the tasks' time span [" + format_short(t0) + ", " + format_short(t1) + "] s";
  if (seen.translational > check.declared.translational * (1 + 1e-9) + 1e-12)
    fail_attr(check.max_speed, "translational", "the formula moves faster, up to " +
                                                    format_short(seen.translational / units_.length) + " " + units_.length_name +
                                                    "/s" + span);
  if (seen.rotational > check.declared.rotational * (1 + 1e-9) + 1e-12)
    fail_attr(check.max_speed, "rotational", "the formula turns faster, up to " + format_short(seen.rotational / units_.angle) +
                                                 " " + units_.angle_name + "/s" + span);
}

// ---------------------------------------------------------------------------------------------
// Streams of identical parts and link–obstacle exclusions.

/// Appends the obstacle of element `e`, or the copies its <stream> makes of it.
void SceneParser::add_obstacle(const XMLElement* e, Obstacle obstacle, std::vector<PendingSigmaCheck>& pending,
                               std::vector<Obstacle>& obstacles) {
  const int first = static_cast<int>(obstacles.size());
  if (const XMLElement* stream = e->FirstChildElement("stream"))
    add_stream(e, stream, obstacle, pending, obstacles);
  else
    obstacles.push_back(std::move(obstacle));
  obstacle_elements_[e->Attribute("name")] = {first, static_cast<int>(obstacles.size()) - first};
}

/// A stream of `count` identical parts, one every `interval` seconds: copy k (named
/// "<name>.<k>") follows the obstacle's motion k·interval later, o_k(t) = o(t − k·interval).
/// Each copy moves as the template does, so the template's σ holds for every copy; the σ
/// check then covers the template from the tasks' start minus (count − 1)·interval. A stream
/// of an obstacle that never moves would stack its copies in one place: refused.
void SceneParser::add_stream(const XMLElement* e, const XMLElement* stream, const Obstacle& obstacle,
                             std::vector<PendingSigmaCheck>& pending, std::vector<Obstacle>& obstacles) const {
  const std::uint64_t count = unsigned_integer(stream, "count", 1);
  if (count < 1 || count > 10000) fail_attr(stream, "count", "must be between 1 and 10000");
  const double interval = positive(stream, "interval", 0);
  if (!e->FirstChildElement("formula") && !e->FirstChildElement("keyframes"))
    fail(stream, "a <stream> repeats a moving obstacle: obstacle '" + obstacle.name + "' needs a <formula> or <keyframes>");
  if (obstacle.is_static())
    fail(stream, "a <stream> repeats a moving obstacle: obstacle '" + obstacle.name +
                     "' does not move, so its copies would all stand in one place");
  if (e->FirstChildElement("formula")) pending.back().lead = static_cast<double>(count - 1) * interval;
  for (std::uint64_t k = 0; k < count; ++k) {
    Obstacle copy = obstacle;
    copy.name = obstacle.name + "." + std::to_string(k);
    // A copy's name must not be that of another <obstacle> (copies of different streams differ:
    // the text after the last '.' is the copy number, the text before it the stream's name).
    for (const XMLElement* o = e->Parent()->FirstChildElement("obstacle"); o; o = o->NextSiblingElement("obstacle"))
      if (copy.name == o->Attribute("name"))
        fail(stream, "copy '" + copy.name + "' of the stream has the name of the obstacle at line " +
                         std::to_string(o->GetLineNum()));
    copy.motion = make_delayed_motion(obstacle.motion, static_cast<double>(k) * interval);
    obstacles.push_back(std::move(copy));
  }
}

/// The scene obstacles attribute `a` of `e` names: an <obstacle> element (all copies of a
/// stream) or one copy of a stream by its own name.
std::vector<int> SceneParser::obstacles_named(const XMLElement* e, const XMLAttribute* a, const Scene& scene) const {
  const auto element = obstacle_elements_.find(a->Value());
  std::vector<int> out;
  if (element != obstacle_elements_.end()) {
    for (int k = 0; k < element->second.second; ++k) out.push_back(element->second.first + k);
    return out;
  }
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o)
    if (scene.obstacles[o].name == a->Value()) out.push_back(static_cast<int>(o));
  if (out.empty()) {
    std::vector<std::string> names;
    for (const auto& [name, range] : obstacle_elements_) names.push_back(name);
    fail_attr(e, a, "the scene has no obstacle of that name" +
                        (names.empty() ? std::string(" (it has none)") : " (obstacles: " + join(names, ", ") + ")"));
  }
  return out;
}

/// Every robot's <exclude_obstacle link="…" obstacle="…"/> (a URDF robot's
/// <disable_obstacle_collisions>, naming URDF links): pairs never tested (a base bolted to its
/// table). Read after the obstacles, which come after the robots in the file.
void SceneParser::parse_obstacle_exclusions(const XMLElement* root, Scene& scene) const {
  std::size_t r = 0;
  for (const XMLElement* re = root->FirstChildElement("robot"); re; re = re->NextSiblingElement("robot"), ++r) {
    RobotModel& robot = scene.robots[r];
    const char* element = robot.urdf_file.empty() ? "exclude_obstacle" : "disable_obstacle_collisions";
    for (const XMLElement* x = re->FirstChildElement(element); x; x = x->NextSiblingElement(element)) {
      const XMLAttribute* link = required(x, "link");
      auto it = std::find_if(robot.links.begin(), robot.links.end(), [&](const Link& l) { return l.name == link->Value(); });
      if (const auto alias = link_aliases_[r].find(link->Value()); it == robot.links.end() && alias != link_aliases_[r].end())
        it = robot.links.begin() + alias->second;
      if (it == robot.links.end()) {
        std::vector<std::string> names;
        for (const Link& l : robot.links) names.push_back(l.name);
        fail_attr(x, link, "robot '" + robot.name + "' has no link of that name (links: " + join(names, ", ") + ")");
      }
      const int l = static_cast<int>(it - robot.links.begin());
      for (int o : obstacles_named(x, required(x, "obstacle"), scene)) robot.obstacle_collision_excluded.emplace_back(l, o);
    }
    std::sort(robot.obstacle_collision_excluded.begin(), robot.obstacle_collision_excluded.end());
    robot.obstacle_collision_excluded.erase(
        std::unique(robot.obstacle_collision_excluded.begin(), robot.obstacle_collision_excluded.end()),
        robot.obstacle_collision_excluded.end());
  }
}

// ---------------------------------------------------------------------------------------------

Eigen::VectorXd SceneParser::parse_configuration(const XMLElement* e, const RobotModel& robot, const std::string& task) const {
  const XMLAttribute* a = required(e, "q");
  const std::vector<double> values = numbers(e, a, -1);
  if (static_cast<int>(values.size()) != robot.num_dofs())
    fail_attr(e, a, "robot '" + robot.name + "' has " + count(robot.num_dofs(), "configuration dimension") + ", found " +
                        count(static_cast<int>(values.size()), "value"));
  // Each dimension is written in the unit of its primary joint (angle for revolute, length for prismatic).
  Eigen::VectorXd q(robot.num_dofs());
  for (int d = 0; d < robot.num_dofs(); ++d) q[d] = values[d] * unit_of(robot.joints[robot.dofs[d].primary_joint].type);
  for (const Joint& j : robot.joints) {
    const double theta = j.dep_a * q[j.dof] + j.dep_b;
    // Values written at a limit convert to the limit's double, or within rounding of it for
    // dependent joints (a·x + b); 1e-12 relative covers that rounding only.
    const double slack = 1e-12 * (1 + std::abs(theta));
    if (theta < j.lower - slack || theta > j.upper + slack) {
      const double unit = unit_of(j.type);
      fail_attr(e, a, "task '" + task + "' puts joint '" + j.name + "' at " + format_short(theta / unit) + " " + unit_name(j.type) +
                          ", outside its limits [" + format_short(j.lower / unit) + ", " + format_short(j.upper / unit) + "]");
    }
  }
  return q;
}

Task SceneParser::parse_task(const XMLElement* e, const Scene& scene) const {
  Task task;
  task.name = name_of(e);
  task.source_line = e->GetLineNum();
  if (const XMLAttribute* robot = e->FindAttribute("robot")) {
    const auto it = std::find_if(scene.robots.begin(), scene.robots.end(), [&](const RobotModel& r) { return r.name == robot->Value(); });
    if (it == scene.robots.end()) fail_attr(e, robot, "the scene has no robot of that name");
    task.robot = static_cast<int>(it - scene.robots.begin());
  } else if (scene.robots.size() > 1) {
    fail(e, "<task> needs attribute 'robot' when the scene has several robots");
  }
  if (e->FindAttribute("priority")) {
    const std::uint64_t priority = unsigned_integer(e, "priority", 0);
    if (priority > 1000000) fail_attr(e, "priority", "must be at most 1000000");
    task.priority = static_cast<int>(priority);
  }
  const RobotModel& robot = scene.robots[task.robot];
  const XMLElement* start = e->FirstChildElement("start");
  const XMLElement* goal = e->FirstChildElement("goal");
  task.t_start = time(start, required(start, "t"));
  task.q_start = parse_configuration(start, robot, task.name);
  parse_task_timing(goal, start, robot, task);
  parse_end_velocities(start, goal, robot, task);
  return task;
}

// Issue 17: <goal t="…"> (fixed), t="free" or t_min/t_max (a window), q or <q_formula> per
// configuration dimension (a moving goal), and <via> points between start and goal.
void SceneParser::parse_task_timing(const XMLElement* goal, const XMLElement* start, const RobotModel& robot,
                                    Task& task) const {
  task.timing.goal_line = goal->GetLineNum();
  const XMLAttribute* t = goal->FindAttribute("t");
  const XMLAttribute* t_min = goal->FindAttribute("t_min");
  const XMLAttribute* t_max = goal->FindAttribute("t_max");
  const std::string after_start = std::string(" must be after the start time t=\"") + echo(start->Attribute("t")) + "\"";
  if (t && (t_min || t_max)) fail(goal, "<goal> takes either t or t_min/t_max, not both");
  if (t && std::string(t->Value()) != "free") {
    task.t_goal = time(goal, t);
    // Section 4.5: t_s < t_g.
    if (!(task.t_goal > task.t_start)) fail_attr(goal, "t", "the goal time" + after_start);
  } else if (t || t_min || t_max) {
    GoalWindow w;
    w.free = t != nullptr;
    w.t_min = t_min ? time(goal, t_min) : task.t_start;
    w.t_max = t_max ? time(goal, t_max) : kInfinity;
    if (t_max && !(w.t_max > task.t_start)) fail_attr(goal, "t_max", "the latest goal time" + after_start);
    if (t_min && t_max && !(w.t_min <= w.t_max))
      fail_attr(goal, "t_min", "the goal window is empty: t_min is after t_max=\"" + echo(t_max->Value()) + "\"");
    if (t_min && !(w.t_min >= task.t_start)) fail_attr(goal, "t_min", "the earliest goal time is before the start time");
    // Until the planner resolves the arrival (arrival/), t_goal is the latest finite time.
    task.t_goal = std::isfinite(w.t_max) ? w.t_max : std::min(limits::kMaxTime, task.t_start + kFreeGoalSpan);
    task.timing.goal_window = w;
  } else {
    required(goal, "t");
  }
  parse_moving_goal(goal, robot, task);
  for (const XMLElement* v = goal->Parent()->FirstChildElement("via"); v; v = v->NextSiblingElement("via"))
    task.timing.vias.push_back(parse_via(v, robot, task));
}

Via SceneParser::parse_via(const XMLElement* v, const RobotModel& robot, const Task& task) const {
  Via via;
  via.source_line = v->GetLineNum();
  via.q = parse_configuration(v, robot, task.name);
  if (v->FindAttribute("velocity")) via.v = parse_velocity(v, robot, task.name);  // issue 17: passed at speed
  const XMLAttribute* t = v->FindAttribute("t");
  const XMLAttribute* t_min = v->FindAttribute("t_min");
  const XMLAttribute* t_max = v->FindAttribute("t_max");
  if (t && (t_min || t_max)) fail(v, "<via> takes either t or t_min and t_max, not both");
  if (!t && !(t_min && t_max)) fail(v, "<via> needs attribute 't' or both 't_min' and 't_max'");
  via.t_min = time(v, t ? t : t_min);
  via.t_max = time(v, t ? t : t_max);
  const char* first = t ? "t" : "t_min";
  if (!(via.t_min <= via.t_max))
    fail_attr(v, "t_min", "the via's window is empty: t_min is after t_max=\"" + echo(t_max->Value()) + "\"");
  const double goal_latest = task.timing.goal_window ? task.timing.goal_window->t_max : task.t_goal;
  if (!(via.t_min > task.t_start) || !(via.t_max < goal_latest))
    fail_attr(v, via.t_min > task.t_start ? (t ? "t" : "t_max") : first,
              "outside the task's time: a via must lie after the start (" + format_short(task.t_start) +
                  " s) and before the goal (" + format_short(goal_latest) + " s)");
  if (!task.timing.vias.empty() && !(via.t_min > task.timing.vias.back().t_max))
    fail_attr(v, first, "a via must come after the one before it (line " + std::to_string(task.timing.vias.back().source_line) + ")");
  return via;
}

void SceneParser::parse_moving_goal(const XMLElement* goal, const RobotModel& robot, Task& task) const {
  const XMLElement* f = goal->FirstChildElement("q_formula");
  if (!f) {
    task.q_goal = parse_configuration(goal, robot, task.name);
    return;
  }
  if (goal->FindAttribute("q")) fail(goal, "<goal> takes either q or <q_formula> elements, not both");
  std::vector<std::string> formulas(static_cast<size_t>(robot.num_dofs()));
  std::vector<int> lines(formulas.size(), 0);
  for (; f; f = f->NextSiblingElement("q_formula")) {
    const std::string dof = required(f, "dof")->Value();
    const auto it = std::find_if(robot.dofs.begin(), robot.dofs.end(), [&](const Dof& d) { return d.name == dof; });
    if (it == robot.dofs.end()) fail_attr(f, "dof", "robot '" + robot.name + "' has no configuration dimension of that name");
    const size_t d = static_cast<size_t>(it - robot.dofs.begin());
    if (lines[d]) fail_attr(f, "dof", "given twice (line " + std::to_string(lines[d]) + ")");
    formulas[d] = required(f, "q")->Value();
    lines[d] = f->GetLineNum();
  }
  for (size_t d = 0; d < formulas.size(); ++d)
    if (!lines[d]) fail(goal, "<goal> has no <q_formula> for configuration dimension '" + robot.dofs[d].name + "'");
  std::vector<double> units;
  for (const Dof& d : robot.dofs) units.push_back(unit_of(robot.joints[static_cast<size_t>(d.primary_joint)].type));
  task.timing.moving_goal = make_goal_formula_motion(formulas, units, file_, task.timing.goal_line);
  check_moving_goal(goal, robot, task);
  task.q_goal = task.timing.moving_goal->position(task.t_goal);
}

// The goal must be reachable where the robot may arrive: within the limits and no faster than
// the robot's velocity limits, over the whole window (sampled, 1000 intervals).
void SceneParser::check_moving_goal(const XMLElement* goal, const RobotModel& robot, const Task& task) const {
  const GoalMotion& g = *task.timing.moving_goal;
  const double t0 = task.timing.goal_window ? task.timing.goal_window->t_min : task.t_goal;
  const double t1 = task.t_goal;
  constexpr int kSamples = 1000;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = t0 + (t1 - t0) * i / kSamples;
    const Eigen::VectorXd q = g.position(t), v = g.velocity(t);
    for (int d = 0; d < robot.num_dofs(); ++d) {
      const Dof& dof = robot.dofs[static_cast<size_t>(d)];
      const double unit = unit_of(robot.joints[static_cast<size_t>(dof.primary_joint)].type);
      const std::string at = "the goal formula of '" + dof.name + "' at t = " + format_short(t) + " s ";
      if (!std::isfinite(q[d]) || !std::isfinite(v[d])) fail(goal, at + "is not finite");
      if (q[d] < dof.lower || q[d] > dof.upper)
        fail(goal, at + "is " + format_short(q[d] / unit) + ", outside the limits [" + format_short(dof.lower / unit) +
                       ", " + format_short(dof.upper / unit) + "]");
      const std::string per_s = std::string(" ") + unit_name(robot.joints[static_cast<size_t>(dof.primary_joint)].type) + "/s";
      if (std::abs(v[d]) > dof.max_velocity)
        fail(goal, at + "moves at " + format_short(std::abs(v[d]) / unit) + per_s + ", faster than the robot's velocity limit " +
                       format_short(dof.max_velocity / unit) + per_s + ": the robot could not follow it");
    }
  }
}

// --- Velocities at the ends of a task (issue 16) ---

/// `velocity` of <start> or <goal>: one value per configuration dimension, in the unit of its
/// primary joint per second, each within the dimension's speed limit, and for a planar base the
/// norm of (x, y) within its max_speed.
Eigen::VectorXd SceneParser::parse_velocity(const XMLElement* e, const RobotModel& robot, const std::string& task) const {
  const XMLAttribute* a = e->FindAttribute("velocity");
  const std::vector<double> values = numbers(e, a, -1);
  if (static_cast<int>(values.size()) != robot.num_dofs())
    fail_attr(e, a, "robot '" + robot.name + "' has " + count(robot.num_dofs(), "configuration dimension") + ", found " +
                        count(static_cast<int>(values.size()), "value"));
  Eigen::VectorXd v(robot.num_dofs());
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const JointType type = robot.joints[robot.dofs[d].primary_joint].type;
    v[d] = values[d] * unit_of(type);
    const double limit = robot.dofs[d].max_velocity;
    if (std::abs(v[d]) > limit * (1 + 1e-12))
      fail_attr(e, a, "task '" + task + "' gives dimension '" + robot.dofs[d].name + "' the speed " +
                          format_short(std::abs(values[d])) + " " + unit_name(type) + "/s, above its limit " +
                          format_short(limit / unit_of(type)) + " " + unit_name(type) + "/s");
  }
  if (const auto& base = robot.planar_base) {
    const double speed = std::hypot(v[base->dof_x], v[base->dof_y]);
    if (speed > base->max_speed * (1 + 1e-12))
      fail_attr(e, a, "task '" + task + "' gives the planar base the speed " + format_short(speed / units_.length) + " " +
                          units_.length_name + "/s, above its max_speed " + format_short(base->max_speed / units_.length) +
                          " " + units_.length_name + "/s");
  }
  return v;
}

void SceneParser::parse_end_velocities(const XMLElement* start, const XMLElement* goal, const RobotModel& robot,
                                       Task& task) const {
  if (start->FindAttribute("velocity")) {
    if (std::string(start->Attribute("velocity")) == "free")
      fail_attr(start, "velocity", "the start velocity must be given (\"free\" is for the goal)");
    task.v_start = parse_velocity(start, robot, task.name);
  }
  if (const char* v = goal->Attribute("velocity")) {
    if (std::string(v) == "free")
      task.goal_velocity_free = true;
    else if (task.timing.moving_goal)  // issue 17: a moving goal is met with its formulas' derivative
      fail_attr(goal, "velocity", "a moving goal (<q_formula>) is met with its own velocity, the formulas' derivative; give no velocity");
    else
      task.v_goal = parse_velocity(goal, robot, task.name);
  }
}

Scene SceneParser::parse(const std::string& text) {
  // tinyxml2 reads UTF-8 only (and skips a UTF-8 byte-order mark); UTF-16 would be "malformed".
  if (text.size() >= 2 && ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF')))
    fail(1, "UTF-16 is not supported; save the file as UTF-8");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    // tinyxml2's ErrorStr() reads "Error=NAME ErrorID=n (0x..) Line number=l: detail"; keep the detail.
    std::string detail = doc.ErrorStr();
    const std::size_t colon = detail.find(": ", detail.find("Line number="));
    detail = colon == std::string::npos ? "" : detail.substr(colon + 2);
    const std::string element_prefix = "XMLElement name=";
    const bool names_element = detail.rfind(element_prefix, 0) == 0;
    const std::string element = names_element ? "<" + echo(detail.substr(element_prefix.size())) + ">" : std::string("an element");
    const tinyxml2::XMLError id = doc.ErrorID();
    const bool element_in_words = id == tinyxml2::XML_ERROR_MISMATCHED_ELEMENT || id == tinyxml2::XML_ERROR_PARSING_ELEMENT;
    detail = detail.empty() || element_in_words ? "" : " (" + echo(detail) + ")";
    fail(doc.ErrorLineNum(), "malformed XML: " + xml_error_words(id, element) + detail);
  }
  const XMLElement* root = doc.RootElement();
  for (const XMLNode* n = doc.FirstChild(); n; n = n->NextSibling()) {
    if (n->ToElement() && n != root) fail(n->GetLineNum(), "malformed XML: a second top-level element <" + echo(n->Value()) + ">");
    if (const auto* t = n->ToText(); t && !io_detail::trim(t->Value()).empty())
      fail(n->GetLineNum(), "malformed XML: text outside <scene>");
  }
  if (root == nullptr) fail(1, "malformed XML: no element");
  if (std::string(root->Name()) != "scene")
    fail(root, "the top-level element is <" + echo(root->Name()) + ">, a scene file starts with <scene>");
  check_structure(root);

  Scene scene;
  scene.source_file = file_;
  scene.name = std::filesystem::path(file_).stem().string();
  if (const XMLElement* u = root->FirstChildElement("units")) parse_units(u);
  scene.units = units_;
  if (const XMLElement* g = root->FirstChildElement("gravity"))
    scene.gravity = vec3(g, "xyz", Eigen::Vector3d::Zero()) * units_.length;  // [length unit/s²]
  if (const XMLElement* p = root->FirstChildElement("parameters")) {
    parse_parameters(p, scene.parameters);
    parse_optimisation(p, scene.optimisation);
  }
  if (const XMLElement* c = root->FirstChildElement("camera")) parse_camera(c, scene.camera);

  std::map<std::string, int> lines;
  auto unique = [&](const XMLElement* e, const std::string& kind, const std::string& name) {
    const std::string key = kind + "\n" + name;
    if (lines.count(key))
      fail_attr(e, "name", "the scene already has " + kind + " of that name (line " + std::to_string(lines[key]) + ")");
    lines[key] = e->GetLineNum();
  };
  for (const XMLElement* r = root->FirstChildElement("robot"); r; r = r->NextSiblingElement("robot")) {
    unique(r, "a robot", name_of(r));
    scene.robots.push_back(parse_robot(r));
  }
  check_count(root, "obstacle", limits::kObstacles, "obstacles per scene");
  std::vector<PendingSigmaCheck> pending;
  for (const XMLElement* o = root->FirstChildElement("obstacle"); o; o = o->NextSiblingElement("obstacle")) {
    unique(o, "an obstacle", name_of(o));
    add_obstacle(o, parse_obstacle(o, pending), pending, scene.obstacles);
  }
  parse_obstacle_exclusions(root, scene);
  for (const XMLElement* t = root->FirstChildElement("task"); t; t = t->NextSiblingElement("task")) {
    unique(t, "a task", name_of(t));
    scene.tasks.push_back(parse_task(t, scene));
  }
  // σ must bound the formula's speed wherever the planner looks: over every task's time span.
  double t0 = kInfinity, t1 = -kInfinity;
  for (const Task& t : scene.tasks) t0 = std::min(t0, t.t_start), t1 = std::max(t1, t.t_goal);
  // 10^6 samples per formula obstacle, fewer when there are many (at least 1000 each): the
  // check stays bounded however many formulas a file holds.
  const int max_samples = std::min(
      options_.max_sigma_samples,
      static_cast<int>(std::max<std::size_t>(1000, 1000000 / std::max<std::size_t>(1, pending.size() / 10 + 1))));
  for (PendingSigmaCheck& check : pending) check_sigma(check, t0 - check.lead, t1, max_samples);
  check_precision(root, scene.parameters.precision);
  scene.extent = extent_;
  return scene;
}

// Rating samples a motion every p (Table 8.1); a p that doubles cannot resolve over the scene's
// extent, or one so small that rating never ends, is refused up front.
void SceneParser::check_precision(const XMLElement* root, double precision) const {
  const double least = std::max(limits::kMinPrecision, limits::kPrecisionPerExtent * extent_);
  if (precision >= least) return;
  const std::string why = "below the least precision " + format_short(least / units_.length) + " " + units_.length_name +
                          (least == limits::kMinPrecision
                               ? std::string()
                               : ", " + format_short(limits::kPrecisionPerExtent) + " × the scene's largest coordinate or size (" +
                                     format_short(extent_) + " m)");
  const XMLElement* parameters = root->FirstChildElement("parameters");
  if (parameters && parameters->FindAttribute("precision")) fail_attr(parameters, "precision", why);
  fail(parameters ? parameters : root,
       "the default precision " + format_short(precision / units_.length) + " " + units_.length_name + " is " + why);
}

}  // namespace

Scene parse_scene(const std::string& xml_text, const std::string& path, const ReadOptions& options) {
  return SceneParser(path, options).parse(xml_text);
}

Scene load_scene(const std::string& path, const ReadOptions& options) {
  return parse_scene(io_detail::read_input_file(path, limits::kSceneFileBytes, "scene file"), path, options);
}

}  // namespace tvplan
