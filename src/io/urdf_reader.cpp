// tvplan io — URDF robots through urdfdom (the mapping is in urdf_reader.h and schemas/FORMAT.md).
//
// urdfdom builds the model but reports problems through console_bridge without a line; the file
// is therefore also read with tinyxml2, which knows every element's line, so that each message
// names the URDF file and the line of the element at fault.
#include "io/urdf_reader.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <mutex>
#include <set>

#include "io/input_file.h"
#include "io/limits.h"
#include "io/mesh_file.h"
#include "io/numbers.h"
#include "io/xml_words.h"
#include "model/build.h"

namespace tvplan::io_detail {
namespace {

namespace fs = std::filesystem;

/// Lines of a URDF file's elements, by link and joint name, and of the shapes of each link's
/// <collision> and <visual> elements in file order (urdfdom keeps them in that order).
struct UrdfLines {
  int robot = 1;
  std::map<std::string, int> link, joint;
  std::map<std::string, std::vector<int>> collision, visual;
  std::map<std::string, int> axis, mimic;
};

/// Captures what urdfdom logs while it parses. console_bridge keeps one output handler per
/// process (the library's design, not ours); the mutex keeps concurrent readers apart.
class Capture : public console_bridge::OutputHandler {
 public:
  Capture() { console_bridge::useOutputHandler(this); }
  ~Capture() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};
std::mutex& capture_mutex() {
  static std::mutex m;  // guards console_bridge's process-wide handler only
  return m;
}

Pose to_pose(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

class UrdfMapper {
 public:
  UrdfMapper(std::string path, const PackagePaths& packages) : file_(std::move(path)), packages_(packages) {}
  UrdfRobot read();

 private:
  [[noreturn]] void fail(int line, const std::string& message) const { throw InputError(file_, line, message); }
  int link_line(const std::string& name) const { return find_line(lines_.link, name); }
  int joint_line(const std::string& name) const { return find_line(lines_.joint, name); }
  int find_line(const std::map<std::string, int>& m, const std::string& name) const {
    const auto it = m.find(name);
    return it == m.end() ? lines_.robot : it->second;
  }
  void index_lines(const std::string& text);
  urdf::ModelInterfaceSharedPtr parse(const std::string& text) const;
  void check_name(const std::string& what, const std::string& name, int line) const;
  void visit(const urdf::Link& link, int tv_link, const Pose& X_LU);
  void add_joint(const urdf::Joint& joint, int parent, const Pose& X_PU);
  void add_geometry(const urdf::Link& link, int tv_link, const Pose& X_LU);
  std::string resolve(const std::string& filename, int line) const;
  Shape mesh_shape(const urdf::Mesh& mesh, int line) const;
  void set_dependencies();

  std::string file_;
  const PackagePaths& packages_;
  UrdfLines lines_;
  urdf::ModelInterfaceSharedPtr model_;
  UrdfRobot out_;
  std::vector<std::vector<MassProperties>> bodies_;  ///< per tvplan link
  std::vector<std::vector<Pose>> body_poses_;
  std::vector<const urdf::Joint*> movable_;          ///< per tvplan joint
};

void UrdfMapper::index_lines(const std::string& text) {
  tinyxml2::XMLDocument doc;
  if (text.find('<') == std::string::npos) fail(1, "not a URDF file: no XML element, only text");
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    fail(doc.ErrorLineNum(), "malformed XML: " + xml_error_words(doc.ErrorID(), "an element"));
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) fail(1, "not a URDF file: no <robot> element");
  if (std::string(root->Name()) != "robot")
    fail(root->GetLineNum(), "not a URDF file: the top-level element is <" + echo(root->Name()) + ">, not <robot>");
  lines_.robot = root->GetLineNum();
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (name == nullptr) continue;  // urdfdom names what is missing
    const std::string element = e->Name();
    if (element == "link") {
      lines_.link.emplace(name, e->GetLineNum());
      for (const char* kind : {"collision", "visual"})
        for (const tinyxml2::XMLElement* g = e->FirstChildElement(kind); g; g = g->NextSiblingElement(kind)) {
          // The line of the shape element (<mesh>, <box>, …) where there is one.
          const tinyxml2::XMLElement* geometry = g->FirstChildElement("geometry");
          const tinyxml2::XMLElement* shape = geometry ? geometry->FirstChildElement() : nullptr;
          (std::string(kind) == "collision" ? lines_.collision : lines_.visual)[name].push_back((shape ? shape : g)->GetLineNum());
        }
    } else if (element == "joint") {
      lines_.joint.emplace(name, e->GetLineNum());
      if (const auto* axis = e->FirstChildElement("axis")) lines_.axis[name] = axis->GetLineNum();
      if (const auto* mimic = e->FirstChildElement("mimic")) lines_.mimic[name] = mimic->GetLineNum();
    }
  }
}

/// urdfdom's model; on failure its first error, at the line of the link or joint it names in
/// brackets ("Joint [j1] is missing a parent…"), else at <robot>.
urdf::ModelInterfaceSharedPtr UrdfMapper::parse(const std::string& text) const {
  std::lock_guard<std::mutex> lock(capture_mutex());
  Capture capture;
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  if (model) return model;
  std::string message = !thrown.empty() ? thrown : capture.errors.empty() ? "urdfdom cannot read it" : capture.errors.front();
  while (!message.empty() && (message.back() == '\n' || message.back() == '.')) message.pop_back();
  // The first bracketed name that is a joint of the file, else the first that is a link.
  int joint_line = 0, link_line = 0;
  for (std::size_t open = message.find('['); open != std::string::npos; open = message.find('[', open + 1)) {
    const std::size_t close = message.find(']', open);
    if (close == std::string::npos) break;
    const std::string name = message.substr(open + 1, close - open - 1);
    if (!joint_line && lines_.joint.count(name)) joint_line = lines_.joint.at(name);
    if (!link_line && lines_.link.count(name)) link_line = lines_.link.at(name);
  }
  if (message.size() > 300) message = message.substr(0, 300) + "…";  // urdfdom's words, whole
  fail(joint_line ? joint_line : link_line ? link_line : lines_.robot, "not a valid URDF robot (urdfdom: " + message + ")");
}

/// URDF names become CSV column names: no separators, quotes, white space or control characters.
void UrdfMapper::check_name(const std::string& what, const std::string& name, int line) const {
  const bool bad = std::any_of(name.begin(), name.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u <= ' ' || c == ',' || c == '"' || c == '\'' || u == 0x7f;
  });
  if (name.empty() || bad)
    fail(line, what + " name '" + echo(name) + "' is empty or holds a comma, quote, white space or control character");
  if (name.size() > limits::kNameCharacters)
    fail(line, what + " name has " + std::to_string(name.size()) + " characters, over the limit of " +
                   std::to_string(limits::kNameCharacters));
}

std::string UrdfMapper::resolve(const std::string& filename, int line) const {
  const std::string package = "package://", file_uri = "file://";
  if (filename.rfind(package, 0) == 0) {
    const std::string rest = filename.substr(package.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (const auto it = packages_.scene.find(name); it != packages_.scene.end())
      return (fs::path(it->second) / inside).lexically_normal().string();
    for (const std::string& folder : packages_.ros_package_path) {
      std::error_code ec;
      if (fs::is_directory(fs::path(folder) / name, ec)) return (fs::path(folder) / name / inside).lexically_normal().string();
      if (fs::path(folder).lexically_normal().filename() == name && fs::is_directory(folder, ec))
        return (fs::path(folder) / inside).lexically_normal().string();
    }
    fail(line, "mesh '" + echo(filename) + "': package '" + echo(name) +
                   "' is unknown (give it as <package name=\"" + echo(name) +
                   "\" path=\"...\"/> in the scene's <robot>, or in ROS_PACKAGE_PATH)");
  }
  if (filename.rfind(file_uri, 0) == 0) return fs::path(filename.substr(file_uri.size())).lexically_normal().string();
  if (filename.find("://") != std::string::npos) fail(line, "mesh '" + echo(filename) + "': only package:// and file:// URIs are understood");
  const fs::path written(filename);
  return (written.is_absolute() ? written : fs::path(file_).parent_path() / written).lexically_normal().string();
}

Shape UrdfMapper::mesh_shape(const urdf::Mesh& mesh, int line) const {
  Shape s;
  s.kind = Shape::Kind::Mesh;
  s.source_line = line;
  s.mesh_file = resolve(mesh.filename, line);
  const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
  if (!(scale.minCoeff() > 0) || !scale.allFinite())
    fail(line, "mesh '" + echo(mesh.filename) + "': every scale factor must be positive (a mirrored mesh turns inside out)");
  std::string why;
  // COLLADA files come in metres (assimp applies their <unit>, mesh_file.h); the others are
  // taken as metres, URDF's unit.
  if (!read_mesh_file(s.mesh_file, 1, s.mesh, why)) fail(line, "mesh '" + echo(mesh.filename) + "' ('" + s.mesh_file + "'): " + why);
  for (Eigen::Vector3d& v : s.mesh.vertices) v = v.cwiseProduct(scale);
  // A uniform scale is kept for documentation; a non-uniform one is in the vertices only.
  s.mesh_scale = scale.x() == scale.y() && scale.y() == scale.z() ? scale.x() : 1;
  return s;
}

void UrdfMapper::add_geometry(const urdf::Link& link, int tv_link, const Pose& X_LU) {
  const std::vector<int>& collision_lines = lines_.collision[link.name];
  const std::vector<int>& visual_lines = lines_.visual[link.name];
  auto line_of = [&](const std::vector<int>& lines, std::size_t k) {
    return k < lines.size() ? lines[k] : link_line(link.name);
  };
  // Visual meshes are not planned with, but one that does not resolve or read is a broken file.
  for (std::size_t k = 0; k < link.visual_array.size(); ++k) {
    const auto& visual = link.visual_array[k];
    if (visual && visual->geometry && visual->geometry->type == urdf::Geometry::MESH)
      mesh_shape(static_cast<const urdf::Mesh&>(*visual->geometry), line_of(visual_lines, k));
  }
  for (std::size_t k = 0; k < link.collision_array.size(); ++k) {
    const auto& collision = link.collision_array[k];
    const int line = line_of(collision_lines, k);
    if (!collision || !collision->geometry) fail(line, "link '" + link.name + "': a <collision> without <geometry>");
    Shape s;
    const urdf::Geometry& g = *collision->geometry;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(g);
        s.kind = Shape::Kind::Box;
        s.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        if (!(s.box_size.minCoeff() > 0)) fail(line, "link '" + link.name + "': a box needs positive edge lengths");
        s.mesh = tessellate_box(s.box_size);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
        s.kind = Shape::Kind::Cylinder;
        s.radius = cylinder.radius;
        s.length = cylinder.length;
        if (!(s.radius > 0 && s.length > 0)) fail(line, "link '" + link.name + "': a cylinder needs a positive radius and length");
        s.mesh = tessellate_cylinder(s.radius, s.length);
        break;
      }
      case urdf::Geometry::SPHERE: {
        s.kind = Shape::Kind::Sphere;
        s.radius = static_cast<const urdf::Sphere&>(g).radius;
        if (!(s.radius > 0)) fail(line, "link '" + link.name + "': a sphere needs a positive radius");
        s.mesh = tessellate_sphere(s.radius);
        break;
      }
      case urdf::Geometry::MESH: s = mesh_shape(static_cast<const urdf::Mesh&>(g), line); break;
    }
    s.source_line = line;
    s.X_FS = X_LU * to_pose(collision->origin);
    out_.robot.links[tv_link].shapes.push_back(std::move(s));
  }
  if (const auto& inertial = link.inertial) {
    if (!(inertial->mass >= 0) || !std::isfinite(inertial->mass))
      fail(link_line(link.name), "link '" + link.name + "': mass " + format_short(inertial->mass) + " kg is negative or not finite");
    MassProperties body;
    body.mass = inertial->mass;
    body.inertia << inertial->ixx, inertial->ixy, inertial->ixz, inertial->ixy, inertial->iyy, inertial->iyz, inertial->ixz,
        inertial->iyz, inertial->izz;
    if (!body.inertia.allFinite()) fail(link_line(link.name), "link '" + link.name + "': the inertia tensor is not finite");
    bodies_[tv_link].push_back(body);
    body_poses_[tv_link].push_back(X_LU * to_pose(inertial->origin));  // the inertial frame I in link frame L
  }
}

/// A movable joint: the URDF axis a is folded into the fixed origin, X_PJ = X_PU·origin·R_a
/// with R_a turning +z onto a, so the joint moves about (along) its local z (section 4.1); the
/// child's tvplan frame is its URDF frame turned by R_a, X_LU = R_a⁻¹.
void UrdfMapper::add_joint(const urdf::Joint& joint, int parent, const Pose& X_PU) {
  const int line = joint_line(joint.name);
  check_name("joint", joint.name, line);
  const int axis_line = lines_.axis.count(joint.name) ? lines_.axis.at(joint.name) : line;
  Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!(axis.norm() > 1e-12) || !axis.allFinite()) fail(axis_line, "joint '" + joint.name + "': the axis is the zero vector");
  axis.normalize();
  Pose R_a = Pose::Identity();
  if (axis != Eigen::Vector3d::UnitZ()) R_a.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();

  Joint j;
  j.name = joint.name;
  j.source_line = line;
  j.parent_link = parent;
  j.X_PJ = X_PU * to_pose(joint.parent_to_joint_origin_transform) * R_a;
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: j.type = JointType::Revolute; break;
    case urdf::Joint::PRISMATIC: j.type = JointType::Prismatic; break;
    case urdf::Joint::FIXED:
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
    case urdf::Joint::UNKNOWN: break;  // refused by visit()
  }
  if (const auto& limits = joint.limits) {
    if (joint.type != urdf::Joint::CONTINUOUS) {
      j.lower = limits->lower;
      j.upper = limits->upper;
      if (!(j.lower <= j.upper))
        fail(line, "joint '" + joint.name + "': lower limit " + format_short(j.lower) + " is above upper limit " + format_short(j.upper));
    }
    if (limits->effort < 0 || limits->velocity < 0)
      fail(line, "joint '" + joint.name + "': a negative effort or velocity limit");
    // URDF writes 0 where a limit is unknown: no limit (the scene's <joint_override> can set one).
    j.max_effort = limits->effort > 0 ? limits->effort : kInfinity;
    j.max_velocity = limits->velocity > 0 ? limits->velocity : kInfinity;
  }
  const urdf::Link& child = *model_->getLink(joint.child_link_name);
  Link l;
  l.name = child.name;
  l.source_line = link_line(child.name);
  check_name("link", l.name, l.source_line);
  j.child_link = static_cast<int>(out_.robot.links.size());
  out_.robot.links.push_back(std::move(l));
  bodies_.emplace_back();
  body_poses_.emplace_back();
  out_.joints[j.name] = static_cast<int>(out_.robot.joints.size());
  out_.robot.joints.push_back(j);
  movable_.push_back(&joint);
  visit(child, j.child_link, R_a.inverse());
}

/// Depth first from the root; child joints in file order. A fixed joint merges its child into
/// the current tvplan link at the joint's origin.
void UrdfMapper::visit(const urdf::Link& link, int tv_link, const Pose& X_LU) {
  out_.links[link.name] = {tv_link, X_LU};
  add_geometry(link, tv_link, X_LU);
  std::vector<const urdf::Joint*> joints;
  for (const auto& j : link.child_joints) joints.push_back(j.get());
  std::sort(joints.begin(), joints.end(), [&](const urdf::Joint* a, const urdf::Joint* b) {
    return joint_line(a->name) < joint_line(b->name);
  });
  for (const urdf::Joint* joint : joints) {
    const int line = joint_line(joint->name);
    switch (joint->type) {
      case urdf::Joint::FIXED:
        visit(*model_->getLink(joint->child_link_name), tv_link, X_LU * to_pose(joint->parent_to_joint_origin_transform));
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC: add_joint(*joint, tv_link, X_LU); break;
      case urdf::Joint::FLOATING:
      case urdf::Joint::PLANAR:
        fail(line, "joint '" + joint->name + "' is " + (joint->type == urdf::Joint::FLOATING ? "floating" : "planar") +
                       ": tvplan plans robots with a fixed base and revolute, continuous, prismatic or fixed joints only");
      case urdf::Joint::UNKNOWN: fail(line, "joint '" + joint->name + "' has an unknown type");
    }
  }
}

/// Mimic joints follow another joint, θ = multiplier·x + offset (Def. 4.6); chains of mimic
/// joints are composed. Every other movable joint is a configuration dimension, in file order.
void UrdfMapper::set_dependencies() {
  RobotModel& r = out_.robot;
  std::vector<int> order(r.joints.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return r.joints[a].source_line < r.joints[b].source_line; });
  for (int k : order)
    if (!movable_[k]->mimic) {
      r.joints[k].dof = r.num_dofs();
      Dof dof;
      dof.name = r.joints[k].name;
      dof.primary_joint = k;
      r.dofs.push_back(dof);
    }
  for (int k : order) {
    Joint& j = r.joints[k];
    double a = 1, b = 0;
    std::set<int> seen{k};
    for (int at = k; movable_[at]->mimic;) {
      const urdf::JointMimic& mimic = *movable_[at]->mimic;
      const int line = lines_.mimic.count(movable_[at]->name) ? lines_.mimic.at(movable_[at]->name) : r.joints[at].source_line;
      const auto it = out_.joints.find(mimic.joint_name);
      if (it == out_.joints.end())
        fail(line, "joint '" + movable_[at]->name + "' mimics '" + echo(mimic.joint_name) + "', which is no movable joint of the robot");
      if (mimic.multiplier == 0) fail(line, "joint '" + movable_[at]->name + "': a mimic multiplier of 0 never moves it");
      if (!seen.insert(it->second).second) fail(line, "joint '" + movable_[at]->name + "': its mimic joints form a cycle");
      b = a * mimic.offset + b;
      a = a * mimic.multiplier;
      at = it->second;
      j.dof = r.joints[at].dof;  // set once the chain reaches an independent joint
    }
    j.dep_a = a;
    j.dep_b = b;
  }
}

UrdfRobot UrdfMapper::read() {
  const std::string text = read_input_file(file_, limits::kSceneFileBytes, "URDF file");
  index_lines(text);
  model_ = parse(text);
  const urdf::LinkConstSharedPtr root = model_->getRoot();
  if (!root) fail(lines_.robot, "not a valid URDF robot: no root link");
  Link base;
  base.name = root->name;
  base.source_line = link_line(root->name);
  check_name("link", base.name, base.source_line);
  out_.robot.links.push_back(base);
  bodies_.emplace_back();
  body_poses_.emplace_back();
  visit(*root, 0, Pose::Identity());
  for (std::size_t l = 0; l < out_.robot.links.size(); ++l)
    out_.robot.links[l].mass = combine_mass_properties(bodies_[l], body_poses_[l]);
  set_dependencies();
  if (const std::optional<DofLimitFault> fault = intersect_dof_limits(out_.robot)) {
    const Joint& j = out_.robot.joints[fault->joint];
    fail(j.source_line, "no value of joint '" + out_.robot.joints[out_.robot.dofs[fault->dof].primary_joint].name +
                            "' keeps mimic joint '" + j.name + "' within its limits");
  }
  for (const auto& [name, line] : lines_.link) out_.link_lines[name] = line;
  for (const auto& [name, line] : lines_.joint) out_.joint_lines[name] = line;
  return std::move(out_);
}

}  // namespace

std::vector<std::string> split_ros_package_path(const char* value) {
  std::vector<std::string> folders;
  if (value == nullptr) return folders;
  std::string s = value;
  for (std::size_t start = 0; start <= s.size();) {
    const std::size_t colon = std::min(s.find(':', start), s.size());
    if (colon > start) folders.push_back(s.substr(start, colon - start));
    start = colon + 1;
  }
  return folders;
}

UrdfRobot read_urdf_robot(const std::string& path, const PackagePaths& packages) { return UrdfMapper(path, packages).read(); }

std::vector<std::pair<int, int>> read_srdf_disabled_pairs(const std::string& path, const UrdfRobot& urdf) {
  const std::string text = read_input_file(path, limits::kSceneFileBytes, "SRDF file");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(path, doc.ErrorLineNum(), "malformed XML: " + xml_error_words(doc.ErrorID(), "an element"));
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "robot")
    throw InputError(path, root ? root->GetLineNum() : 1, "not an SRDF file: the top-level element is not <robot>");
  std::vector<std::pair<int, int>> pairs;
  for (const auto* e = root->FirstChildElement("disable_collisions"); e; e = e->NextSiblingElement("disable_collisions")) {
    int ends[2];
    for (int k = 0; k < 2; ++k) {
      const char* attribute = k == 0 ? "link1" : "link2";
      const char* name = e->Attribute(attribute);
      if (name == nullptr) throw InputError(path, e->GetLineNum(), std::string("<disable_collisions> needs attribute '") + attribute + "'");
      const auto it = urdf.links.find(name);
      if (it == urdf.links.end())
        throw InputError(path, e->GetLineNum(), std::string("<disable_collisions> ") + attribute + "=\"" + echo(name) +
                                                    "\": the URDF robot has no link of that name");
      ends[k] = it->second.link;
    }
    if (ends[0] != ends[1]) pairs.emplace_back(std::min(ends[0], ends[1]), std::max(ends[0], ends[1]));
  }
  return pairs;
}

}  // namespace tvplan::io_detail
