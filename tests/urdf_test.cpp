// Robots from URDF (issue 18): the mapping of urdf_reader.h on a robot written to exercise it
// (tests/urdf/mapping.urdf) and on real robots nobody here wrote (Debian's dart-doc, installed by
// tools/setup), checked against KDL's own URDF parser (kdl_parser) for forward kinematics and
// inverse dynamics; mesh units; every broken file with its one message; the scene's additions;
// the JointTrajectory JSON written and read back.
//
// Which dart-doc files and why (/usr/share/doc/dart/data/):
//   urdf/KR5/KR5 sixx R650.urdf  KUKA KR5: axes along y and x (folded into origins), STL meshes
//                                relative to the file, a fixed world joint, efforts "0" (unknown)
//   urdf/wam/wam.urdf            Barrett WAM, 7 joints: package:// meshes, COLLADA visuals
//   urdf/drchubo/drchubo.urdf    DRC-Hubo: a tree of 51 revolute joints (two arms, legs, hands)
//   sdf/atlas/atlas_v3_no_head.urdf  Atlas v3: a tree of 27 revolute and 6 fixed joints; its package
//                                folder layout (meshes_v3/) is made with a link in a temporary folder
//                                and found through ROS_PACKAGE_PATH's folders
//   urdf/test/joint_properties.urdf, issue838.urdf  continuous and fixed joints, visual-only links
//   urdf/test/invalid.urdf, invalid_mesh.urdf, missing_mesh.urdf, missing_package.urdf, and
//   testWorld.urdf (a <world>, not a robot), and sdf/atlas/atlas_v3.urdf (its neck joint names a
//   link "head" the file does not have; DART's own parser tolerates that, urdfdom does not): the
//   broken ones, each with its message.
// Not used: KR5/ground.urdf and atlas/ground.urdf (one static box, no joint: nothing to compare).
#include <gtest/gtest.h>
#include <kdl/frames.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sys/wait.h>
#include <sstream>

#include "dynamics/dynamics.h"
#include "io/io.h"
#include "io/joint_trajectory.h"
#include "io/mesh_file.h"
#include "io/urdf_reader.h"
#include "kinematics/kinematics.h"
#include "model/build.h"
#include "test_files.h"

namespace tvplan {
namespace {

namespace fs = std::filesystem;

const std::string kDart = "/usr/share/doc/dart/data";
std::string source(const std::string& relative) { return std::string(TVPLAN_SOURCE_DIR) + "/" + relative; }

/// A real robot of dart-doc and the packages its meshes need.
struct RealRobot {
  std::string name;
  std::string urdf;
  io_detail::PackagePaths packages;
  int movable_joints;
};

/// Atlas names package://atlas_description/meshes_v3/…, but dart-doc keeps those files in
/// sdf/atlas/ itself: a folder atlas_description/ with meshes_v3 → sdf/atlas stands in, found as
/// ROS finds packages, through a ROS_PACKAGE_PATH folder.
std::string atlas_package_root() {
  const fs::path root = fs::temp_directory_path() / "tvplan-urdf-test-packages";
  const fs::path package = root / "atlas_description";
  std::error_code ec;
  fs::create_directories(package, ec);
  if (!fs::exists(package / "meshes_v3")) fs::create_directory_symlink(kDart + "/sdf/atlas", package / "meshes_v3", ec);
  return root.string();
}

std::vector<RealRobot> real_robots() {
  std::vector<RealRobot> robots;
  robots.push_back({"kr5", kDart + "/urdf/KR5/KR5 sixx R650.urdf", {}, 6});
  robots.push_back({"wam", kDart + "/urdf/wam/wam.urdf", {{{"herb_description", kDart + "/urdf/wam"}}, {}}, 7});
  robots.push_back({"drchubo", kDart + "/urdf/drchubo/drchubo.urdf", {{{"drchubo", kDart + "/urdf/drchubo"}}, {}}, 51});
  robots.push_back({"atlas", kDart + "/sdf/atlas/atlas_v3_no_head.urdf", {{}, {"/nonexistent", atlas_package_root()}}, 27});
  robots.push_back({"joint_properties", kDart + "/urdf/test/joint_properties.urdf", {}, 2});
  robots.push_back({"issue838", kDart + "/urdf/test/issue838.urdf", {}, 1});
  return robots;
}

io_detail::UrdfRobot read(const RealRobot& r) {
  io_detail::UrdfRobot urdf = io_detail::read_urdf_robot(r.urdf, r.packages);
  finalize_robot(urdf.robot, r.urdf);
  return urdf;
}

// ---------------------------------------------------------------------------------------------
// KDL as the oracle.

/// KDL's joint index (q_nr) of every tvplan joint, by name (kdl_parser names joints as URDF does).
std::vector<int> kdl_joint_index(const KDL::Tree& tree, const RobotModel& robot) {
  std::map<std::string, int> by_name;
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Joint& joint = GetTreeElementSegment(element).getJoint();
    if (joint.getType() != KDL::Joint::None) by_name[joint.getName()] = static_cast<int>(GetTreeElementQNr(element));
  }
  std::vector<int> index;
  for (const Joint& j : robot.joints) {
    EXPECT_TRUE(by_name.count(j.name)) << "KDL has no joint " << j.name;
    index.push_back(by_name.count(j.name) ? by_name[j.name] : 0);
  }
  return index;
}

/// A random configuration within the limits (continuous joints over [−π, π]).
Eigen::VectorXd random_configuration(const RobotModel& robot, std::mt19937& rng) {
  Eigen::VectorXd q(robot.num_dofs());
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const double lo = std::isfinite(robot.dofs[d].lower) ? robot.dofs[d].lower : -M_PI;
    const double hi = std::isfinite(robot.dofs[d].upper) ? robot.dofs[d].upper : M_PI;
    q[d] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

/// Joint values θ, θ̇, θ̈ in KDL's order (mimic joints are plain joints to KDL: given their value).
void to_kdl(const RobotModel& robot, const std::vector<int>& index, const Eigen::VectorXd& v, bool rate, KDL::JntArray& out) {
  for (int j = 0; j < robot.num_joints(); ++j) {
    const Joint& jt = robot.joints[j];
    out(index[j]) = jt.dep_a * v[jt.dof] + (rate ? 0 : jt.dep_b);
  }
}

// Forward kinematics: both compose the same rigid transforms in double precision; over chains
// of up to ~10 links of O(1 m) rounding stays near 1e-15 m. 1e-9 m (the bound) is far
// above rounding and far below any mapping error (a wrong axis or origin moves points by mm).
constexpr double kFkTolerance = 1e-9;

void expect_fk_agrees(const RealRobot& r, int configurations) {
  SCOPED_TRACE(r.name);
  const io_detail::UrdfRobot urdf = read(r);
  const RobotModel& robot = urdf.robot;
  EXPECT_EQ(robot.num_joints(), r.movable_joints);
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(r.urdf, tree));
  const std::vector<int> index = kdl_joint_index(tree, robot);
  KDL::TreeFkSolverPos_recursive fk(tree);
  KinematicsData data = make_kinematics_data(robot);
  const unsigned seed = 1800 + static_cast<unsigned>(robot.num_joints());
  std::mt19937 rng(seed);
  double worst = 0;
  for (int c = 0; c < configurations; ++c) {
    const Eigen::VectorXd q = random_configuration(robot, rng);
    forward_kinematics(robot, q, data);
    KDL::JntArray kq(tree.getNrOfJoints());
    to_kdl(robot, index, q, false, kq);
    for (const auto& [name, place] : urdf.links) {
      KDL::Frame frame;
      ASSERT_GE(fk.JntToCart(kq, frame, name), 0) << name;
      const Pose X_WU = data.X_WL[place.link] * place.X_LU;
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, std::fabs(X_WU.translation()[i] - frame.p(i)));
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(X_WU.linear()(i, k) - frame.M(i, k)));
      }
    }
  }
  EXPECT_LE(worst, kFkTolerance) << "seed " << seed;
  std::ostringstream text;
  text << worst;
  ::testing::Test::RecordProperty(r.name + "_fk_worst_m", text.str());  // the figure itself, for reports
}

// Inverse dynamics: as in dynamics_test.cpp, both are exact recursive Newton–Euler differing in
// the order of operations; 1e-9 of the largest effort is far above rounding (~1e-13 relative).
constexpr double kIdRelTolerance = 1e-9;

void expect_id_agrees(const RealRobot& r, int configurations) {
  SCOPED_TRACE(r.name);
  const io_detail::UrdfRobot urdf = read(r);
  const RobotModel& robot = urdf.robot;
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(r.urdf, tree));
  const std::vector<int> index = kdl_joint_index(tree, robot);
  // Gravity: tvplan takes it in the world frame; KDL in its root frame, which is the world here
  // (X_WB = identity). Both mean the field's acceleration, (0, 0, −9.81) m/s².
  const Eigen::Vector3d g(0, 0, -9.81);
  KDL::TreeIdSolver_RNE solver(tree, KDL::Vector(g.x(), g.y(), g.z()));
  DynamicsData data = make_dynamics_data(robot);
  const unsigned seed = 1850 + static_cast<unsigned>(robot.num_joints());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> rate(-2, 2);
  for (int c = 0; c < configurations; ++c) {
    const Eigen::VectorXd q = random_configuration(robot, rng);
    Eigen::VectorXd qd(robot.num_dofs()), qdd(robot.num_dofs());
    for (int d = 0; d < robot.num_dofs(); ++d) qd[d] = rate(rng), qdd[d] = rate(rng);
    inverse_dynamics(robot, data, q, qd, qdd, g);
    const unsigned n = tree.getNrOfJoints();
    KDL::JntArray kq(n), kqd(n), kqdd(n), tau(n);
    to_kdl(robot, index, q, false, kq);
    to_kdl(robot, index, qd, true, kqd);
    to_kdl(robot, index, qdd, true, kqdd);
    ASSERT_GE(solver.CartToJnt(kq, kqd, kqdd, KDL::WrenchMap(), tau), 0);
    double scale = 1;
    for (unsigned i = 0; i < n; ++i) scale = std::max(scale, std::fabs(tau(i)));
    for (int j = 0; j < robot.num_joints(); ++j)
      EXPECT_NEAR(data.tau[j], tau(index[j]), kIdRelTolerance * scale) << robot.joints[j].name << ", seed " << seed << ", configuration " << c;
  }
}

TEST(Urdf, RealRobotsLoadWithEveryLinkAndJoint) {
  for (const RealRobot& r : real_robots()) {
    SCOPED_TRACE(r.name);
    const io_detail::UrdfRobot urdf = read(r);
    EXPECT_EQ(urdf.robot.num_joints(), r.movable_joints);
    EXPECT_EQ(urdf.robot.num_links(), r.movable_joints + 1);  // fixed joints merged
    EXPECT_EQ(urdf.links.size(), urdf.link_lines.size());     // every URDF link has a place
  }
}

TEST(Urdf, ForwardKinematicsAgreesWithKdlParser) {
  for (const RealRobot& r : real_robots()) expect_fk_agrees(r, 50);
  expect_fk_agrees({"mapping", source("tests/urdf/mapping.urdf"), {{{"testpkg", source("tests/urdf/testpkg")}}, {}}, 4}, 200);
}

TEST(Urdf, InverseDynamicsAgreesWithKdlParser) {
  for (const RealRobot& r : real_robots()) expect_id_agrees(r, 20);
  expect_id_agrees({"mapping", source("tests/urdf/mapping.urdf"), {{{"testpkg", source("tests/urdf/testpkg")}}, {}}, 4}, 100);
}

// ---------------------------------------------------------------------------------------------
// The mapping, item by item, on tests/urdf/mapping.urdf.

io_detail::UrdfRobot mapping_robot() {
  io_detail::PackagePaths packages;
  packages.scene["testpkg"] = source("tests/urdf/testpkg");
  io_detail::UrdfRobot urdf = io_detail::read_urdf_robot(source("tests/urdf/mapping.urdf"), packages);
  finalize_robot(urdf.robot);
  return urdf;
}

TEST(Urdf, JointKindsLimitsAndMimic) {
  const io_detail::UrdfRobot urdf = mapping_robot();
  const RobotModel& r = urdf.robot;
  ASSERT_EQ(r.num_joints(), 4);
  ASSERT_EQ(r.num_dofs(), 3);  // the mimic joint follows
  const Joint& shoulder = r.joints[urdf.joints.at("shoulder")];
  EXPECT_EQ(shoulder.type, JointType::Revolute);
  EXPECT_EQ(shoulder.lower, -1.5);
  EXPECT_EQ(shoulder.upper, 2);
  EXPECT_EQ(shoulder.max_effort, 80);
  EXPECT_EQ(shoulder.max_velocity, 2);
  EXPECT_EQ(shoulder.max_acceleration, kInfinity);  // URDF has none
  const Joint& elbow = r.joints[urdf.joints.at("elbow")];
  EXPECT_EQ(elbow.type, JointType::Revolute);        // continuous: unlimited revolute
  EXPECT_EQ(elbow.lower, -kInfinity);
  EXPECT_EQ(elbow.upper, kInfinity);
  EXPECT_EQ(elbow.max_effort, kInfinity);            // effort="0": unknown
  const Joint& slide = r.joints[urdf.joints.at("slide")];
  const Joint& finger = r.joints[urdf.joints.at("finger")];
  EXPECT_EQ(slide.type, JointType::Prismatic);
  EXPECT_EQ(finger.dof, slide.dof);
  EXPECT_EQ(finger.dep_a, -0.5);
  EXPECT_EQ(finger.dep_b, 0.01);
  // Dimensions in file order of the independent joints.
  EXPECT_EQ(r.dofs[0].name, "shoulder");
  EXPECT_EQ(r.dofs[1].name, "elbow");
  EXPECT_EQ(r.dofs[2].name, "slide");
  // The finger's limits [−0.05, 0.05] through −0.5·x + 0.01 allow x ∈ [−0.08, 0.12]; the slide's own [0, 0.1].
  EXPECT_EQ(r.dofs[2].lower, 0);
  EXPECT_NEAR(r.dofs[2].upper, 0.1, 1e-15);
}

TEST(Urdf, AxisFoldedIntoTheOrigin) {
  const io_detail::UrdfRobot urdf = mapping_robot();
  const RobotModel& r = urdf.robot;
  for (const char* name : {"shoulder", "elbow", "slide", "finger"}) {
    SCOPED_TRACE(name);
    const Joint& j = r.joints[urdf.joints.at(name)];
    // The joint frame's z axis, in the URDF child link's frame, is the URDF axis.
    const Pose& X_LU = urdf.links.at(r.links[j.child_link].name).X_LU;
    const Eigen::Vector3d z_in_U = X_LU.inverse().linear() * Eigen::Vector3d::UnitZ();
    const std::map<std::string, Eigen::Vector3d> axes = {
        {"shoulder", {0, 1, 0}}, {"elbow", {-1, 0, 0}}, {"slide", {0.6, 0, 0.8}}, {"finger", {0, -1, 0}}};
    EXPECT_LT((z_in_U - axes.at(name)).norm(), 1e-15);
  }
}

TEST(Urdf, FixedJointsMergeShapesAndInertia) {
  const io_detail::UrdfRobot urdf = mapping_robot();
  const Link& base = urdf.robot.links[0];
  EXPECT_EQ(base.name, "base");
  EXPECT_EQ(urdf.links.at("column").link, 0);
  ASSERT_EQ(base.shapes.size(), 2u);  // the base's box and the column's cylinder (visuals are not shapes)
  EXPECT_EQ(base.shapes[0].kind, Shape::Kind::Box);
  EXPECT_EQ(base.shapes[1].kind, Shape::Kind::Cylinder);
  // The column's cylinder sits at its origin (0, 0, 0.1) turned by yaw 0.3, then 0.2 up its z.
  EXPECT_LT((base.shapes[1].X_FS.translation() - Eigen::Vector3d(0, 0, 0.3)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(base.mass.mass, 6);
  // Centre of mass: (4·0.05 + 2·0.3) / 6 along z.
  EXPECT_NEAR(base.mass.centre_of_mass.z(), (4 * 0.05 + 2 * 0.3) / 6, 1e-15);
  // Izz: the base's 0.03 plus the column's tensor turned by rpy (0.1, 0.2, 0.3) then yaw 0.3 (z
  // is along the offset between the two centres, which adds nothing to Izz).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  Eigen::Matrix3d I;
  I << 0.03, 0.001, 0, 0.001, 0.03, 0.002, 0, 0.002, 0.004;
  EXPECT_NEAR(base.mass.inertia(2, 2), 0.03 + (R * I * R.transpose())(2, 2), 1e-15);
}

TEST(Urdf, MeshesComeOutInMetres) {
  const io_detail::UrdfRobot urdf = mapping_robot();
  const Link& forearm = urdf.robot.links[urdf.links.at("forearm").link];
  ASSERT_EQ(forearm.shapes.size(), 2u);
  auto extent = [](const TriangleMesh& mesh) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInfinity), hi = -lo;
    for (const Eigen::Vector3d& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    return Eigen::Vector3d(hi - lo);
  };
  // An STL in millimetres with scale="0.0001 0.0002 0.0001": 1000 units → 0.1, 0.2, 0.1 m.
  EXPECT_LT((extent(forearm.shapes[0].mesh) - Eigen::Vector3d(0.1, 0.2, 0.1)).norm(), 1e-12);
  // A COLLADA file with <unit meter="0.001">: 100 units are 0.1 m (assimp 5.2 puts the unit into
  // the root node's transform, which read_mesh_file applies).
  EXPECT_LT((extent(forearm.shapes[1].mesh) - Eigen::Vector3d(0.1, 0.1, 0.1)).norm(), 1e-6);
  TriangleMesh m;
  std::string why;
  ASSERT_TRUE(io_detail::read_mesh_file(source("tests/urdf/testpkg/meshes/tetra_m.dae"), 1, m, why)) << why;
  EXPECT_LT((extent(m) - Eigen::Vector3d(1, 1, 1)).norm(), 1e-6);
}

TEST(Urdf, RealMeshesComeOutInMetres) {
  // The WAM's visual COLLADA files (<unit meter="1.0">) and its STL files describe the same
  // links: their bounding boxes agree, and every collision mesh of every robot spans between
  // 1 cm and 1.5 m (a file read in millimetres would span metres, one in inches 25 times more).
  auto box = [](const TriangleMesh& m) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInfinity), hi = -lo;
    for (const Eigen::Vector3d& v : m.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    return std::make_pair(lo, hi);
  };
  for (const char* part : {"wam1", "wam2", "wam3", "wam4", "wam5", "wam6", "wam7", "wam_base"}) {
    TriangleMesh dae, stl;
    std::string why;
    const std::string folder = kDart + "/urdf/wam/meshes/wam/";
    ASSERT_TRUE(io_detail::read_mesh_file(folder + part + ".dae", 1, dae, why)) << why;
    ASSERT_TRUE(io_detail::read_mesh_file(folder + part + ".STL", 1, stl, why)) << why;
    const auto [dlo, dhi] = box(dae);
    const auto [slo, shi] = box(stl);
    // The two files were exported apart and differ by up to 12 mm (wam7); a unit taken wrongly
    // would scale one by 1000 (mm) or 25.4 (inch). 5 % of the diagonal tells the two apart.
    EXPECT_NEAR((dhi - dlo).norm() / (shi - slo).norm(), 1, 0.05) << part;
  }
  for (const RealRobot& r : real_robots()) {
    const io_detail::UrdfRobot urdf = read(r);
    for (const Link& l : urdf.robot.links)
      for (const Shape& s : l.shapes) {
        if (s.kind != Shape::Kind::Mesh) continue;
        const auto [lo, hi] = box(s.mesh);
        const double span = (hi - lo).maxCoeff();
        EXPECT_GT(span, 0.01) << r.name << " " << l.name << " " << s.mesh_file;
        EXPECT_LT(span, 1.5) << r.name << " " << l.name << " " << s.mesh_file;
      }
  }
}

TEST(Urdf, RosPackagePathFolders) {
  EXPECT_EQ(io_detail::split_ros_package_path(nullptr), std::vector<std::string>{});
  EXPECT_EQ(io_detail::split_ros_package_path("/a::/b/c:"), (std::vector<std::string>{"/a", "/b/c"}));
  // A folder named after the package is the package itself (ROS_PACKAGE_PATH=…/testpkg).
  io_detail::PackagePaths packages;
  packages.ros_package_path = {source("tests/urdf/testpkg")};
  EXPECT_EQ(io_detail::read_urdf_robot(source("tests/urdf/mapping.urdf"), packages).robot.num_joints(), 4);
  packages.ros_package_path = {source("tests/urdf")};  // a folder holding the package
  EXPECT_EQ(io_detail::read_urdf_robot(source("tests/urdf/mapping.urdf"), packages).robot.num_joints(), 4);
}

// ---------------------------------------------------------------------------------------------
// Broken files: one message each, naming the URDF file and line.

std::string urdf_error(const std::string& path, const io_detail::PackagePaths& packages = {}) {
  try {
    io_detail::read_urdf_robot(path, packages);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    std::string what = e.what();
    const std::string folder = fs::path(path).parent_path().string() + "/";
    for (std::size_t at; (at = what.find(folder)) != std::string::npos;) what.erase(at, folder.size());
    return what;
  }
  return "(read without error)";
}

TEST(Urdf, BrokenDartFilesGiveOneMessage) {
  const std::string t = kDart + "/urdf/test/";
  EXPECT_EQ(urdf_error(t + "invalid.urdf"), "invalid.urdf:1: not a URDF file: no XML element, only text");
  EXPECT_EQ(urdf_error(t + "invalid_mesh.urdf"),
            "invalid_mesh.urdf:6: mesh 'invalid_mesh.stl' ('invalid_mesh.stl'): cannot read it: "
            "Failed to determine STL storage representation for invalid_mesh.stl.");
  EXPECT_EQ(urdf_error(t + "missing_mesh.urdf"),
            "missing_mesh.urdf:6: mesh 'this_file_does_not_exist.stl' ('this_file_does_not_exist.stl'): file not found");
  EXPECT_EQ(urdf_error(t + "missing_package.urdf"),
            "missing_package.urdf:6: mesh 'package://missing_package/foo.stl': package 'missing_package' is unknown "
            "(give it as <package name=\"missing_package\" path=\"...\"/> in the scene's <robot>, or in ROS_PACKAGE_PATH)");
  EXPECT_EQ(urdf_error(t + "testWorld.urdf"), "testWorld.urdf:1: not a URDF file: the top-level element is <world>, not <robot>");
  EXPECT_EQ(urdf_error(kDart + "/sdf/atlas/atlas_v3.urdf"),
            "atlas_v3.urdf:715: not a valid URDF robot (urdfdom: Failed to build tree: child link [head] of joint [neck_ry] not found)");
}

TEST(Urdf, BrokenFilesGiveOneMessage) {
  const std::map<std::string, std::string> expected = {
      {"floating_joint", "floating_joint.urdf:8: joint 'j1' is floating: tvplan plans robots with a fixed base and revolute, "
                         "continuous, prismatic or fixed joints only"},
      {"planar_joint", "planar_joint.urdf:8: joint 'j1' is planar: tvplan plans robots with a fixed base and revolute, "
                       "continuous, prismatic or fixed joints only"},
      {"negative_scale", "negative_scale.urdf:6: mesh '../testpkg/meshes/tetra_mm.stl': every scale factor must be positive "
                         "(a mirrored mesh turns inside out)"},
      {"unknown_package", "unknown_package.urdf:6: mesh 'package://nowhere/arm.stl': package 'nowhere' is unknown (give it as "
                          "<package name=\"nowhere\" path=\"...\"/> in the scene's <robot>, or in ROS_PACKAGE_PATH)"},
      {"lower_above_upper", "lower_above_upper.urdf:8: joint 'j1': lower limit 1 is above upper limit -1"},
      {"mimic_unknown", "mimic_unknown.urdf:12: joint 'j1' mimics 'j0', which is no movable joint of the robot"},
      {"missing_limit", "missing_limit.urdf:8: not a valid URDF robot (urdfdom: Joint [j1] is of type REVOLUTE but it does not "
                        "specify limits)"},
      {"zero_axis", "zero_axis.urdf:11: joint 'j1': the axis is the zero vector"},
      {"unknown_child", "unknown_child.urdf:5: not a valid URDF robot (urdfdom: Failed to build tree: child link [nowhere] of "
                        "joint [j1] not found)"},
      {"malformed", "malformed.urdf:3: malformed XML: a construct that is not well-formed XML"},
  };
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(source("tests/urdf/bad"))) files.insert(e.path().stem().string());
  std::set<std::string> cases;
  for (const auto& [name, message] : expected) {
    cases.insert(name);
    EXPECT_EQ(urdf_error(source("tests/urdf/bad/" + name + ".urdf")), message) << name;
  }
  EXPECT_EQ(files, cases);  // every file is a case
}

// ---------------------------------------------------------------------------------------------
// Through the scene: <robot urdf="…">, <package>, the overrides, SRDF, and the command line.

std::string scene_text(const std::string& robot_body, const std::string& q = "0 0 0") {
  return "<scene>\n<units length=\"mm\" angle=\"deg\"/>\n<robot name=\"m\" urdf=\"urdf/mapping.urdf\">\n" + robot_body +
         "</robot>\n<task name=\"t\"><start t=\"0\" q=\"" + q + "\"/><goal t=\"1\" q=\"" + q + "\"/></task>\n</scene>\n";
}
const std::string kPackage = "<package name=\"testpkg\" path=\"urdf/testpkg\"/>\n";

Scene parse_in_tests(const std::string& text) { return parse_scene(text, source("tests/scene.xml")); }
std::string scene_error(const std::string& text) {
  try {
    parse_in_tests(text);
  } catch (const InputError& e) {
    std::string what = e.what();
    const std::string folder = source("tests/");
    for (std::size_t at; (at = what.find(folder)) != std::string::npos;) what.erase(at, folder.size());
    return what;
  }
  return "(read without error)";
}

TEST(UrdfScene, RobotFromUrdfWithOverrides) {
  const Scene scene = parse_in_tests(scene_text(
      "<origin xyz=\"100 0 0\"/>\n" + kPackage + "<srdf file=\"urdf/mapping.srdf\"/>\n" +
      "<link_override name=\"upper_arm\" collision_centre=\"150 0 0\"/>\n"
      "<joint_override name=\"elbow\" lower=\"-90\" upper=\"90\" effort=\"12\" acceleration=\"360\"/>\n"
      "<disable_collisions link1=\"column\" link2=\"carriage\"/>\n"));
  const RobotModel& r = scene.robots[0];
  EXPECT_EQ(r.name, "m");
  EXPECT_NEAR(r.X_WB.translation().x(), 0.1, 1e-15);  // the scene's units
  const Joint& elbow = r.joints[1];
  ASSERT_EQ(elbow.name, "elbow");
  EXPECT_NEAR(elbow.lower, -M_PI / 2, 1e-15);
  EXPECT_NEAR(elbow.upper, M_PI / 2, 1e-15);
  EXPECT_EQ(elbow.max_effort, 12);
  EXPECT_NEAR(elbow.max_acceleration, 2 * M_PI, 1e-15);
  EXPECT_NEAR(r.dofs[1].upper, M_PI / 2, 1e-15);
  // The collision centre is given in the URDF link's frame: (0.15, 0, 0) along the arm.
  const Link& upper = r.links[r.joints[0].child_link];
  io_detail::PackagePaths packages;
  packages.scene["testpkg"] = source("tests/urdf/testpkg");
  const io_detail::UrdfRobot urdf = io_detail::read_urdf_robot(source("tests/urdf/mapping.urdf"), packages);
  EXPECT_LT((urdf.links.at("upper_arm").X_LU.inverse() * upper.collision_centre - Eigen::Vector3d(0.15, 0, 0)).norm(), 1e-15);
  // Exclusions: the scene's (column is merged into the base) and the SRDF's.
  auto excluded = [&](const std::string& a, const std::string& b) {
    const int la = urdf.links.at(a).link, lb = urdf.links.at(b).link;
    const std::pair<int, int> p(std::min(la, lb), std::max(la, lb));
    return std::count(r.self_collision_excluded.begin(), r.self_collision_excluded.end(), p) == 1;
  };
  EXPECT_TRUE(excluded("base", "carriage"));
  EXPECT_TRUE(excluded("upper_arm", "finger_link"));  // mapping.srdf
  EXPECT_FALSE(excluded("base", "finger_link"));
}

TEST(UrdfScene, ObstacleExclusionsNameUrdfLinks) {
  std::string text = scene_text(kPackage + "<disable_obstacle_collisions link=\"column\" obstacle=\"table\"/>\n");
  text.insert(text.find("<task"), "<obstacle name=\"table\"><box size=\"1000 1000 10\" xyz=\"0 0 -5\"/></obstacle>\n");
  const Scene scene = parse_in_tests(text);
  // column is merged into the base, link 0; the table is obstacle 0.
  EXPECT_EQ(scene.robots[0].obstacle_collision_excluded, (std::vector<std::pair<int, int>>{{0, 0}}));
  EXPECT_EQ(scene.robots[0].urdf_file, source("tests/urdf/mapping.urdf"));
}

TEST(UrdfScene, ScenesErrorsNameTheSceneElement) {
  EXPECT_EQ(scene_error(scene_text(kPackage + "<joint_override name=\"base_to_column\" effort=\"1\"/>\n")),
            "scene.xml:5: <joint_override> attribute name=\"base_to_column\": a fixed joint, merged into its parent link, has no limits");
  EXPECT_EQ(scene_error(scene_text(kPackage + "<link_override name=\"nowhere\" collision_centre=\"0 0 0\"/>\n")),
            "scene.xml:5: <link_override> attribute name=\"nowhere\": the URDF robot has no link of that name");
  EXPECT_EQ(scene_error(scene_text(kPackage + "<joint_override name=\"shoulder\" lower=\"10\" upper=\"5\"/>\n")),
            "scene.xml:5: <joint_override> makes joint 'shoulder''s lower limit exceed its upper limit");
  EXPECT_EQ(scene_error(scene_text(kPackage + "<srdf file=\"urdf/bad.srdf\"/>\n")),
            "scene.xml:5: <srdf> attribute file=\"urdf/bad.srdf\": 'urdf/bad.srdf': file not found");
  EXPECT_EQ(scene_error(scene_text("")),
            "urdf/mapping.urdf:11: mesh 'package://testpkg/meshes/tetra_m.dae': package 'testpkg' is unknown (give it as "
            "<package name=\"testpkg\" path=\"...\"/> in the scene's <robot>, or in ROS_PACKAGE_PATH)");
  EXPECT_EQ(scene_error("<scene><robot name=\"m\" urdf=\"urdf/none.urdf\"/><task name=\"t\"><start t=\"0\" q=\"\"/><goal t=\"1\" "
                        "q=\"\"/></task></scene>"),
            "scene.xml:1: <robot> attribute urdf=\"urdf/none.urdf\": 'urdf/none.urdf': file not found");
  EXPECT_EQ(scene_error("<scene><robot name=\"m\" urdf=\"urdf/mapping.urdf\"><link name=\"a\"/></robot><task name=\"t\"><start "
                        "t=\"0\" q=\"\"/><goal t=\"1\" q=\"\"/></task></scene>"),
            "scene.xml:1: unknown element <link> in <robot> (allowed: origin, package, srdf, link_override, joint_override, "
            "disable_collisions, disable_obstacle_collisions)");
}

TEST(UrdfScene, BrokenUrdfExitsWithStatusTwoAndOneLine) {
  const fs::path dir = test::fresh_test_dir("tvplan-urdf");
  std::ofstream(dir / "scene.xml") << "<scene><robot name=\"r\" urdf=\"" << kDart
                                   << "/urdf/test/invalid.urdf\"/><task name=\"t\"><start t=\"0\" q=\"\"/><goal t=\"1\" q=\"\"/></task></scene>\n";
  const std::string command = std::string(TVPLAN_BINARY) + " check " + (dir / "scene.xml").string() + " >" +
                              (dir / "out.txt").string() + " 2>" + (dir / "err.txt").string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(test::slurp(dir / "err.txt"), "tvplan: " + kDart + "/urdf/test/invalid.urdf:1: not a URDF file: no XML element, only text\n");
}

// ---------------------------------------------------------------------------------------------
// trajectory_msgs/JointTrajectory, written by tools/joint_trajectory and read back.

TEST(JointTrajectoryJson, ConverterOutputReadsBackAsTheCsv) {
  const fs::path dir = test::fresh_test_dir("tvplan-urdf");
  // The mapping robot (with a dependent joint) along a trajectory with efforts, as a CSV.
  const Scene scene = parse_in_tests(scene_text(kPackage));
  const RobotModel& robot = scene.robots[0];
  SampledTrajectory tr;
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.5 + 0.01 * i;
    TrajectoryState s;
    s.q = Eigen::Vector3d(0.1 * i / 20, -0.3 + 0.01 * i, 0.05 * i / 20);
    s.qd = Eigen::Vector3d(0.1, 0.01 / 3, -0.25);
    s.qdd = Eigen::Vector3d(1.0 / 7, 0, 2e-12);
    tr.t.push_back(t);
    tr.states.push_back(s);
  }
  add_efforts(robot, scene.gravity, tr);
  {
    std::ofstream csv(dir / "m.csv");
    write_trajectory_csv(csv, robot, tr);
    std::ofstream xml(dir / "m.xml");
    std::string text = scene_text("<package name=\"testpkg\" path=\"" + source("tests/urdf/testpkg") + "\"/>\n");
    text.replace(text.find("urdf/mapping.urdf"), 17, source("tests/urdf/mapping.urdf"));
    xml << text;
  }
  const std::string command = std::string(TVPLAN_JOINT_TRAJECTORY) + " " + (dir / "m.xml").string() + " " + (dir / "m.csv").string() +
                              " -o " + (dir / "m.json").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const JointTrajectoryMessage m = read_joint_trajectory_json(test::slurp(dir / "m.json"), (dir / "m.json").string());
  const SampledTrajectory csv = read_trajectory_csv((dir / "m.csv").string(), robot);
  ASSERT_EQ(m.joint_names, (std::vector<std::string>{"shoulder", "elbow", "slide", "finger"}));
  ASSERT_EQ(m.points.size(), csv.t.size());
  EXPECT_EQ(m.stamp.sec, 0);
  EXPECT_EQ(m.stamp.nanosec, 500000000u);
  EXPECT_EQ(m.frame_id, "world");
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const auto& p = m.points[i];
    // time_from_start to the nanosecond (its resolution in ROS).
    EXPECT_NEAR(p.time_from_start.seconds(), csv.t[i] - csv.t[0], 0.5e-9) << i;
    for (int j = 0; j < robot.num_joints(); ++j) {
      const Joint& jt = robot.joints[j];
      // Values as the CSV's, exactly: both print the shortest text that reads back to the double.
      EXPECT_EQ(p.positions[j], jt.dep_a * csv.states[i].q[jt.dof] + jt.dep_b) << i << " " << jt.name;
      EXPECT_EQ(p.velocities[j], jt.dep_a * csv.states[i].qd[jt.dof]) << i << " " << jt.name;
      EXPECT_EQ(p.accelerations[j], jt.dep_a * csv.states[i].qdd[jt.dof]) << i << " " << jt.name;
      EXPECT_EQ(p.effort[j], csv.effort[i][j]) << i << " " << jt.name;
    }
  }
  EXPECT_THROW(read_joint_trajectory_json("{\"joint_names\": [\"a\"]}", "x.json"), InputError);
  EXPECT_THROW(read_joint_trajectory_json("{", "x.json"), InputError);
}

}  // namespace
}  // namespace tvplan
