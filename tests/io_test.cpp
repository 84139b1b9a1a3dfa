// Tests of io/: the scene reader (units, DH origins, dependencies, mass properties, obstacle
// motions and σ, the demo scene's promises), every bad scene under tests/bad_scenes/ with its
// exact message, and the CSV readers/writers.
#include <gtest/gtest.h>
#include <muParser.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include "collision/collision.h"
#include "io/input_file.h"
#include "io/io.h"
#include "io/limits.h"
#include "io/numbers.h"
#include "kinematics/kinematics.h"
#include "model/build.h"
#include "sample_robots.h"

namespace tvplan {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

std::string source_path(const std::string& relative) { return std::string(TVPLAN_SOURCE_DIR) + "/" + relative; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh folder for files a test writes, removed when the test ends.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = fs::temp_directory_path() / ("tvplan_io_test_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    return names;
  }

 private:
  fs::path path_;
};

/// What parse_scene throws for `xml` (the message without file and line), or "" if it parses.
std::string parse_error(const std::string& xml) {
  try {
    parse_scene(xml, "inline.xml");
  } catch (const InputError& e) {
    return e.message();
  }
  return "";
}

const Joint& joint_named(const RobotModel& r, const std::string& name) {
  for (const Joint& j : r.joints)
    if (j.name == name) return j;
  throw std::runtime_error("no joint " + name);
}
const Link& link_named(const RobotModel& r, const std::string& name) {
  for (const Link& l : r.links)
    if (l.name == name) return l;
  throw std::runtime_error("no link " + name);
}

// ---------------------------------------------------------------------------------------------
// The demo scene and the examples.

TEST(IoScene, DemoParsesInSiUnits) {
  const Scene s = load_scene(source_path("scenes/demo.xml"));
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.units.length_name, "mm");
  EXPECT_EQ(s.units.angle_name, "deg");
  ASSERT_EQ(s.robots.size(), 1u);
  const RobotModel& arm = s.robots[0];
  EXPECT_EQ(arm.num_links(), 3);
  EXPECT_EQ(arm.num_joints(), 2);
  ASSERT_EQ(arm.num_dofs(), 2);
  // 1e-12: a value written in mm/deg and multiplied by 0.001 or π/180 is within a few ulps.
  const double tol = 1e-12;
  EXPECT_NEAR(s.gravity.z(), -9.81, tol);
  EXPECT_NEAR(joint_named(arm, "elbow").X_PJ.translation().x(), 0.5, tol);
  EXPECT_NEAR(joint_named(arm, "shoulder").upper, 190 * kPi / 180, tol);
  EXPECT_NEAR(joint_named(arm, "shoulder").max_velocity, 120 * kPi / 180, tol);
  EXPECT_EQ(joint_named(arm, "shoulder").max_effort, 60);
  EXPECT_NEAR(link_named(arm, "forearm").collision_centre.x(), 0.2, tol);
  // The base is rolled by 90°: joint z axes along world -y.
  EXPECT_NEAR((arm.X_WB.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, -1, 0)).norm(), 0, tol);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_FALSE(s.obstacles[0].is_static());
  EXPECT_NEAR(s.obstacles[0].sigma.translational, 0.3, tol);
  EXPECT_NEAR(s.obstacles[0].sigma.rotational, 36 * kPi / 180, tol);
  ASSERT_EQ(s.tasks.size(), 1u);
  EXPECT_NEAR(s.tasks[0].q_start[0], 30 * kPi / 180, tol);
  EXPECT_NEAR(s.tasks[0].q_goal[0], 150 * kPi / 180, tol);
  EXPECT_EQ(s.tasks[0].t_goal, 10);
  EXPECT_NEAR(s.parameters.precision, 0.01, tol);
  EXPECT_NEAR(s.parameters.step_size_revolute, 10 * kPi / 180, tol);
  EXPECT_FALSE(s.camera.automatic);
  EXPECT_NEAR(s.camera.eye.y(), -3, tol);
}

TEST(IoScene, DemoGravityAtRestStaysWithinTorqueLimits) {
  // For every joint, bound the static gravity torque over all configurations: each link l
  // below joint j contributes m_l·|g|·(distance of its centre of mass from joint j's origin),
  // and that distance is at most the sum of the joint offsets on the path plus |c_l|.
  const Scene s = load_scene(source_path("scenes/demo.xml"));
  const RobotModel& r = s.robots[0];
  for (const Joint& j : r.joints) {
    double bound = 0;
    std::vector<std::pair<int, double>> stack = {{j.child_link, 0.0}};
    while (!stack.empty()) {
      const auto [l, path] = stack.back();
      stack.pop_back();
      const Link& link = r.links[l];
      bound += link.mass.mass * s.gravity.norm() * (path + link.mass.centre_of_mass.norm());
      for (int k : link.child_joints) stack.emplace_back(r.joints[k].child_link, path + r.joints[k].X_PJ.translation().norm());
    }
    EXPECT_GT(bound, 0) << j.name;
    EXPECT_LT(bound, j.max_effort) << j.name;
  }
}

TEST(IoScene, DemoStraightMotionCollidesAndAnEarlySwingIsFree) {
  const Scene s = load_scene(source_path("scenes/demo.xml"));
  const RobotModel& r = s.robots[0];
  const Task& task = s.tasks[0];
  const CollisionWorld world = make_collision_world(s, 0);
  CollisionData data = make_collision_data(world);
  KinematicsData k = make_kinematics_data(r);
  auto place = [&](const Eigen::VectorXd& q, double t) {
    forward_kinematics(r, q, k);
    place_bodies(world, data, k.X_WL, t);
  };
  place(task.q_start, task.t_start);
  EXPECT_FALSE(in_collision(world, data));
  place(task.q_goal, task.t_goal);
  EXPECT_FALSE(in_collision(world, data));

  // Linear interpolation over [t_start, t_goal] hits the cube.
  bool straight_collides = false;
  for (int i = 0; i <= 1000 && !straight_collides; ++i) {
    const double u = i / 1000.0, t = task.t_start + u * (task.t_goal - task.t_start);
    place(task.q_start + u * (task.q_goal - task.q_start), t);
    straight_collides = in_collision(world, data);
  }
  EXPECT_TRUE(straight_collides);

  // Swing in T = 2.5 s with the smooth step 3u² - 2u³, then rest at the goal. Peak speed
  // 1.5·Δ/T and acceleration 6·Δ/T² must respect the dimension's limits.
  const double T = 2.5;
  const Eigen::VectorXd delta = task.q_goal - task.q_start;
  for (int d = 0; d < r.num_dofs(); ++d) {
    EXPECT_LE(1.5 * std::abs(delta[d]) / T, r.dofs[d].max_velocity);
    EXPECT_LE(6 * std::abs(delta[d]) / (T * T), r.dofs[d].max_acceleration);
  }
  // Samples every 5 ms, each free with a 5 mm safety distance: between samples no point moves
  // more than 2.5 ms · (arm tip ≤ 1.26 rad/s · 0.93 m + cube ≤ 0.3 m/s + 0.63 rad/s · 0.18 m)
  // ≈ 4 mm, so the gap never closes in between.
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 0.005, u = std::min(1.0, t / T);
    place(task.q_start + (3 * u * u - 2 * u * u * u) * delta, t);
    ASSERT_TRUE(free_with_safety_distance(world, data, 0.005)) << "t = " << t;
  }
}

TEST(IoScene, ExamplesParse) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(source_path("scenes/examples")))
    if (e.path().extension() == ".xml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 4u);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const Scene s = load_scene(f);
    EXPECT_EQ(s.name, fs::path(f).stem().string());
    EXPECT_FALSE(s.robots.empty());
    EXPECT_FALSE(s.tasks.empty());
    for (const RobotModel& r : s.robots) EXPECT_EQ(r.topology.joint_order.size(), r.joints.size());
  }
}

TEST(IoScene, TwoRobotsAndTasksInOneScene) {
  const Scene s = load_scene(source_path("scenes/examples/two_robots.xml"));
  ASSERT_EQ(s.robots.size(), 2u);
  ASSERT_EQ(s.tasks.size(), 2u);
  EXPECT_EQ(s.robots[s.tasks[0].robot].name, "screw");
  EXPECT_EQ(s.robots[s.tasks[1].robot].name, "slider");
  // 1e-12: conversion rounding only.
  EXPECT_NEAR(s.tasks[1].q_goal[0], 0.9, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Units, origins, dependencies.

/// Replaces {L:v} by v·length, {A:v} by v·angle and {LA:v} by v·length/angle (printed with 17
/// significant digits), so one scene can be written in any units.
std::string in_units(const std::string& text, double per_metre, double per_radian) {
  const std::regex token(R"(\{(L|A|LA):([-0-9.e]+)\})");
  std::string out;
  auto begin = std::sregex_iterator(text.begin(), text.end(), token);
  std::size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out += text.substr(last, m.position() - last);
    const double v = std::stod(m[2].str());
    const double scale = m[1] == "L" ? per_metre : m[1] == "A" ? per_radian : per_metre / per_radian;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", v * scale);
    out += buffer;
    last = m.position() + m.length();
  }
  return out + text.substr(last);
}

const char* kUnitsScene = R"xml(<scene>
  <units length="UNIT_L" angle="UNIT_A"/>
  <gravity xyz="{L:0.1} {L:-0.2} {L:-9.81}"/>
  <parameters precision="{L:0.02}" step_size_revolute="{A:0.15}" step_size_prismatic="{L:0.03}" step_size_time="0.2"/>
  <camera eye="{L:2} {L:-3} {L:1}" target="{L:0} {L:0} {L:0.5}" fov="{A:0.7}"/>
  <robot name="r">
    <origin xyz="{L:0.1} {L:0.2} {L:0.3}" rpy="{A:0.1} {A:0.2} {A:0.3}"/>
    <link name="base"><cylinder radius="{L:0.1}" length="{L:0.2}" segments="12"/></link>
    <link name="a">
      <box size="{L:0.4} {L:0.05} {L:0.06}" xyz="{L:0.2} {L:0} {L:0}" rpy="{A:0} {A:0.25} {A:0}"/>
      <inertial mass="2" com="{L:0.2} {L:0.01} {L:0}" inertia="0.003 0 0 0.03 0 0.03"/>
      <collision_centre xyz="{L:0.3} {L:0} {L:0}"/>
    </link>
    <link name="b"><sphere radius="{L:0.05}" xyz="{L:0.1} {L:0} {L:0}"/></link>
    <joint name="spin" type="revolute" parent="base" child="a">
      <origin xyz="{L:0} {L:0} {L:0.25}" rpy="{A:0.5} {A:-0.4} {A:1.2}"/>
      <limit lower="{A:-2}" upper="{A:2.5}" effort="30" velocity="{A:1.5}" acceleration="{A:4}"/>
    </joint>
    <joint name="slide" type="prismatic" parent="a" child="b">
      <dh a="{L:0.4}" alpha="{A:-1.2}" d="{L:0.05}" theta="{A:0.3}"/>
      <limit lower="{L:-0.3}" upper="{L:0.3}" effort="100" velocity="{L:0.5}"/>
      <follows joint="spin" factor="{LA:0.1}" offset="{L:0.02}"/>
    </joint>
  </robot>
  <obstacle name="moving">
    <box size="{L:0.1} {L:0.1} {L:0.1}"/>
    <formula x="{L:0.5} + {L:0.1}*t" y="{L:0.2}*sin(t)" yaw="{A:0.2}*t">
      <max_speed translational="{L:0.3}" rotational="{A:0.2}"/>
    </formula>
  </obstacle>
  <obstacle name="keyed">
    <sphere radius="{L:0.1}"/>
    <keyframes>
      <keyframe t="0" x="{L:1}" pitch="{A:0}"/>
      <keyframe t="2" x="{L:1.5}" pitch="{A:0.3}"/>
    </keyframes>
  </obstacle>
  <task name="go"><start t="0" q="{A:0.1}"/><goal t="3" q="{A:1.9}"/></task>
</scene>)xml";

std::string units_scene(const std::string& length, const std::string& angle, double per_metre, double per_radian) {
  std::string text = in_units(kUnitsScene, per_metre, per_radian);
  text.replace(text.find("UNIT_L"), 6, length);
  text.replace(text.find("UNIT_A"), 6, angle);
  return text;
}

TEST(IoScene, UnitsConvertToSi) {
  const Scene si = parse_scene(units_scene("m", "rad", 1, 1), "si.xml");
  const Scene mm = parse_scene(units_scene("mm", "deg", 1000, 180 / kPi), "mm.xml");
  const Scene cm = parse_scene(units_scene("cm", "rad", 100, 1), "cm.xml");
  // Printing v·scale with 17 digits and reading it back times 1/scale gives v within a few
  // ulps; 1e-12 absolute on values of order 1 allows that and nothing else.
  const double tol = 1e-12;
  for (const Scene* s : {&mm, &cm}) {
    EXPECT_NEAR((s->gravity - si.gravity).norm(), 0, tol);
    EXPECT_NEAR(s->parameters.precision, si.parameters.precision, tol);
    EXPECT_NEAR(s->parameters.step_size_revolute, si.parameters.step_size_revolute, tol);
    EXPECT_NEAR(s->parameters.step_size_prismatic, si.parameters.step_size_prismatic, tol);
    EXPECT_NEAR((s->camera.eye - si.camera.eye).norm(), 0, tol);
    EXPECT_NEAR(s->camera.fov_deg, si.camera.fov_deg, 1e-10);  // degrees: values of order 40
    const RobotModel &a = s->robots[0], &b = si.robots[0];
    EXPECT_NEAR((a.X_WB.matrix() - b.X_WB.matrix()).norm(), 0, tol);
    for (int j = 0; j < a.num_joints(); ++j) {
      EXPECT_NEAR((a.joints[j].X_PJ.matrix() - b.joints[j].X_PJ.matrix()).norm(), 0, tol);
      EXPECT_NEAR(a.joints[j].lower, b.joints[j].lower, tol);
      EXPECT_NEAR(a.joints[j].upper, b.joints[j].upper, tol);
      EXPECT_NEAR(a.joints[j].max_velocity, b.joints[j].max_velocity, tol);
      EXPECT_NEAR(a.joints[j].dep_a, b.joints[j].dep_a, tol);
      EXPECT_NEAR(a.joints[j].dep_b, b.joints[j].dep_b, tol);
    }
    for (int d = 0; d < a.num_dofs(); ++d) {
      EXPECT_NEAR(a.dofs[d].lower, b.dofs[d].lower, tol);
      EXPECT_NEAR(a.dofs[d].upper, b.dofs[d].upper, tol);
      EXPECT_NEAR(a.dofs[d].max_velocity, b.dofs[d].max_velocity, tol);
    }
    for (int l = 0; l < a.num_links(); ++l) {
      EXPECT_NEAR((a.links[l].collision_centre - b.links[l].collision_centre).norm(), 0, tol);
      EXPECT_NEAR((a.links[l].mass.centre_of_mass - b.links[l].mass.centre_of_mass).norm(), 0, tol);
      ASSERT_EQ(a.links[l].shapes.size(), b.links[l].shapes.size());
      for (std::size_t k = 0; k < a.links[l].shapes.size(); ++k) {
        const Shape &sa = a.links[l].shapes[k], &sb = b.links[l].shapes[k];
        EXPECT_NEAR((sa.X_FS.matrix() - sb.X_FS.matrix()).norm(), 0, tol);
        ASSERT_EQ(sa.mesh.vertices.size(), sb.mesh.vertices.size());
        for (std::size_t v = 0; v < sa.mesh.vertices.size(); ++v) EXPECT_NEAR((sa.mesh.vertices[v] - sb.mesh.vertices[v]).norm(), 0, tol);
      }
    }
    for (std::size_t o = 0; o < si.obstacles.size(); ++o) {
      for (double t : {0.0, 0.7, 1.3, 2.9}) {
        EXPECT_NEAR((s->obstacles[o].motion->pose(t).matrix() - si.obstacles[o].motion->pose(t).matrix()).norm(), 0, tol);
      }
      EXPECT_NEAR(s->obstacles[o].sigma.translational, si.obstacles[o].sigma.translational, tol);
      EXPECT_NEAR(s->obstacles[o].sigma.rotational, si.obstacles[o].sigma.rotational, tol);
    }
    EXPECT_NEAR((s->tasks[0].q_start - si.tasks[0].q_start).norm(), 0, tol);
    EXPECT_NEAR((s->tasks[0].q_goal - si.tasks[0].q_goal).norm(), 0, tol);
  }
  // And the SI values are the ones written: spot checks against the numbers in the text.
  const RobotModel& r = si.robots[0];
  EXPECT_NEAR(si.gravity.z(), -9.81, tol);
  EXPECT_NEAR(joint_named(r, "slide").dep_a, 0.1, tol);   // [m/rad]
  EXPECT_NEAR(joint_named(r, "slide").dep_b, 0.02, tol);  // [m]
  // Dimension limits implied by both joints: spin x ∈ [-2, 2.5], slide 0.1·x + 0.02 ∈ [-0.3, 0.3]
  // gives x ∈ [-3.2, 2.8]; velocity min(1.5, 0.5 / 0.1).
  EXPECT_NEAR(r.dofs[0].lower, -2, tol);
  EXPECT_NEAR(r.dofs[0].upper, 2.5, tol);
  EXPECT_NEAR(r.dofs[0].max_velocity, 1.5, tol);
  EXPECT_NEAR(si.camera.fov_deg, 0.7 * 180 / kPi, 1e-10);
  // The formula obstacle at t = 1: x = 0.6, y = 0.2·sin 1, yaw 0.2.
  const Pose X = si.obstacles[0].motion->pose(1);
  EXPECT_NEAR(X.translation().x(), 0.6, tol);
  EXPECT_NEAR(X.translation().y(), 0.2 * std::sin(1.0), tol);
  EXPECT_NEAR(Eigen::AngleAxisd(X.linear()).angle(), 0.2, tol);
}

TEST(IoScene, DhOriginIsModifiedDenavitHartenberg) {
  const Scene s = load_scene(source_path("scenes/examples/keyframe_obstacle.xml"));
  const RobotModel& r = s.robots[0];
  // Craig's convention written out: Rot_x(alpha) · Trans_x(a) · Trans_z(d) · Rot_z(theta).
  auto craig = [](double a, double alpha, double d, double theta) {
    return Pose(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX())) * Eigen::Translation3d(a, 0, 0) *
           Eigen::Translation3d(0, 0, d) * Pose(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  };
  // 1e-15 on entries of order 1: the same products in another order, a few ulps apart.
  EXPECT_NEAR((joint_named(r, "waist").X_PJ.matrix() - craig(0, 0, 0.5, 0).matrix()).norm(), 0, 1e-15);
  EXPECT_NEAR((joint_named(r, "shoulder").X_PJ.matrix() - craig(0, -kPi / 2, 0, 0).matrix()).norm(), 0, 1e-15);
  EXPECT_NEAR((joint_named(r, "elbow").X_PJ.matrix() - craig(0.4, 0, 0, 0).matrix()).norm(), 0, 1e-15);
  // A non-trivial row: every parameter non-zero, compared with dh_origin itself.
  const Scene t = parse_scene(R"(<scene><robot name="r"><link name="a"/><link name="b"/>
      <joint name="j" type="revolute" parent="a" child="b"><dh a="0.3" alpha="0.4" d="0.2" theta="-0.7"/>
      <limit lower="-1" upper="1" effort="1"/></joint></robot>
      <task name="x"><start t="0" q="0"/><goal t="1" q="0"/></task></scene>)",
                              "dh.xml");
  EXPECT_NEAR((t.robots[0].joints[0].X_PJ.matrix() - craig(0.3, 0.4, 0.2, -0.7).matrix()).norm(), 0, 1e-15);
  EXPECT_NEAR((t.robots[0].joints[0].X_PJ.matrix() - dh_origin(0.3, 0.4, 0.2, -0.7).matrix()).norm(), 0, 1e-15);
}

TEST(IoScene, DependentJointsShareADimension) {
  const Scene g = load_scene(source_path("scenes/examples/gripper.xml"));
  const RobotModel& r = g.robots[0];
  EXPECT_EQ(r.num_joints(), 3);
  ASSERT_EQ(r.num_dofs(), 2);
  const Joint& left = joint_named(r, "left_jaw");
  const Joint& right = joint_named(r, "right_jaw");
  EXPECT_EQ(left.dof, right.dof);
  EXPECT_EQ(r.dofs[left.dof].name, "left_jaw");
  EXPECT_EQ(left.dep_a, 1);
  EXPECT_EQ(right.dep_a, -1);
  EXPECT_EQ(right.dep_b, 0);
  // 1e-15: 6 cm converted to metres.
  EXPECT_NEAR(r.dofs[left.dof].lower, 0, 1e-15);
  EXPECT_NEAR(r.dofs[left.dof].upper, 0.06, 1e-15);

  // The helicoidal joint: three joints, one dimension; lift rises 0.1 mm per degree.
  const Scene h = load_scene(source_path("scenes/examples/two_robots.xml"));
  const RobotModel& screw = h.robots[0];
  EXPECT_EQ(screw.num_joints(), 3);
  ASSERT_EQ(screw.num_dofs(), 1);
  const double deg = kPi / 180;
  // 1e-15 relative: unit conversion of the written numbers.
  EXPECT_NEAR(joint_named(screw, "lift").dep_a, 0.0001 / deg, 1e-15 / deg);
  EXPECT_EQ(joint_named(screw, "counter").dep_a, -1);
  EXPECT_NEAR(screw.dofs[0].upper, 1800 * deg, 1e-12);
  // The lift's 0.05 m/s caps the spin at 0.05 / 0.0001 = 500°/s, below its own 720°/s.
  EXPECT_NEAR(screw.dofs[0].max_velocity, 500 * deg, 1e-12);
  // A task at 1440° lifts the carriage 144 mm.
  Eigen::VectorXd theta;
  joint_values(screw, h.tasks[0].q_goal, theta);
  EXPECT_NEAR(theta[2], 0.144, 1e-12);
  EXPECT_NEAR(theta[1], -1440 * deg, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Mass properties, meshes.

const char* kMassScene = R"(<scene>
  <robot name="r">
    <link name="base"/>
    <link name="from_density">
      <box size="0.2 0.1 0.05" xyz="0.1 0.02 0" rpy="0 0 1.5707963267948966"/>
      <inertial density="1000"/>
    </link>
    <link name="given">
      <inertial mass="1" com="0.1 0.02 0" inertia="0.00354166666666666667 0 0 0.00104166666666666667 0 0.00416666666666666667"/>
    </link>
    <link name="prism">
      <cylinder radius="0.05" length="0.3" segments="12"/>
      <inertial density="2000"/>
    </link>
    <joint name="a" type="revolute" parent="base" child="from_density"><limit lower="-1" upper="1" effort="1"/></joint>
    <joint name="b" type="revolute" parent="base" child="given"><limit lower="-1" upper="1" effort="1"/></joint>
    <joint name="c" type="revolute" parent="base" child="prism"><limit lower="-1" upper="1" effort="1"/></joint>
  </robot>
  <task name="t"><start t="0" q="0 0 0"/><goal t="1" q="0 0 0"/></task>
</scene>)";

TEST(IoScene, MassFromDensityMatchesGivenMassProperties) {
  const Scene s = parse_scene(kMassScene, "mass.xml");
  const RobotModel& r = s.robots[0];
  // A 0.2 × 0.1 × 0.05 m box of 1000 kg/m³ weighs 1 kg; turned by 90° about z its moments
  // about x and y swap. The given link states the closed form. Mirtich is exact on a box, so
  // only rounding separates them: 1e-12 on values of order 1e-3 to 1.
  const MassProperties& d = link_named(r, "from_density").mass;
  const MassProperties& g = link_named(r, "given").mass;
  EXPECT_NEAR(d.mass, g.mass, 1e-12);
  EXPECT_NEAR((d.centre_of_mass - g.centre_of_mass).norm(), 0, 1e-12);
  EXPECT_NEAR((d.inertia - g.inertia).norm(), 0, 1e-12);
  // A primitive's mass properties are those of the solid the scene declares, whatever its
  // tessellation (12 segments here): the cylinder's closed form.
  const MassProperties& p = link_named(r, "prism").mass;
  const double R = 0.05, L = 0.3, rho = 2000;
  const double m = rho * kPi * R * R * L;
  EXPECT_NEAR(p.mass, m, 1e-12);
  EXPECT_NEAR(p.inertia(2, 2), m * R * R / 2, 1e-12);
  EXPECT_NEAR(p.inertia(0, 0), m * (3 * R * R + L * L) / 12, 1e-12);
  EXPECT_NEAR(p.centre_of_mass.norm(), 0, 1e-12);
}

TEST(IoScene, MeshFilesGiveGeometryAndMass) {
  const Scene s = load_scene(source_path("scenes/examples/mesh_link.xml"));
  const Link& bar = link_named(s.robots[0], "bar");
  ASSERT_EQ(bar.shapes.size(), 2u);
  EXPECT_EQ(bar.shapes[0].kind, Shape::Kind::Mesh);
  EXPECT_EQ(fs::path(bar.shapes[0].mesh_file).lexically_normal(), fs::path(source_path("scenes/meshes/bar.stl")).lexically_normal());
  EXPECT_EQ(bar.shapes[0].mesh.triangles.size(), 12u);
  EXPECT_EQ(bar.shapes[0].mesh.vertices.size(), 8u);  // joined identical vertices
  EXPECT_EQ(bar.shapes[1].mesh.triangles.size(), 8u);
  // Steel bar 0.3 × 0.04 × 0.04 m (3.768 kg, centre x = 0.15 m) and wedge 0.5·0.06·0.04·0.03 m³
  // (0.2826 kg, centroid (0.02, 0, 0.04/3) in its file, placed at (0.3, 0, -0.02)).
  const double m_bar = 7850 * 0.3 * 0.04 * 0.04, m_wedge = 7850 * 0.5 * 0.06 * 0.04 * 0.03;
  const Eigen::Vector3d c = (m_bar * Eigen::Vector3d(0.15, 0, 0) + m_wedge * Eigen::Vector3d(0.32, 0, -0.02 + 0.04 / 3)) / (m_bar + m_wedge);
  // 1e-12: exact polyhedra, rounding only (vertices are mm values times 0.001).
  EXPECT_NEAR(bar.mass.mass, m_bar + m_wedge, 1e-12);
  EXPECT_NEAR((bar.mass.centre_of_mass - c).norm(), 0, 1e-12);
  // The obstacle uses the wedge at scale 2: its far corner x = 2·60 mm.
  double max_x = 0;
  for (const auto& v : s.obstacles[0].shapes[0].mesh.vertices) max_x = std::max(max_x, v.x());
  EXPECT_NEAR(max_x, 0.12, 1e-12);
}

TEST(IoScene, ColladaNodeTransformsAndUnitAreAppliedUpAxisIsNot) {
  TempDir dir("collada");
  // One triangle in a file in centimetres, Z up, under two nested translated nodes.
  std::ofstream(dir.file("tri.dae")) << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="tri"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 10 0 0 0 10 0</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="outer"><translate>100 0 0</translate><node id="inner"><translate>0 0 50</translate><instance_geometry url="#tri"/></node></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
  // The scene is in millimetres; a COLLADA file states its own unit, so scale 1 keeps it.
  const Scene s = parse_scene(R"(<scene><units length="mm"/><robot name="r"><link name="base"><mesh file="tri.dae"/></link></robot>
      <task name="t"><start t="0" q=""/><goal t="1" q=""/></task></scene>)",
                              dir.file("scene.xml"));
  const TriangleMesh& mesh = s.robots[0].links[0].shapes[0].mesh;
  ASSERT_EQ(mesh.vertices.size(), 3u);
  // float vertices in the file: 1e-6 m covers their single precision.
  EXPECT_NEAR((mesh.vertices[0] - Eigen::Vector3d(1, 0, 0.5)).norm(), 0, 1e-6);
  EXPECT_NEAR((mesh.vertices[1] - Eigen::Vector3d(1.1, 0, 0.5)).norm(), 0, 1e-6);
  EXPECT_NEAR((mesh.vertices[2] - Eigen::Vector3d(1, 0.1, 0.5)).norm(), 0, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Obstacles, self-collision, camera, parameters.

TEST(IoScene, KeyframeSigmaIsDerived) {
  const Scene s = load_scene(source_path("scenes/examples/keyframe_obstacle.xml"));
  // 1.2 m in 4 s each way; no rotation. 1e-12: rounding of the division.
  EXPECT_NEAR(s.obstacles[0].sigma.translational, 0.3, 1e-12);
  EXPECT_EQ(s.obstacles[0].sigma.rotational, 0);
  // Periodic: the pose at t = 10 s is that at 2 s, midway (y = 0).
  EXPECT_NEAR(s.obstacles[0].motion->pose(10).translation().y(), 0, 1e-12);
  EXPECT_NEAR(s.obstacles[0].motion->pose(13).translation().y(), s.obstacles[0].motion->pose(5).translation().y(), 1e-12);

  // Pieces of different speed: 0.5 m/s, then a turn of 0.5 rad/s, then 0.9 m/s.
  const Scene k = parse_scene(R"(<scene><robot name="r"><link name="b"/></robot>
      <obstacle name="o"><sphere radius="0.1"/><keyframes>
        <keyframe t="0" x="0"/><keyframe t="2" x="1"/><keyframe t="3" x="1" yaw="0.5"/><keyframe t="4" x="1.9" yaw="0.5"/>
      </keyframes></obstacle>
      <task name="t"><start t="0" q=""/><goal t="5" q=""/></task></scene>)",
                              "k.xml");
  EXPECT_NEAR(k.obstacles[0].sigma.translational, 0.9, 1e-12);
  EXPECT_NEAR(k.obstacles[0].sigma.rotational, 0.5, 1e-12);
  EXPECT_FALSE(k.obstacles[0].is_static());
}

// The fuzzer's coarse σ check (ReadOptions::max_sigma_samples) still refuses a formula that is
// faster than its σ, with the same message; a budget below one sample is a misuse. Fails if
// the option skips the check or is not validated.
TEST(IoScene, ACoarseSigmaCheckStillRefusesAFastFormula) {
  const std::string path = source_path("tests/bad_scenes/formula_exceeds_max_speed.xml");
  ReadOptions coarse;
  coarse.max_sigma_samples = 64;
  std::string full, fast;
  try {
    load_scene(path);
  } catch (const InputError& e) {
    full = e.what();
  }
  try {
    load_scene(path, coarse);
  } catch (const InputError& e) {
    fast = e.what();
  }
  EXPECT_NE(full.find("the formula moves faster, up to 0.3 m/s"), std::string::npos) << full;
  EXPECT_EQ(fast, full);
  coarse.max_sigma_samples = 0;
  EXPECT_THROW(load_scene(path, coarse), InputError);
}

TEST(IoScene, StaticObstaclesAndDefaults) {
  const Scene s = load_scene(source_path("scenes/examples/gripper.xml"));
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_TRUE(s.obstacles[0].is_static());
  EXPECT_EQ(s.obstacles[0].sigma.translational, 0);
  // 1e-15: -1.5 cm in metres.
  EXPECT_NEAR(s.obstacles[0].motion->pose(3).translation().z(), -0.015, 1e-15);
  // No <camera>: automatic framing; unset parameters keep Table 9.1's defaults.
  EXPECT_TRUE(s.camera.automatic);
  EXPECT_EQ(s.parameters.time_distance, PlannerParameters().time_distance);
  EXPECT_EQ(s.parameters.search, SearchStrategy::BottomUp);
  // A link without <collision_centre> has it at the joint origin (link frame origin).
  EXPECT_EQ(link_named(s.robots[0], "palm").collision_centre, Eigen::Vector3d::Zero());
}

TEST(IoScene, EveryPlannerParameterIsRead) {
  const Scene s = parse_scene(R"(<scene><units length="cm" angle="deg"/>
      <parameters trajectory_type="cubic_point_to_point" precision="2" collision_factor="3" collision_exponent="2"
        torque_factor="0.5" torque_exponent="1.5" epsilon="0.01" zero="0.2" step_size_revolute="5"
        step_size_prismatic="4" step_size_time="0.3" time_distance="0.05" search="top_down" random_start="true"
        max_random="7" random_set="9" time_limit="60" seed="18446744073709551615"/>
      <robot name="r"><link name="b"/></robot><task name="t"><start t="0" q=""/><goal t="1" q=""/></task></scene>)",
                              "p.xml");
  const PlannerParameters& p = s.parameters;
  EXPECT_EQ(p.trajectory_type, TrajectoryType::CubicPointToPoint);
  EXPECT_NEAR(p.precision, 0.02, 1e-15);  // cm → m; 1e-15 rounding
  EXPECT_EQ(p.collision_factor, 3);
  EXPECT_EQ(p.collision_exponent, 2);
  EXPECT_EQ(p.torque_factor, 0.5);
  EXPECT_EQ(p.torque_exponent, 1.5);
  EXPECT_EQ(p.epsilon, 0.01);
  EXPECT_EQ(p.zero, 0.2);
  EXPECT_NEAR(p.step_size_revolute, 5 * kPi / 180, 1e-15);
  EXPECT_NEAR(p.step_size_prismatic, 0.04, 1e-15);
  EXPECT_EQ(p.step_size_time, 0.3);
  EXPECT_EQ(p.time_distance, 0.05);
  EXPECT_EQ(p.search, SearchStrategy::TopDown);
  EXPECT_TRUE(p.random_start);
  EXPECT_EQ(p.max_random, 7);
  EXPECT_EQ(p.random_set, 9);
  EXPECT_EQ(p.time_limit, 60);
  EXPECT_EQ(p.seed, 18446744073709551615ull);
}

TEST(IoScene, SelfCollisionExclusions) {
  const Scene g = load_scene(source_path("scenes/examples/gripper.xml"));
  const RobotModel& r = g.robots[0];
  auto index = [&](const std::string& n) { return static_cast<int>(&link_named(r, n) - &r.links[0]); };
  auto pair = [&](const std::string& a, const std::string& b) {
    return std::make_pair(std::min(index(a), index(b)), std::max(index(a), index(b)));
  };
  const std::set<std::pair<int, int>> excluded(r.self_collision_excluded.begin(), r.self_collision_excluded.end());
  const std::set<std::pair<int, int>> expected = {pair("base", "palm"), pair("palm", "left_finger"), pair("palm", "right_finger"),
                                                  pair("left_finger", "right_finger")};
  EXPECT_EQ(excluded, expected);
  EXPECT_EQ(r.self_collision_excluded.size(), expected.size());  // no duplicates

  const std::string text = R"(<scene><robot name="r"><link name="a"/><link name="b"/><link name="c"/>
      <joint name="j" type="revolute" parent="a" child="b"><limit lower="-1" upper="1" effort="1"/></joint>
      <joint name="k" type="revolute" parent="b" child="c"><limit lower="-1" upper="1" effort="1"/></joint>
      <self_collision exclude_adjacent="false"><exclude link1="c" link2="b"/></self_collision></robot>
      <task name="t"><start t="0" q="0 0"/><goal t="1" q="0 0"/></task></scene>)";
  const Scene s = parse_scene(text, "sc.xml");
  EXPECT_EQ(s.robots[0].self_collision_excluded, (std::vector<std::pair<int, int>>{{1, 2}}));
}

TEST(IoScene, LoadReportsAMissingFile) {
  try {
    load_scene("/nonexistent/scene.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.xml: cannot open the scene file");
  }
  try {
    load_scene(source_path("scenes"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "is a folder, not a scene file");
  }
}

TEST(IoScene, InlineErrorsNameTheProblem) {
  // A few rules the bad-scene files do not show, checked by message.
  EXPECT_EQ(parse_error("<scene/><scene/>"), "malformed XML: a second top-level element <scene>");
  EXPECT_EQ(parse_error("<robot/>"), "the top-level element is <robot>, a scene file starts with <scene>");
  EXPECT_EQ(parse_error("<scene>text</scene>"), "unexpected text 'text' in <scene>");
  EXPECT_EQ(parse_error("<scene><robot name='r'><link name='a'/></robot><task name='t'><start t='0' q=''/><goal t='1' q=''/>"
                        "</task><robot name='s'><link name='b'/></robot></scene>"),
            "<robot> must come before <task> in <scene>");
  EXPECT_EQ(parse_error("<scene><robot name='r'><link name='a'/></robot><robot name='r'><link name='b'/></robot>"
                        "<task name='t' robot='r'><start t='0' q=''/><goal t='1' q=''/></task></scene>"),
            "<robot> attribute name=\"r\": the scene already has a robot of that name (line 1)");
  EXPECT_EQ(parse_error("<scene><robot name='r'><link name='a'/></robot><robot name='s'><link name='b'/></robot>"
                        "<task name='t'><start t='0' q=''/><goal t='1' q=''/></task></scene>"),
            "<task> needs attribute 'robot' when the scene has several robots");
  EXPECT_EQ(parse_error("<scene><robot name='my arm'><link name='a'/></robot><task name='t'><start t='0' q=''/><goal t='1' q=''/></task></scene>"),
            "<robot> attribute name=\"my arm\": a name starts with a letter or '_' and continues with letters, digits, '_', '.' or '-'");
}

// ---------------------------------------------------------------------------------------------
// Bad scenes: one file per case, each with the exact message it must give.

class IoBadScene : public ::testing::TestWithParam<std::string> {};

TEST_P(IoBadScene, GivesItsMessage) {
  const std::string dir = source_path("tests/bad_scenes");
  const std::string scene = dir + "/" + GetParam() + ".xml";
  std::string expected = read_text(dir + "/" + GetParam() + ".msg");
  while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r')) expected.pop_back();
  ASSERT_FALSE(expected.empty()) << "missing " << GetParam() << ".msg";
  try {
    load_scene(scene);
    FAIL() << GetParam() << " loaded without error";
  } catch (const InputError& e) {
    // Messages name files by the path they were given; drop the folder to compare.
    std::string what = e.what();
    for (std::size_t at; (at = what.find(dir + "/")) != std::string::npos;) what.erase(at, dir.size() + 1);
    EXPECT_EQ(what, expected);
    EXPECT_EQ(e.file(), scene);
  }
}

const std::vector<std::string> kBadScenes = {
    "density_with_mass", "duplicate_link_name", "element_out_of_order", "empty_file", "empty_mesh_file",
    "follows_unknown_joint", "formula_does_not_parse", "formula_exceeds_max_rotation", "formula_exceeds_max_speed",
    "formula_unknown_name", "goal_outside_dependent_limits", "goal_time_not_after_start", "inertia_not_positive_definite",
    "inertia_triangle_inequality", "keyframes_not_increasing", "lower_limit_above_upper", "malformed_xml",
    "mesh_without_triangles", "missing_attribute", "missing_mesh_file", "missing_task", "negative_mass",
    "negative_torque_limit", "non_finite_in_list", "non_finite_number", "periodic_keyframes_jump", "start_outside_limits",
    "task_unknown_robot", "topology_base_as_child", "topology_cycle", "topology_two_parents", "topology_unconnected_link",
    "topology_unknown_parent", "unknown_attribute", "unknown_element", "unknown_unit", "unreadable_mesh_file",
    "wrong_configuration_size", "wrong_enumeration", "wrong_value_type", "wrong_vector_length",
    "exclude_obstacle_unknown_link", "exclude_obstacle_unknown_obstacle", "stream_copy_name_taken",
    // Limits (issue 20): inputs implying absurd work or memory, and short messages.
    "limit_box_too_large", "limit_coordinate_too_far", "limit_formula_period", "limit_goal_time",
    "limit_precision_below_extent", "limit_precision_too_small", "limit_random_set", "limit_scene_triangles", "limit_segments",
    "limit_time_distance", "long_configuration_echo", "utf16_scene",
    // Goal windows, vias and moving goals (issue 17).
    "goal_window_empty", "via_outside_task_time", "goal_formula_too_fast", "moving_goal_with_velocity",
    "via_velocity_above_limit",
    // Issue 16: velocities at the ends of a task.
    "start_velocity_above_bound", "start_speed_above_planar_bound", "planar_base_negative_speed",
    "planar_base_heading_as_y", "planar_base_above_joint_limit",
    // Issue 16: differential drives.
    "differential_drive_without_wheels", "differential_drive_negative_wheel_speed", "differential_drive_zero_separation",
    "differential_drive_without_heading", "wheels_on_holonomic_base", "planar_base_unknown_drive"};

INSTANTIATE_TEST_SUITE_P(Files, IoBadScene, ::testing::ValuesIn(kBadScenes),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(IoBadSceneFiles, EveryFileIsACase) {
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(source_path("tests/bad_scenes")))
    if (e.path().extension() == ".xml") files.insert(e.path().stem().string());
  EXPECT_EQ(files, std::set<std::string>(kBadScenes.begin(), kBadScenes.end()));
}

// ---------------------------------------------------------------------------------------------
// Numbers.

TEST(IoNumbers, GrammarOfTheSchemaNumberType) {
  using io_detail::NumberStatus;
  double v = 0;
  for (const char* ok : {"1", "-2.5", "+3", ".5", "5.", "1e3", "1E-3", " 7 ", "0"}) EXPECT_EQ(io_detail::parse_number(ok, v), NumberStatus::Ok) << ok;
  for (const char* bad : {"", "abc", "1e", "0x10", "1,5", "--1", "1 2", "e5", "."})
    EXPECT_EQ(io_detail::parse_number(bad, v), NumberStatus::NotANumber) << bad;
  for (const char* inf : {"inf", "-INF", "NaN", "infinity", "1e999"}) EXPECT_EQ(io_detail::parse_number(inf, v), NumberStatus::NotFinite) << inf;
  ASSERT_EQ(io_detail::parse_number("1e-999", v), NumberStatus::Ok);
  EXPECT_EQ(v, 0);
  ASSERT_EQ(io_detail::parse_number("+0.1", v), NumberStatus::Ok);
  EXPECT_EQ(v, 0.1);
  EXPECT_EQ(io_detail::format_exact(0.1), "0.1");
  EXPECT_EQ(io_detail::format_short(1.0 / 3), "0.333333");
}

// ---------------------------------------------------------------------------------------------
// CSV files.

/// A trajectory with seeded random values over many magnitudes, with and without effort.
SampledTrajectory random_trajectory(const RobotModel& r, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-12, 6);
  auto value = [&] { return unit(rng) * std::pow(10.0, exponent(rng)); };
  SampledTrajectory tr;
  double t = unit(rng);
  for (int i = 0; i < n; ++i) {
    t += 1e-3 + std::abs(value());
    tr.t.push_back(t);
    TrajectoryState s{Eigen::VectorXd(r.num_dofs()), Eigen::VectorXd(r.num_dofs()), Eigen::VectorXd(r.num_dofs())};
    for (int d = 0; d < r.num_dofs(); ++d) s.q[d] = value(), s.qd[d] = value(), s.qdd[d] = value();
    tr.states.push_back(s);
    Eigen::VectorXd effort(i % 3 == 2 ? 0 : r.num_joints());
    for (int j = 0; j < effort.size(); ++j) effort[j] = value();
    tr.effort.push_back(effort);
  }
  return tr;
}

TEST(IoCsv, TrajectoryHeaderNamesJointsPerBlock) {
  const RobotModel r = load_scene(source_path("scenes/examples/gripper.xml")).robots[0];
  std::ostringstream out;
  write_trajectory_csv(out, r, SampledTrajectory{});
  EXPECT_EQ(out.str(),
            "t,wrist.position,left_jaw.position,right_jaw.position,wrist.velocity,left_jaw.velocity,right_jaw.velocity,"
            "wrist.acceleration,left_jaw.acceleration,right_jaw.acceleration,wrist.effort,left_jaw.effort,right_jaw.effort\n");
}

TEST(IoCsv, TrajectoryRowsHoldJointValues) {
  const RobotModel r = load_scene(source_path("scenes/examples/gripper.xml")).robots[0];
  SampledTrajectory tr;
  tr.t = {0.5};
  tr.states.push_back({Eigen::Vector2d(0.25, 0.03), Eigen::Vector2d(1, 0.01), Eigen::Vector2d(-2, 0.5)});
  tr.effort.push_back(Eigen::Vector3d(1.5, -20, 20));
  std::ostringstream out;
  write_trajectory_csv(out, r, tr);
  const std::string row = out.str().substr(out.str().find('\n') + 1);
  // The right jaw follows the left with f(x) = -x.
  EXPECT_EQ(row, "0.5,0.25,0.03,-0.03,1,0.01,-0.01,-2,0.5,-0.5,1.5,-20,20\n");
}

TEST(IoCsv, TrajectoryRoundTripsExactly) {
  TempDir dir("traj");
  for (const char* scene : {"scenes/examples/gripper.xml", "scenes/examples/two_robots.xml", "scenes/demo.xml"}) {
    SCOPED_TRACE(scene);
    const RobotModel r = load_scene(source_path(scene)).robots[0];
    const SampledTrajectory tr = random_trajectory(r, 200, 12345);
    const std::string path = dir.file("t.csv");
    write_file_atomically(path, [&](std::ostream& out) { write_trajectory_csv(out, r, tr); });
    const SampledTrajectory back = read_trajectory_csv(path, r);
    ASSERT_EQ(back.t.size(), tr.t.size());
    // Shortest round-trip printing and primary joints with f(x) = x: bit-exact.
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
      EXPECT_EQ(back.t[i], tr.t[i]);
      EXPECT_EQ(back.states[i].q, tr.states[i].q);
      EXPECT_EQ(back.states[i].qd, tr.states[i].qd);
      EXPECT_EQ(back.states[i].qdd, tr.states[i].qdd);
      EXPECT_EQ(back.effort[i].size(), tr.effort[i].size());
      if (back.effort[i].size() == tr.effort[i].size()) {
        EXPECT_EQ(back.effort[i], tr.effort[i]);
      }
    }
  }
}

TEST(IoCsv, TrajectoryRoundTripWithOffsetPrimaryJoint) {
  // The sample gripper's primary finger has f(x) = x + 0.01: q = θ - b is recovered to within
  // the rounding of θ = q + b, i.e. an ulp of max(|q|, |b|) (2e-16 · 0.01 here and below).
  const RobotModel r = sample::branched_gripper_robot();
  TempDir dir("offset");
  SampledTrajectory tr = random_trajectory(r, 50, 7);
  for (auto& s : tr.states) s.q[3] = 0.01 * std::tanh(s.q[3]);  // within the finger's range of magnitudes
  const std::string path = dir.file("t.csv");
  write_file_atomically(path, [&](std::ostream& out) { write_trajectory_csv(out, r, tr); });
  const SampledTrajectory back = read_trajectory_csv(path, r);
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    EXPECT_NEAR(back.states[i].q[3], tr.states[i].q[3], 1e-17);
    EXPECT_EQ(back.states[i].qd, tr.states[i].qd);  // a = ±1: velocities exact
  }
}

/// Writes `text` to a file and returns read_trajectory_csv's message ("" if it reads).
std::string csv_error(const TempDir& dir, const RobotModel& r, const std::string& text, bool basepoints = false) {
  const std::string path = dir.file("bad.csv");
  std::ofstream(path, std::ios::binary) << text;
  try {
    if (basepoints)
      read_basepoints_csv(path, r);
    else
      read_trajectory_csv(path, r);
  } catch (const InputError& e) {
    std::string what = e.what();
    what.erase(0, path.size() + 1);
    return what;
  }
  return "";
}

/// The trajectory CSV header of the demo scene's robot (two joints), with its newline.
std::string demo_csv_header() {
  return "t,shoulder.position,elbow.position,shoulder.velocity,elbow.velocity,shoulder.acceleration,elbow.acceleration,"
         "shoulder.effort,elbow.effort\n";
}

TEST(IoCsv, BadTrajectoryFilesNameLineAndProblem) {
  const RobotModel r = load_scene(source_path("scenes/demo.xml")).robots[0];
  TempDir dir("badcsv");
  const std::string header = demo_csv_header();
  EXPECT_EQ(csv_error(dir, r, header + "0,1,2,3,4,5,6,7,8\n1,1,2,3,4,5,6,,\n"), "");
  EXPECT_EQ(csv_error(dir, r, ""), "1: the file is empty; expected the header " + header.substr(0, header.size() - 1));
  EXPECT_EQ(csv_error(dir, r, header), "1: the file has a header but no samples");
  EXPECT_EQ(csv_error(dir, r, "t,shoulder.position,wrist.position\n"), "1: header column 3 is 'wrist.position', expected 'elbow.position'");
  EXPECT_EQ(csv_error(dir, r, "t,shoulder.position\n"), "1: the header ends after 2 columns; column 3 should be 'elbow.position'");
  EXPECT_EQ(csv_error(dir, r, header.substr(0, header.size() - 1) + ",extra\n"),
            "1: the header has 10 columns, expected 9 (extra column 'extra')");
  EXPECT_EQ(csv_error(dir, r, header + "0,1,2,3,4,5,6,7,8\n1,1,2,3,4,5,6,7\n"), "3: the row has 8 cells, the header 9");
  EXPECT_EQ(csv_error(dir, r, header + "0,1,2,3,4,5,6,7,8\n1,1,inf,3,4,5,6,7,8\n"), "3: column 'elbow.position': 'inf' is not a finite number");
  EXPECT_EQ(csv_error(dir, r, header + "0,1,2,3,x,5,6,7,8\n"), "2: column 'elbow.velocity': 'x' is not a number");
  EXPECT_EQ(csv_error(dir, r, header + "1,1,2,3,4,5,6,7,8\n1,1,2,3,4,5,6,7,8\n"), "3: t = 1 s is not after the previous row's t = 1 s");
  EXPECT_EQ(csv_error(dir, r, header + "0,1,2,3,4,5,6,7,\n"), "2: the effort columns must be all filled or all empty");
  EXPECT_EQ(csv_error(dir, r, header + "0,1,,3,4,5,6,7,8\n"), "2: column 'elbow.position' is empty");

  // A dependent joint's column must agree with its dimension.
  const RobotModel g = load_scene(source_path("scenes/examples/gripper.xml")).robots[0];
  const std::string gh =
      "t,wrist.position,left_jaw.position,right_jaw.position,wrist.velocity,left_jaw.velocity,right_jaw.velocity,"
      "wrist.acceleration,left_jaw.acceleration,right_jaw.acceleration,wrist.effort,left_jaw.effort,right_jaw.effort\n";
  EXPECT_EQ(csv_error(dir, g, gh + "0,0,0.02,-0.03,0,0,0,0,0,0,,,\n"),
            "2: column 'right_jaw.position' is -0.03 but joint 'right_jaw' follows joint 'left_jaw' and should be -0.02");
}

TEST(IoCsv, BasePointsRoundTripAndChecks) {
  const RobotModel r = load_scene(source_path("scenes/examples/gripper.xml")).robots[0];
  TempDir dir("bp");
  BasePointTrajectory bp;
  bp.points = {{Eigen::Vector2d(0, 0.01), 0}, {Eigen::Vector2d(0.7, 0.03), 2.5}, {Eigen::Vector2d(kPi / 2, 0.05), 5}};
  std::ostringstream text;
  write_basepoints_csv(text, r, bp);
  EXPECT_EQ(text.str().substr(0, text.str().find('\n')), "t,wrist,left_jaw");
  const std::string path = dir.file("bp.csv");
  write_file_atomically(path, [&](std::ostream& out) { write_basepoints_csv(out, r, bp); });
  const BasePointTrajectory back = read_basepoints_csv(path, r);
  ASSERT_EQ(back.points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.points[i].t, bp.points[i].t);
    EXPECT_EQ(back.points[i].q, bp.points[i].q);
  }
  EXPECT_EQ(csv_error(dir, r, "t,wrist,left_jaw\n0,0,0\n", true),
            "2: a base-point trajectory needs at least two rows (start and goal), found 1");
  EXPECT_EQ(csv_error(dir, r, "t,wrist,left_jaw\n0,0,0\n2,0,0\n1,0,0\n", true), "4: t = 1 s is not after the previous row's t = 2 s");
  EXPECT_EQ(csv_error(dir, r, "t,wrist,right_jaw\n", true), "1: header column 3 is 'right_jaw', expected 'left_jaw'");
}

TEST(IoCsv, AtomicWriteLeavesNothingBehindOnFailure) {
  TempDir dir("atomic");
  const std::string path = dir.file("out.csv");
  // Failure before anything existed: no file, no temporary.
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "t,half a header";
                                       throw InputError("writer failed");
                                     }),
               InputError);
  EXPECT_TRUE(dir.entries().empty());
  // Success, then a failing rewrite: the old complete file stays.
  write_file_atomically(path, [](std::ostream& out) { out << "complete\n"; });
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "partial";
                                       throw std::runtime_error("boom");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_text(path), "complete\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.csv"});
  // A folder that does not exist: an InputError naming the path.
  try {
    write_file_atomically(dir.file("no/such/folder.csv"), [](std::ostream& out) { out << "x"; });
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "cannot create a temporary file next to it");
  }
}


// ---------------------------------------------------------------------------------------------
// Repeating motion (issue 19 item 6): the formula functions, streams of parts, and link–obstacle
// exclusions.

/// One moving obstacle whose x is `x`, in a scene with a 1-dof slider, over tasks [0, 10] s.
std::string formula_scene(const std::string& x, const std::string& speed, const std::string& extra = "") {
  return "<scene><robot name='r'><link name='base'><box size='0.1 0.1 0.1'/></link></robot>"
         "<obstacle name='part'><box size='0.1 0.1 0.1'/><formula x='" + x + "' y='5'><max_speed translational='" +
         speed + "' rotational='0'/></formula>" + extra + "</obstacle>"
         "<task name='t'><start t='0' q=''/><goal t='10' q=''/></task></scene>";
}

double x_at(const Obstacle& o, double t) { return o.motion->pose(t).translation().x(); }

TEST(IoFormulaFunctions, ModIsFlooredAndTheOthersAsDocumented) {
  // Fails if mod is C's fmod (negative results for negative x) or a function is missing.
  auto value = [](const std::string& f, double t) {
    mu::Parser parser;
    parser.DefineVar("t", &t);
    define_formula_functions(parser);
    parser.SetExpr(f);
    return parser.Eval();
  };
  EXPECT_DOUBLE_EQ(value("mod(t, 3)", 7), 1);
  EXPECT_DOUBLE_EQ(value("mod(t - 8, 3)", 7), 2);   // mod(-1, 3) = 2, in [0, 3)
  EXPECT_DOUBLE_EQ(value("mod(t - 13, 3)", 7), 0);  // mod(-6, 3) = 0
  EXPECT_DOUBLE_EQ(value("mod(t, -3)", 7), -2);     // in (-3, 0] for a negative divisor
  EXPECT_DOUBLE_EQ(value("mod(t*0.5, 0.4)", 7), 0.3);
  EXPECT_DOUBLE_EQ(value("floor(t - 7.5)", 7), -1);
  EXPECT_DOUBLE_EQ(value("ceil(t - 7.5)", 7), 0);
  EXPECT_DOUBLE_EQ(value("clamp(t, 2, 5)", 7), 5);
  EXPECT_DOUBLE_EQ(value("clamp(t, 2, 5)", 1), 2);
  EXPECT_DOUBLE_EQ(value("clamp(t, 2, 5)", 3), 3);
  EXPECT_DOUBLE_EQ(value("step(t - 7)", 7), 1);
  EXPECT_DOUBLE_EQ(value("step(t - 7.01)", 7), 0);
  // In a scene: a continuous formula moves as written; a wrapping one jumps, and the σ check
  // refuses it (no speed bound holds across a jump).
  const Scene s = parse_scene(formula_scene("clamp(t, 2, 5) + step(t - 7)*(t - 7)", "1"), "f.xml");
  EXPECT_DOUBLE_EQ(x_at(s.obstacles[0], 1), 2);
  EXPECT_DOUBLE_EQ(x_at(s.obstacles[0], 8), 6);
  EXPECT_NE(parse_error(formula_scene("mod(t, 3)", "1")).find("the formula moves faster"), std::string::npos);
}

TEST(IoStream, ExpandsIntoDelayedCopies) {
  // Fails if the copies are missing, misnamed, or not the template delayed by k·interval.
  const Scene s = parse_scene(formula_scene("clamp(-1 + 0.5*t, -3, 3)", "0.5", "<stream count='4' interval='2'/>"), "s.xml");
  ASSERT_EQ(s.obstacles.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const Obstacle& o = s.obstacles[static_cast<size_t>(k)];
    EXPECT_EQ(o.name, "part." + std::to_string(k));
    EXPECT_EQ(o.sigma.translational, 0.5);
    EXPECT_FALSE(o.is_static());
    for (double t : {0.0, 1.5, 4.0, 9.0})
      EXPECT_DOUBLE_EQ(x_at(o, t), std::clamp(-1 + 0.5 * (t - 2 * k), -3.0, 3.0)) << o.name << " t = " << t;
    EXPECT_DOUBLE_EQ(o.motion->pose(3).translation().y(), 5);
  }
  // σ is checked where the last copy reads the template: 6 s before the tasks' start, where
  // this formula moves at 2 m/s (before t = 0) although it is at rest over [0, 10] s.
  EXPECT_NE(parse_error(formula_scene("step(-t)*2*t", "1.5", "<stream count='4' interval='2'/>")).find("moves faster, up to 2"),
            std::string::npos);
  EXPECT_EQ(parse_error(formula_scene("step(-t)*2*t", "1.5")), "");
  EXPECT_EQ(parse_error(formula_scene("0", "0", "<stream count='2' interval='1'/>")),
            "a <stream> repeats a moving obstacle: obstacle 'part' does not move, so its copies would all stand in one place");
}

TEST(IoExclusions, ExcludeObstacleNamesAnObstacleOrEveryCopyOfAStream) {
  // Fails if the names are not resolved to (link, obstacle index) pairs, or a stream's copies
  // are not all excluded.
  const std::string xml =
      "<scene><robot name='r'><link name='base'><box size='0.1 0.1 0.1'/></link>"
      "<exclude_obstacle link='base' obstacle='table'/><exclude_obstacle link='base' obstacle='part'/>"
      "<exclude_obstacle link='base' obstacle='part.1'/></robot>"
      "<obstacle name='table'><box size='1 1 0.1'/></obstacle>"
      "<obstacle name='part'><box size='0.1 0.1 0.1'/><formula x='t'><max_speed translational='1' rotational='0'/>"
      "</formula><stream count='2' interval='1'/></obstacle>"
      "<obstacle name='wall'><box size='1 1 0.1'/></obstacle>"
      "<task name='t'><start t='0' q=''/><goal t='1' q=''/></task></scene>";
  const Scene s = parse_scene(xml, "x.xml");
  EXPECT_EQ(s.robots[0].obstacle_collision_excluded, (std::vector<std::pair<int, int>>{{0, 0}, {0, 1}, {0, 2}}));
  const CollisionWorld w = make_collision_world(s, 0);
  EXPECT_EQ(w.links[0].tested_obstacles, std::vector<int>{3});
}

// ---------------------------------------------------------------------------------------------
// Limits (issue 20): every input is read in bounded time and memory.

/// A chain of `n` links (n - 1 revolute joints) as scene XML.
std::string chain_scene(int n, bool with_configurations = false) {
  std::string xml = "<scene><robot name='chain'>";
  for (int l = 0; l < n; ++l) xml += "<link name='l" + std::to_string(l) + "'/>";
  for (int j = 1; j < n; ++j)
    xml += "<joint name='j" + std::to_string(j) + "' type='revolute' parent='l" + std::to_string(j - 1) + "' child='l" +
           std::to_string(j) + "'><origin xyz='0 0 0.001'/><limit lower='-1' upper='1' effort='1'/></joint>";
  std::string q;
  for (int j = 1; j < n && with_configurations; ++j) q += "0 ";
  if (!with_configurations) q = std::string(2 * (n - 1), ' ');
  xml += "</robot><task name='t'><start t='0' q='" + q + "'/><goal t='1' q='" + (with_configurations ? q : "") + "'/></task></scene>";
  return xml;
}

TEST(IoLimits, TenThousandLinkChainIsReadInSeconds) {
  // The topology was a cubic transitive closure (a 2000-link chain took 17.6 s); with it
  // this test would time out. The task's q has the wrong size on purpose: the error comes
  // after the robot (and its topology) is complete.
  // CPU seconds (std::clock), not wall time: a loaded machine must not fail a scaling guard.
  const std::clock_t begin = std::clock();
  const std::string message = parse_error(chain_scene(limits::kLinksPerRobot));
  const double seconds = static_cast<double>(std::clock() - begin) / CLOCKS_PER_SEC;
  EXPECT_NE(message.find("robot 'chain' has 9999 configuration dimensions, found 0 values"), std::string::npos) << message;
  EXPECT_LT(seconds, 10.0);
}

TEST(IoLimits, ChainTopologyIsThePathToTheBase) {
  // previous[i][j] iff joint j is below joint i on the way to the base: in a chain j < i.
  const Scene s = parse_scene(chain_scene(40, true), "chain.xml");
  const Topology& T = s.robots[0].topology;
  for (int i = 0; i < 39; ++i)
    for (int j = 0; j < 39; ++j) {
      EXPECT_EQ(T.previous[i][j], j < i) << i << " " << j;
      EXPECT_EQ(T.next[j][i], j < i) << i << " " << j;
      EXPECT_EQ(T.dof_previous[i][j], j < i) << i << " " << j;
    }
}

TEST(IoLimits, HundredThousandLinksAreRefusedWithTheLimit) {
  // Fails if the link count is not checked before the links are read.
  try {
    parse_scene(chain_scene(100000), "star.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "<link> beyond the limit of 10000 links per robot");
    EXPECT_EQ(e.line(), 1);
  }
}

/// What load_scene says about `path` and how long it took [s].
std::pair<std::string, double> load_error(const std::string& path) {
  const auto begin = std::chrono::steady_clock::now();
  std::string what;
  try {
    load_scene(path);
  } catch (const InputError& e) {
    what = e.message();
  }
  return {what, std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count()};
}

TEST(IoLimits, FifoAndDeviceAreRefusedAtOnce) {
  // A FIFO blocked forever and /dev/zero grew to 3.1 GB when they were opened and read.
  TempDir dir("fifo");
  const std::string fifo = dir.file("scene.xml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto [fifo_message, fifo_seconds] = load_error(fifo);
  EXPECT_EQ(fifo_message, "is a FIFO, not a regular file; tvplan reads scene files only from regular files");
  EXPECT_LT(fifo_seconds, 1.0);
  const auto [zero_message, zero_seconds] = load_error("/dev/zero");
  EXPECT_EQ(zero_message, "is a character device, not a regular file; tvplan reads scene files only from regular files");
  EXPECT_LT(zero_seconds, 1.0);
  const RobotModel r = load_scene(source_path("scenes/demo.xml")).robots[0];
  try {
    read_trajectory_csv("/dev/zero", r);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: is a character device, not a regular file; tvplan reads CSV files only from regular files");
  }
}

TEST(IoLimits, FilesOverTheSizeLimitAreRefused) {
  // A sparse file: its size, not its bytes, is what is refused (fails if the reader reads first).
  TempDir dir("big");
  const std::string big = dir.file("big.xml");
  std::ofstream(big).put('<');
  fs::resize_file(big, limits::kSceneFileBytes + 1);
  EXPECT_EQ(load_error(big).first, "is 65 MiB, over the limit of 64 MiB for a scene file");
  fs::resize_file(big, limits::kCsvFileBytes + 1);
  const RobotModel r = load_scene(source_path("scenes/demo.xml")).robots[0];
  try {
    read_trajectory_csv(big, r);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "is 257 MiB, over the limit of 256 MiB for a CSV file");
  }
}

TEST(IoLimits, XmlErrorsAreWords) {
  // tinyxml2's codes (XML_ERROR_PARSING_TEXT …) must not reach the user.
  const std::string utf16("\xFF\xFE<\0s\0", 6);
  EXPECT_EQ(parse_error(utf16), "UTF-16 is not supported; save the file as UTF-8");
  EXPECT_EQ(parse_error(std::string("\xFE\xFF\0<", 4)), "UTF-16 is not supported; save the file as UTF-8");
  for (const char* xml : {"<scene>a < b</scene>", "<scene><![CDATA[x</scene>", "<?xml version='1.0'<scene/>", "<!DOCTYPE"}) {
    const std::string message = parse_error(xml);
    EXPECT_EQ(message.rfind("malformed XML: ", 0), 0u) << message;
    EXPECT_EQ(message.find("XML_"), std::string::npos) << message;
  }
  // A UTF-8 byte-order mark is fine.
  EXPECT_EQ(parse_error("\xEF\xBB\xBF<robot/>"), "the top-level element is <robot>, a scene file starts with <scene>");
}

TEST(IoLimits, LongValuesAreEchoedCut) {
  // A 10^7-value q was echoed as a 20 MB line; fails if the value is echoed whole.
  const std::string q = "1 1 " + std::string(200000, '1');
  std::string xml = chain_scene(3);
  const std::string start_q = "q='    '";
  xml.replace(xml.find(start_q), start_q.size(), "q='" + q + "'");
  const std::string message = parse_error(xml);
  EXPECT_LT(message.size(), 300u) << message;
  EXPECT_NE(message.find(" … "), std::string::npos) << message;
  EXPECT_NE(message.find("(3 values)"), std::string::npos) << message;
  EXPECT_EQ(io_detail::echo("short"), "short");
  // Names of unknown elements and attributes are echoed cut as well.
  EXPECT_LT(parse_error("<scene><" + std::string(100000, 'x') + "/></scene>").size(), 300u);
  EXPECT_LT(parse_error("<scene " + std::string(100000, 'x') + "='1'/>").size(), 300u);
}

TEST(IoLimits, CsvValuesTimesAndBom) {
  const RobotModel r = load_scene(source_path("scenes/demo.xml")).robots[0];
  TempDir dir("csvlimits");
  const std::string header = demo_csv_header();
  const std::string row0 = "0,1,2,3,4,5,6,7,8\n";
  // A UTF-8 byte-order mark before the header is accepted (it gave "'﻿t', expected 't'").
  EXPECT_EQ(csv_error(dir, r, "\xEF\xBB\xBF" + header + row0 + "1,1,2,3,4,5,6,,\n"), "");
  EXPECT_EQ(csv_error(dir, r, std::string("\xFF\xFEt\0", 4)), "1: UTF-16 is not supported; save the file as UTF-8");
  EXPECT_EQ(csv_error(dir, r, header + row0 + "1,1,2,1e308,4,5,6,7,8\n"),
            "3: column 'shoulder.velocity': 1e+308 is beyond the limit of 1e+12 for any value");
  EXPECT_EQ(csv_error(dir, r, header + row0 + "1,1,2,3,4,5,6,nan,8\n"), "3: column 'shoulder.effort': 'nan' is not a finite number");
  EXPECT_EQ(csv_error(dir, r, header + row0 + "-1,1,2,3,4,5,6,7,8\n"), "3: t = -1 s is not after the previous row's t = 0 s");
  EXPECT_EQ(csv_error(dir, r, header + row0 + "1e-12,1,2,3,4,5,6,7,8\n"),
            "3: t = 1e-12 s is less than 1e-09 s after the previous row's t = 0 s");
  EXPECT_EQ(csv_error(dir, r, header + row0), "2: a trajectory needs at least two samples, the file has one");
  EXPECT_EQ(csv_error(dir, r, header + "0," + std::string(100000, '7') + "x,2,3,4,5,6,7,8\n").size() < 200, true);
}

}  // namespace
}  // namespace tvplan
