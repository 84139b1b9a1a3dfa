#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <thread>

#include "model/build.h"
#include "model/model.h"
#include "sample_robots.h"

namespace tvplan {
namespace {

TEST(Model, PoseCoordinatesYawPitchRoll) {
  PoseCoordinates c;
  c.x = 1; c.yaw = M_PI / 2;
  Pose X = to_pose(c);
  EXPECT_NEAR((X * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 1, 0)).norm(), 0, 1e-12);
}

// to_pose keeps the identity for three angles of +0 without computing the rotations: the
// same bits as the product of the rotations by +0, and −0 still takes the product.
TEST(Model, PoseCoordinatesWithoutRotationAreThePoseOfTheProduct) {
  PoseCoordinates c;
  c.x = 0.25; c.y = -1.5; c.z = 3;
  const Pose X = to_pose(c);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(X.linear()(i, j), R(i, j)) << i << ", " << j;
      EXPECT_EQ(std::signbit(X.linear()(i, j)), std::signbit(R(i, j))) << i << ", " << j;
    }
  EXPECT_EQ(X.translation(), Eigen::Vector3d(0.25, -1.5, 3));
  // −0 and tiny angles go through the product.
  for (const double a : {-0.0, 1e-300, -1e-300, 1e-3}) {
    PoseCoordinates r = c;
    r.pitch = a;
    const Eigen::Matrix3d Rr = (Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
    EXPECT_EQ(to_pose(r).linear(), Rr) << a;
  }
}

// ---- finalize_robot: topology (section 4.1) -------------------------------------------------

using BoolMatrix = std::vector<std::vector<bool>>;
BoolMatrix from_ints(const std::vector<std::vector<int>>& m) {
  BoolMatrix b;
  for (const auto& row : m) {
    b.emplace_back();
    for (int v : row) b.back().push_back(v != 0);
  }
  return b;
}

TEST(ModelTopology, BranchedRobotPreviousAndNextJoints) {
  const RobotModel r = sample::branched_gripper_robot();
  // Joints: 0 turn, 1 shoulder, 2 wrist, 3 finger_left, 4 finger_right. previous(i, j): j lies on
  // the path from the base to i (Def. 4.8 without the joint itself).
  const BoolMatrix previous = from_ints({{0, 0, 0, 0, 0},
                                         {1, 0, 0, 0, 0},
                                         {1, 1, 0, 0, 0},
                                         {1, 1, 1, 0, 0},
                                         {1, 1, 1, 0, 0}});
  EXPECT_EQ(r.topology.previous, previous);
  BoolMatrix next(5, std::vector<bool>(5));
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) next[i][j] = previous[j][i];
  EXPECT_EQ(r.topology.next, next);
  EXPECT_EQ(r.topology.joint_order, (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(ModelTopology, BranchedRobotModifiedClosureOverDimensions) {
  const RobotModel r = sample::branched_gripper_robot();
  // Dimensions 0 turn, 1 shoulder, 2 wrist, 3 grip (both fingers). The fingers do not move each
  // other, so grip does not precede itself.
  const BoolMatrix dof_previous = from_ints({{0, 0, 0, 0},
                                             {1, 0, 0, 0},
                                             {1, 1, 0, 0},
                                             {1, 1, 1, 0}});
  EXPECT_EQ(r.topology.dof_previous, dof_previous);
  EXPECT_EQ(r.topology.dof_order_bottom_up, (std::vector<int>{0, 1, 2, 3}));
}

TEST(ModelTopology, SoftGripperDimensionMovesItself) {
  // The soft gripper of Def. 4.11: a chain of three joints where joints 1 and 3 share dimension
  // 0 and joint 2 has dimension 1. Dimension 0 moves dimension 1 (J1 before J2) and dimension 1
  // moves dimension 0 (J2 before J3): the modified closure is not triangular.
  RobotModel r;
  r.name = "soft";
  r.links = {sample::make_link("l0"), sample::make_link("l1"), sample::make_link("l2"), sample::make_link("l3")};
  r.joints = {sample::make_joint("j1", JointType::Revolute, 0, 1, Pose::Identity(), -1, 1, 1, 0),
              sample::make_joint("j2", JointType::Revolute, 1, 2, Pose::Identity(), -1, 1, 1, 1),
              sample::make_joint("j3", JointType::Revolute, 2, 3, Pose::Identity(), -1, 1, 1, 0)};
  r.dofs = {sample::make_dof("a"), sample::make_dof("b")};
  finalize_robot(r);
  EXPECT_EQ(r.topology.dof_previous, from_ints({{1, 1}, {1, 0}}));
  EXPECT_EQ(r.topology.dof_order_bottom_up, (std::vector<int>{0, 1}));
}

TEST(ModelTopology, JointOrderIsParentsFirstWhateverTheListOrder) {
  // Joints listed tip first: joint_order must still be base → tips.
  RobotModel r;
  r.links = {sample::make_link("l0"), sample::make_link("l1"), sample::make_link("l2")};
  r.joints = {sample::make_joint("outer", JointType::Revolute, 1, 2, Pose::Identity(), -1, 1, 1, -1),
              sample::make_joint("inner", JointType::Revolute, 0, 1, Pose::Identity(), -1, 1, 1, -1)};
  finalize_robot(r);
  EXPECT_EQ(r.topology.joint_order, (std::vector<int>{1, 0}));
  // Joints without a dimension get one each, in base → tip order.
  ASSERT_EQ(r.num_dofs(), 2);
  EXPECT_EQ(r.dofs[0].name, "inner");
  EXPECT_EQ(r.joints[1].dof, 0);
  EXPECT_EQ(r.joints[0].dof, 1);
  EXPECT_EQ(r.topology.dof_order_bottom_up, (std::vector<int>{0, 1}));
  EXPECT_TRUE(r.topology.previous[0][1]);
  EXPECT_FALSE(r.topology.previous[1][0]);
}

TEST(ModelTopology, DependentJointsImplyDimensionLimits) {
  const RobotModel r = sample::branched_gripper_robot();
  // left θ = x + 0.01 ∈ [0, 0.05] → x ∈ [−0.01, 0.04]; right θ = −x − 0.01 ∈ [−0.04, 0] →
  // x ∈ [−0.01, 0.03]. The tolerance covers rounding of (θ − b)/a.
  EXPECT_NEAR(r.dofs[3].lower, -0.01, 1e-15);
  EXPECT_NEAR(r.dofs[3].upper, 0.03, 1e-15);
  EXPECT_EQ(r.dofs[3].primary_joint, 3);
  EXPECT_EQ(r.dofs[3].name, "grip");
  EXPECT_DOUBLE_EQ(r.dofs[0].lower, sample::deg(-170));
}

TEST(ModelTopology, VelocityLimitScalesWithDependency) {
  RobotModel r;
  r.links = {sample::make_link("l0"), sample::make_link("l1"), sample::make_link("l2")};
  r.joints = {sample::make_joint("a", JointType::Prismatic, 0, 1, Pose::Identity(), -1, 1, 1, 0),
              sample::make_joint("b", JointType::Prismatic, 1, 2, Pose::Identity(), -1, 1, 1, 0)};
  r.joints[0].max_velocity = 2;
  r.joints[1].dep_a = 4;  // b moves four times as fast as x: |ẋ| ≤ 2 / 4
  r.joints[1].max_velocity = 2;
  r.dofs = {sample::make_dof("x")};
  finalize_robot(r);
  EXPECT_DOUBLE_EQ(r.dofs[0].max_velocity, 0.5);
  EXPECT_DOUBLE_EQ(r.dofs[0].lower, -0.25);
  EXPECT_DOUBLE_EQ(r.dofs[0].upper, 0.25);
}

TEST(ModelTopology, AdjacentLinksExcludedFromSelfCollision) {
  const RobotModel r = sample::branched_gripper_robot();
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {3, 5}};
  EXPECT_EQ(r.self_collision_excluded, expected);
}

/// The reflexive transitive closure of B by Warshall's algorithm (Def. 4.5), the oracle for the
/// path walk compute_topology does instead.
std::vector<std::vector<bool>> warshall_closure(std::vector<std::vector<bool>> c) {
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i) c[i][i] = true;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      if (c[i][k])
        for (std::size_t j = 0; j < n; ++j)
          if (c[k][j]) c[i][j] = true;
  return c;
}

TEST(ModelTopology, RandomTreesMatchTheClosureOfDefinition45) {
  // Random trees with joints listed in random order and dimensions shared by several joints;
  // previous, next and dof_previous must equal the values derived from B* (Def. 4.8, 4.11).
  // Fails if the walk misses an ancestor, or marks a sibling or the joint itself.
  std::mt19937 rng(20);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const int nl = std::uniform_int_distribution<int>(2, 30)(rng);
    const int nd = std::uniform_int_distribution<int>(1, nl - 1)(rng);
    RobotModel r;
    r.name = "tree";
    for (int l = 0; l < nl; ++l) r.links.push_back(sample::make_link("l" + std::to_string(l)));
    for (int d = 0; d < nd; ++d) r.dofs.push_back(sample::make_dof("d" + std::to_string(d)));
    std::vector<int> order(nl - 1);
    std::iota(order.begin(), order.end(), 1);
    std::shuffle(order.begin(), order.end(), rng);
    for (int child : order) {
      const int parent = std::uniform_int_distribution<int>(0, child - 1)(rng);
      const int dof = static_cast<int>(r.joints.size()) < nd ? static_cast<int>(r.joints.size())
                                                              : std::uniform_int_distribution<int>(0, nd - 1)(rng);
      r.joints.push_back(sample::make_joint("j" + std::to_string(child), JointType::Revolute, parent, child, Pose::Identity(),
                                            -1, 1, 1, dof));
    }
    finalize_robot(r, "tree.xml");
    std::vector<std::vector<bool>> B(nl, std::vector<bool>(nl, false));
    for (const Joint& j : r.joints) B[j.parent_link][j.child_link] = true;
    const auto Bs = warshall_closure(B);
    const int nj = r.num_joints();
    std::vector<std::vector<bool>> previous(nj, std::vector<bool>(nj)), next(nj, std::vector<bool>(nj)),
        dof_previous(nd, std::vector<bool>(nd, false));
    for (int i = 0; i < nj; ++i)
      for (int j = 0; j < nj; ++j) {
        previous[i][j] = next[j][i] = Bs[r.joints[j].child_link][r.joints[i].parent_link];
        if (previous[i][j]) dof_previous[r.joints[i].dof][r.joints[j].dof] = true;
      }
    EXPECT_EQ(r.topology.previous, previous);
    EXPECT_EQ(r.topology.next, next);
    EXPECT_EQ(r.topology.dof_previous, dof_previous);
  }
}

// ---- finalize_robot: bad input --------------------------------------------------------------

RobotModel three_link_chain() {
  RobotModel r;
  r.name = "chain";
  r.links = {sample::make_link("l0"), sample::make_link("l1"), sample::make_link("l2")};
  r.joints = {sample::make_joint("j1", JointType::Revolute, 0, 1, Pose::Identity(), -1, 1, 1, 0),
              sample::make_joint("j2", JointType::Revolute, 1, 2, Pose::Identity(), -1, 1, 1, 1)};
  r.dofs = {sample::make_dof("j1"), sample::make_dof("j2")};
  r.source_line = 3;
  r.links[0].source_line = 4;
  r.links[1].source_line = 5;
  r.links[2].source_line = 6;
  r.joints[0].source_line = 7;
  r.joints[1].source_line = 8;
  return r;
}

/// Runs finalize_robot and returns the error; fails the test if none is thrown.
InputError finalize_error(RobotModel r) {
  try {
    finalize_robot(r, "robot.xml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "finalize_robot accepted a bad robot";
  return InputError("");
}

TEST(ModelFinalize, ChainIsAccepted) {
  RobotModel r = three_link_chain();
  EXPECT_NO_THROW(finalize_robot(r, "robot.xml"));
}

TEST(ModelFinalize, CycleIsRejected) {
  RobotModel r = three_link_chain();
  r.joints[0].parent_link = 2;  // l2 → l1 → l2: neither reaches the base
  const InputError e = finalize_error(r);
  EXPECT_EQ(e.file(), "robot.xml");
  EXPECT_TRUE(e.line() == 7 || e.line() == 8) << e.what();
  EXPECT_NE(e.message().find("cycle"), std::string::npos) << e.what();
}

TEST(ModelFinalize, TwoParentsAreRejected) {
  RobotModel r = three_link_chain();
  r.joints[1].child_link = 1;
  r.joints[1].parent_link = 0;
  const InputError e = finalize_error(r);
  EXPECT_EQ(e.line(), 8);
  EXPECT_NE(e.message().find("two parents"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("l1"), std::string::npos) << e.what();
}

TEST(ModelFinalize, UnknownParentIsRejected) {
  RobotModel r = three_link_chain();
  r.joints[1].parent_link = 7;
  const InputError e = finalize_error(r);
  EXPECT_EQ(e.line(), 8);
  EXPECT_NE(e.message().find("unknown parent"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind("robot.xml:8: ", 0), 0u) << e.what();
}

TEST(ModelFinalize, LowerAboveUpperIsRejected) {
  RobotModel r = three_link_chain();
  r.joints[0].lower = 2;
  const InputError e = finalize_error(r);
  EXPECT_EQ(e.line(), 7);
  EXPECT_NE(e.message().find("j1"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("lower limit"), std::string::npos) << e.what();
}

TEST(ModelFinalize, NegativeEffortIsRejected) {
  RobotModel r = three_link_chain();
  r.joints[1].max_effort = -1;
  const InputError e = finalize_error(r);
  EXPECT_EQ(e.line(), 8);
  EXPECT_NE(e.message().find("effort"), std::string::npos) << e.what();
}

TEST(ModelFinalize, DisconnectedLinkIsRejected) {
  RobotModel r = three_link_chain();
  r.links.push_back(sample::make_link("loose"));
  r.links.back().source_line = 9;
  const InputError e = finalize_error(r);
  EXPECT_EQ(e.line(), 9);
  EXPECT_NE(e.message().find("loose"), std::string::npos) << e.what();
}

TEST(ModelFinalize, EmptyImpliedRangeIsRejected) {
  RobotModel r = three_link_chain();
  r.joints[1].dof = 0;
  r.joints[1].dep_b = 5;  // υ2 = x + 5 ∈ [−1, 1] needs x ∈ [−6, −4], but υ1 = x needs x ∈ [−1, 1]
  r.dofs.pop_back();
  const InputError e = finalize_error(r);
  EXPECT_NE(e.message().find("no valid value"), std::string::npos) << e.what();
}

TEST(ModelFinalize, UnknownDimensionIsRejected) {
  RobotModel r = three_link_chain();
  r.joints[1].dof = 5;
  const InputError e = finalize_error(r);
  EXPECT_EQ(e.line(), 8);
}

TEST(ModelFinalize, ZeroDependencySlopeIsRejected) {
  RobotModel r = three_link_chain();
  r.joints[0].dep_a = 0;
  EXPECT_EQ(finalize_error(r).line(), 7);
}

// ---- link_tree and intersect_dof_limits: the checks finalize_robot and io/ share ----------

TEST(ModelJointKinds, EveryKindHasADistinctNameAndAnEffortUnit) {
  // Fails if a kind is listed twice in kJointTypes, or a name or unit is empty or changes (the
  // scene files spell the names, the CSV and messages the units).
  std::set<std::string> names;
  for (JointType t : kJointTypes) {
    EXPECT_STRNE(to_string(t), "");
    EXPECT_STRNE(effort_unit_name(t), "");
    names.insert(to_string(t));
  }
  EXPECT_EQ(names.size(), std::size(kJointTypes));
  EXPECT_STREQ(to_string(JointType::Revolute), "revolute");
  EXPECT_STREQ(to_string(JointType::Prismatic), "prismatic");
  EXPECT_TRUE(is_rotational(JointType::Revolute));
  EXPECT_FALSE(is_rotational(JointType::Prismatic));
  EXPECT_STREQ(effort_unit_name(JointType::Revolute), "N\u00b7m");
  EXPECT_STREQ(effort_unit_name(JointType::Prismatic), "N");
}

TEST(ModelTree, LinksAChainAndNamesBothParentsOfALink) {
  RobotModel r = three_link_chain();
  EXPECT_FALSE(link_tree(r));
  EXPECT_EQ(r.topology.joint_order, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.links[2].parent_joint, 1);
  EXPECT_EQ(r.links[1].child_joints, std::vector<int>{1});
  // Fails if the fault names the wrong joint or link: the scene reader words its message
  // (and picks the line) from these indices.
  r.joints[1].parent_link = 0;
  r.joints[1].child_link = 1;
  const std::optional<TreeFault> f = link_tree(r);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, TreeFault::Kind::TwoParents);
  EXPECT_EQ(f->joint, 1);
  EXPECT_EQ(f->link, 1);
  EXPECT_EQ(f->first_parent, 0);
}

TEST(ModelTree, CycleFaultListsTheLinksOnIt) {
  RobotModel r = three_link_chain();
  r.joints[0].parent_link = 2;  // l1 hangs from l2, l2 from l1
  const std::optional<TreeFault> f = link_tree(r);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, TreeFault::Kind::Cycle);
  EXPECT_EQ(f->link, 1);
  EXPECT_EQ(f->joint, 0);
  EXPECT_EQ(f->path, (std::vector<int>{1, 2}));
  EXPECT_EQ(tree_error(r, *f, "robot.xml").line(), 7);
}

TEST(ModelTree, EveryFaultKindIsFound) {
  // Fails if a check is lost from link_tree: each robot below has exactly one fault.
  auto kind_of = [](RobotModel r) { return link_tree(r).value_or(TreeFault{}).kind; };
  RobotModel r = three_link_chain();
  r.joints[1].parent_link = 9;
  EXPECT_EQ(kind_of(r), TreeFault::Kind::UnknownParent);
  r = three_link_chain();
  r.joints[1].child_link = -1;
  EXPECT_EQ(kind_of(r), TreeFault::Kind::UnknownChild);
  r = three_link_chain();
  r.joints[1].parent_link = 2;
  EXPECT_EQ(kind_of(r), TreeFault::Kind::SelfLoop);
  r = three_link_chain();
  r.joints[1].child_link = 0;
  EXPECT_EQ(kind_of(r), TreeFault::Kind::BaseAsChild);
  r = three_link_chain();
  r.links.push_back(sample::make_link("loose"));
  EXPECT_EQ(kind_of(r), TreeFault::Kind::NoParent);
  r.links.clear();
  EXPECT_EQ(kind_of(r), TreeFault::Kind::NoLinks);
}

TEST(ModelDofLimits, IntersectionIsIdempotentAndNamesTheJointThatEmptiesIt) {
  RobotModel r = three_link_chain();
  r.joints[1].dof = 0;
  r.joints[1].dep_a = 2;  // υ2 = 2x ∈ [−1, 1] needs x ∈ [−0.5, 0.5]
  r.dofs.pop_back();
  EXPECT_FALSE(intersect_dof_limits(r));
  EXPECT_EQ(r.dofs[0].lower, -0.5);
  EXPECT_EQ(r.dofs[0].upper, 0.5);
  // Fails if a second call narrows again (the reader and finalize_robot both call it).
  EXPECT_FALSE(intersect_dof_limits(r));
  EXPECT_EQ(r.dofs[0].lower, -0.5);
  EXPECT_EQ(r.dofs[0].upper, 0.5);
  r.joints[1].dep_b = 5;  // υ2 = 2x + 5 ∈ [−1, 1] needs x ∈ [−3, −2]: no x is left
  const std::optional<DofLimitFault> f = intersect_dof_limits(r);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->dof, 0);
  EXPECT_EQ(f->joint, 1);
}

// ---- tessellation ---------------------------------------------------------------------------

/// Closed and consistently oriented: every directed edge appears exactly once and its reverse
/// exactly once. Also returns the enclosed volume by the divergence theorem (positive iff the
/// triangles face outward).
double check_closed_and_volume(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> edges;
  double volume = 0;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    volume += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
  }
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " used " << n << " times";
    auto rev = edges.find({e.second, e.first});
    EXPECT_TRUE(rev != edges.end() && rev->second == 1) << "edge " << e.first << "-" << e.second << " has no twin";
  }
  return volume;
}

TEST(ModelTessellate, BoxIsClosedOutwardAndExact) {
  const TriangleMesh m = tessellate_box(Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(m.triangles.size(), 12u);
  // A box is represented exactly: volume to rounding.
  EXPECT_NEAR(check_closed_and_volume(m), 6.0, 1e-12);
}

/// The least distance of a face plane of a closed outward mesh from the origin, and whether
/// every vertex is on the inner side of every face plane (a convex mesh).
std::pair<double, bool> nearest_face_plane(const TriangleMesh& m) {
  double nearest = std::numeric_limits<double>::infinity();
  bool convex = true;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<size_t>(t[0])];
    const Eigen::Vector3d n = (m.vertices[static_cast<size_t>(t[1])] - a).cross(m.vertices[static_cast<size_t>(t[2])] - a).normalized();
    nearest = std::min(nearest, n.dot(a));
    for (const Eigen::Vector3d& v : m.vertices) convex = convex && n.dot(v - a) <= 1e-12;
  }
  return {nearest, convex};
}

TEST(ModelTessellate, CylinderIsClosedOutwardAndCircumscribed) {
  const int n = 24;
  const double r = 0.5;
  const TriangleMesh m = tessellate_cylinder(r, 2, n);
  // Circumscribed prism over a regular n-gon whose sides touch the circle: V = n·r²·tan(π/n)·h.
  EXPECT_NEAR(check_closed_and_volume(m), n * r * r * std::tan(M_PI / n) * 2, 1e-12);
  const auto [nearest, convex] = nearest_face_plane(m);
  EXPECT_TRUE(convex);
  EXPECT_NEAR(nearest, r, 1e-12);  // the side faces touch the cylinder; the caps are 1 away
  for (const auto& v : m.vertices) {
    const double rho = std::hypot(v.x(), v.y());
    if (rho > 0) {
      EXPECT_NEAR(rho, r / std::cos(M_PI / n), 1e-12);
    }
  }
}

TEST(ModelTessellate, SphereIsClosedOutwardAndCircumscribed) {
  const double r = 0.3, ball = 4.0 / 3.0 * M_PI * r * r * r;
  for (int n : {16, 64}) {
    const TriangleMesh m = tessellate_sphere(r, n);
    const double v = check_closed_and_volume(m);
    // A convex polyhedron whose nearest face plane is r from the centre contains the ball.
    const auto [nearest, convex] = nearest_face_plane(m);
    EXPECT_TRUE(convex) << n;
    EXPECT_NEAR(nearest, r, 1e-12) << n;
    EXPECT_GT(v, ball);
    // It reaches out by (π/n)²-small amounts: measured 5.08 % more volume and vertices 3.88 %
    // out at 16 segments, 0.32 % and 0.24 % at 64; the bounds leave a margin above those.
    EXPECT_LT(v, (n == 16 ? 1.06 : 1.004) * ball) << n << " segments";
    for (const auto& p : m.vertices) EXPECT_LT(p.norm(), (n == 16 ? 1.045 : 1.003) * r) << n;
  }
}

TEST(ModelTessellate, BadSizesAreRejected) {
  EXPECT_THROW(tessellate_box(Eigen::Vector3d(1, 0, 1)), InputError);
  EXPECT_THROW(tessellate_cylinder(-1, 1), InputError);
  EXPECT_THROW(tessellate_sphere(1, 2), InputError);
}

// ---- mass properties (Mirtich 1996) ---------------------------------------------------------

double relative_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).norm() / b.norm(); }

TEST(ModelMassProperties, BoxMatchesClosedForm) {
  // A box is represented exactly by its 12 triangles, so only rounding separates Mirtich's
  // integrals from the closed form: 1e-9 relative is far above that (~1e-15).
  const Eigen::Vector3d size(0.3, 0.5, 1.1);
  const double density = 2700;
  const MassProperties mp = mesh_mass_properties(tessellate_box(size), density);
  const double m = density * size.prod();
  EXPECT_NEAR(mp.mass, m, 1e-9 * m);
  EXPECT_LT(mp.centre_of_mass.norm(), 1e-9 * size.norm());
  const MassProperties ref = sample::solid_box_mass(m, size, Eigen::Vector3d::Zero());
  EXPECT_LT(relative_error(mp.inertia, ref.inertia), 1e-9);
}

TEST(ModelMassProperties, MovedAndTurnedBoxHasProductsOfInertia) {
  // The same box with its vertices rotated and shifted: the centre of mass moves with it and
  // the inertia about it becomes R·I·Rᵀ (non-zero products). Exact mesh: 1e-9 relative.
  const Eigen::Vector3d size(0.3, 0.5, 1.1);
  const Pose X = sample::translation(2, -1, 5) * Pose(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  TriangleMesh mesh = tessellate_box(size);
  for (auto& v : mesh.vertices) v = X * v;
  const MassProperties mp = mesh_mass_properties(mesh, 1000);
  const double m = 1000 * size.prod();
  EXPECT_NEAR(mp.mass, m, 1e-9 * m);
  EXPECT_LT((mp.centre_of_mass - X.translation()).norm(), 1e-9 * X.translation().norm());
  const Eigen::Matrix3d ref = X.linear() * sample::solid_box_mass(m, size, Eigen::Vector3d::Zero()).inertia * X.linear().transpose();
  EXPECT_GT(std::fabs(ref(0, 1)), 1e-3 * ref.norm());  // the test has products of inertia to get right
  EXPECT_LT(relative_error(mp.inertia, ref), 1e-9);
}

TEST(ModelMassProperties, TessellatedSphereWithinOnePercent) {
  // Inscribed 96-segment latitude-longitude sphere: the polyhedron loses volume (and radial
  // moment) of order (π/n)²; measured 0.18% in mass and 0.3% in inertia. 1% bounds both with
  // margin while still failing for a wrong formula (a factor, or a missing parallel-axis term).
  const double r = 0.25, density = 7800;
  const MassProperties mp = mesh_mass_properties(tessellate_sphere(r, 96), density);
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(mp.mass, m, 0.01 * m);
  EXPECT_LT(mp.centre_of_mass.norm(), 1e-9);  // symmetric mesh: only rounding
  const Eigen::Matrix3d ref = (2.0 / 5.0 * m * r * r) * Eigen::Matrix3d::Identity();
  EXPECT_LT(relative_error(mp.inertia, ref), 0.01);
}

TEST(ModelMassProperties, TessellatedCylinderWithinOnePercent) {
  // Inscribed 64-gon prism: area loss 1 − sin(2π/n)/(2π/n) ≈ 0.16%, and the polar moment loses
  // about twice that; 1% bounds both with margin.
  const double r = 0.1, h = 0.8, density = 1200;
  const MassProperties mp = mesh_mass_properties(tessellate_cylinder(r, h, 64), density);
  const double m = density * M_PI * r * r * h;
  EXPECT_NEAR(mp.mass, m, 0.01 * m);
  EXPECT_LT(mp.centre_of_mass.norm(), 1e-9);
  const double ixx = m * (3 * r * r + h * h) / 12, izz = m * r * r / 2;
  EXPECT_NEAR(mp.inertia(0, 0), ixx, 0.01 * ixx);
  EXPECT_NEAR(mp.inertia(1, 1), ixx, 0.01 * ixx);
  EXPECT_NEAR(mp.inertia(2, 2), izz, 0.01 * izz);
  EXPECT_LT(std::fabs(mp.inertia(0, 1)) + std::fabs(mp.inertia(0, 2)) + std::fabs(mp.inertia(1, 2)), 1e-9 * izz);
}

TEST(ModelMassProperties, InsideOutMeshIsRejected) {
  TriangleMesh mesh = tessellate_box(Eigen::Vector3d(1, 1, 1));
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  EXPECT_THROW(mesh_mass_properties(mesh, 1000), InputError);
  EXPECT_THROW(mesh_mass_properties(TriangleMesh{}, 1000), InputError);
}

TEST(ModelMassProperties, CombiningTwoHalvesGivesTheWhole) {
  // Two 0.5 × 1 × 1 boxes side by side along x make a 1 × 1 × 1 box: combining by the
  // parallel-axis theorem must reproduce the closed form (exact arithmetic but for rounding).
  const Eigen::Vector3d half(0.5, 1, 1);
  const MassProperties h = sample::solid_box_mass(1, half, Eigen::Vector3d::Zero());
  // The second half is turned by 180° about z: a symmetric box, so nothing changes but the pose
  // is exercised.
  const MassProperties whole = combine_mass_properties(
      {h, h}, {sample::translation(-0.25, 0, 0), sample::translation(0.25, 0, 0) * sample::rot_z(M_PI)});
  const MassProperties ref = sample::solid_box_mass(2, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(whole.mass, 2);
  EXPECT_LT(whole.centre_of_mass.norm(), 1e-15);
  EXPECT_LT(relative_error(whole.inertia, ref.inertia), 1e-12);
  EXPECT_THROW(combine_mass_properties({h}, {}), InputError);
}

TEST(ModelMassProperties, CombiningMovesTheCentreOfMass) {
  // Point-like masses 1 kg at x = 0 and 3 kg at x = 1 (zero own inertia): com 0.75; inertia
  // about the com Σ m·d² for the y and z axes = 1·0.75² + 3·0.25² = 0.75.
  MassProperties a, b;
  a.mass = 1;
  b.mass = 3;
  const MassProperties c = combine_mass_properties({a, b}, {Pose::Identity(), sample::translation(1, 0, 0)});
  EXPECT_DOUBLE_EQ(c.centre_of_mass.x(), 0.75);
  EXPECT_NEAR(c.inertia(1, 1), 0.75, 1e-15);
  EXPECT_NEAR(c.inertia(2, 2), 0.75, 1e-15);
  EXPECT_NEAR(c.inertia(0, 0), 0, 1e-15);
}

// ---- obstacle motions (section 4.2) ---------------------------------------------------------

/// Poses from formulas are compositions of a few libm calls: 1e-12 is rounding-level slack.
void expect_pose_near(const Pose& a, const Pose& b, double tol = 1e-12) {
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tol) << "\n" << a.matrix() << "\nvs\n" << b.matrix();
}

TEST(ModelMotion, StaticMotionIsConstant) {
  const Pose X = sample::translation(1, 2, 3) * sample::rot_z(0.3);
  const auto m = make_static_motion(X);
  EXPECT_TRUE(m->is_static());
  expect_pose_near(m->pose(-5), X);
  expect_pose_near(m->pose(1e6), X);
}

TEST(ModelMotion, FormulaPoseMatchesTheFormulaWithUnits) {
  // Written in centimetres and degrees.
  const auto m = make_formula_motion({"50*t", "10*sin(t)", "", "90*t", "pi", "2"}, 0.01, M_PI / 180, 0, "scene.xml", 3);
  EXPECT_FALSE(m->is_static());
  for (double t : {0.0, 0.7, 2.5, -1.0}) {
    PoseCoordinates c;
    c.x = 0.5 * t;
    c.y = 0.1 * std::sin(t);
    c.z = 0;
    c.yaw = M_PI / 2 * t;
    c.pitch = M_PI * M_PI / 180;  // "pi" degrees
    c.roll = 2 * M_PI / 180;
    expect_pose_near(m->pose(t), to_pose(c));
  }
}

TEST(ModelMotion, ConstantFormulasAreStatic) {
  const auto m = make_formula_motion({"1", "2", "3", "0", "0", "pi/2"}, 1, 1, 0, "scene.xml", 3);
  EXPECT_TRUE(m->is_static());
}

TEST(ModelMotion, PeriodicFormulaRepeats) {
  // x(t) = t·(4 − t) returns to 0 at t = 4.
  const auto m = make_formula_motion({"t*(4-t)", "0", "0", "0", "0", "0"}, 1, 1, 4, "scene.xml", 3);
  // Wrapping subtracts a multiple of the period: rounding of t − 4k, well under 1e-12 here.
  expect_pose_near(m->pose(5), m->pose(1));
  expect_pose_near(m->pose(9.5), m->pose(1.5));
  expect_pose_near(m->pose(-1), m->pose(3));
  EXPECT_NEAR(m->pose(5).translation().x(), 3, 1e-12);
}

TEST(ModelMotion, PeriodicFormulaThatJumpsIsRejected) {
  EXPECT_THROW(make_formula_motion({"t", "0", "0", "0", "0", "0"}, 1, 1, 2, "scene.xml", 3), InputError);
  // Turning by a full revolution per period is continuous as a pose, even though yaw is not.
  EXPECT_NO_THROW(make_formula_motion({"0", "0", "0", "2*pi*t", "0", "0"}, 1, 1, 1, "scene.xml", 3));
}

TEST(ModelMotion, UnknownNameIsRejectedWithFileLineAndName) {
  try {
    make_formula_motion({"t", "t + speed*2", "0", "0", "0", "0"}, 1, 1, 0, "scene.xml", 12);
    FAIL() << "unknown name accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scene.xml");
    EXPECT_EQ(e.line(), 12);
    EXPECT_NE(e.message().find("'speed'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("'y'"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("scene.xml:12: ", 0), 0u) << e.what();
  }
}

TEST(ModelMotion, MalformedFormulasAreRejected) {
  EXPECT_THROW(make_formula_motion({"sin(t", "0", "0", "0", "0", "0"}, 1, 1, 0, "s.xml", 1), InputError);
  EXPECT_THROW(make_formula_motion({"t=3", "0", "0", "0", "0", "0"}, 1, 1, 0, "s.xml", 1), InputError);
  EXPECT_THROW(make_formula_motion({"1, 2", "0", "0", "0", "0", "0"}, 1, 1, 0, "s.xml", 1), InputError);
  EXPECT_THROW(make_formula_motion({"1/t", "0", "0", "0", "0", "0"}, 1, 1, 0, "s.xml", 1), InputError);
  EXPECT_THROW(make_formula_motion({"t", "0", "0", "0", "0", "0"}, 1, 1, -1, "s.xml", 1), InputError);
  // Comparisons are not assignments.
  EXPECT_NO_THROW(make_formula_motion({"t<=1 ? t : 1", "t>=2", "t==1", "t!=1", "0", "0"}, 1, 1, 0, "s.xml", 1));
}

TEST(ModelMotion, FormulaMotionIsSafeToCallConcurrently) {
  // Several threads evaluating one motion must each get the pose of their own t (a shared
  // parser variable would mix them up). The serial results are the reference: equal bit for bit.
  const auto m = make_formula_motion({"sin(t)", "cos(2*t)", "t/10", "t", "0.1*t", "-t"}, 1, 1, 0, "s.xml", 1);
  const int n = 2000;
  std::vector<Pose> serial(n);
  for (int i = 0; i < n; ++i) serial[i] = m->pose(0.01 * i);
  std::vector<std::vector<Pose>> results(4, std::vector<Pose>(n));
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int r = 0; r < n; ++r) {
        const int i = (r * 7 + k * 13) % n;
        results[k][i] = m->pose(0.01 * i);
      }
    });
  for (auto& th : threads) th.join();
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < n; ++i) ASSERT_TRUE(results[k][i].matrix() == serial[i].matrix()) << "thread " << k << " t " << 0.01 * i;
}

std::vector<Keyframe> sample_keyframes() {
  std::vector<Keyframe> k(3);
  k[0].t = 1;
  k[1].t = 3;
  k[1].pose.x = 2;
  k[1].pose.yaw = 1;
  k[2].t = 4;
  k[2].pose.x = 2;
  k[2].pose.y = 3;
  k[2].pose.yaw = 1;
  return k;
}

TEST(ModelMotion, KeyframesInterpolateLinearlyAndHold) {
  const auto m = make_keyframe_motion(sample_keyframes(), 0);
  EXPECT_FALSE(m->is_static());
  PoseCoordinates c;
  expect_pose_near(m->pose(0), to_pose(c));  // held before the first
  c.x = 1;
  c.yaw = 0.5;
  expect_pose_near(m->pose(2), to_pose(c));  // half way through the first piece
  c.x = 2;
  c.yaw = 1;
  c.y = 0.75;
  expect_pose_near(m->pose(3.25), to_pose(c));
  c.y = 3;
  expect_pose_near(m->pose(10), to_pose(c));  // held after the last
}

TEST(ModelMotion, PeriodicKeyframesRepeat) {
  std::vector<Keyframe> k(3);
  k[0].t = 0;
  k[1].t = 1;
  k[1].pose.z = 0.5;
  k[2].t = 2;
  const auto m = make_keyframe_motion(k, 3);  // rests at the start pose during [2, 3)
  expect_pose_near(m->pose(3.5), m->pose(0.5));
  expect_pose_near(m->pose(-2.5), m->pose(0.5));
  EXPECT_NEAR(m->pose(7).translation().z(), 0.5, 1e-12);
  EXPECT_NEAR(m->pose(5.5).translation().z(), 0, 1e-12);
}

TEST(ModelMotion, BadKeyframesAreRejected) {
  std::vector<Keyframe> k = sample_keyframes();
  EXPECT_THROW(make_keyframe_motion(k, 10), InputError);  // ends elsewhere than it starts: jumps each period
  EXPECT_THROW(make_keyframe_motion(k, 3), InputError);   // keyframe after the period
  k[1].t = 1;
  EXPECT_THROW(make_keyframe_motion(k, 0), InputError);   // not strictly increasing
  EXPECT_THROW(make_keyframe_motion({}, 0), InputError);
}

TEST(ModelMotion, KeyframeSigmaTranslationIsExact) {
  // Pieces: (0,0,0) → (2,0,0) in 2 s: 1 m/s; → (2,3,0) in 1 s: 3 m/s. Angular: yaw 1 rad in 2 s.
  const MaxSpeed s = keyframe_max_speed(sample_keyframes());
  EXPECT_DOUBLE_EQ(s.translational, 3);
  EXPECT_DOUBLE_EQ(s.rotational, 0.5);
}

TEST(ModelMotion, KeyframeSigmaRotationIsTheTrueMaximum) {
  // Yaw, pitch and roll change together and pitch crosses −90°, where ‖ω‖ is largest
  // (ω² = ψ̇² + θ̇² + φ̇² − 2ψ̇φ̇·sin θ, ψ̇φ̇ > 0). Dense sampling must approach σ from below:
  // every finite-difference speed is an average of ‖ω‖ over its interval (≤ σ), and with 20000
  // intervals the peak is resolved to well within 1e-4 relative (‖ω‖ is smooth there).
  std::vector<Keyframe> k(2);
  k[0].t = 0;
  k[0].pose.pitch = -2.0;
  k[1].t = 2;
  k[1].pose.yaw = 3;
  k[1].pose.pitch = 0.0;
  k[1].pose.roll = 2;
  const MaxSpeed s = keyframe_max_speed(k);
  const double exact = std::sqrt(1.5 * 1.5 + 1.0 + 1.0 + 2 * 1.5 * 1.0);  // sin θ = −1 at θ = −π/2
  EXPECT_NEAR(s.rotational, exact, 1e-12);
  const auto m = make_keyframe_motion(k, 0);
  const MaxSpeed sampled = sampled_max_speed(*m, 0, 2, 20000);
  EXPECT_LE(sampled.rotational, s.rotational * (1 + 1e-12));
  EXPECT_GT(sampled.rotational, s.rotational * (1 - 1e-4));
  // The simple bound |ψ̇| + |θ̇| + |φ̇| = 3.5 would be looser than the exact √7.25 ≈ 2.693.
  EXPECT_LT(s.rotational, 3.5);
}

TEST(ModelMotion, SampledSpeedOfAFormula) {
  // x = 2t, yaw = 0.1t: exactly 2 m/s and 0.1 rad/s at every interval (up to rounding).
  const auto m = make_formula_motion({"2*t", "0", "0", "0.1*t", "0", "0"}, 1, 1, 0, "s.xml", 1);
  const MaxSpeed s = sampled_max_speed(*m, 0, 10, 100);
  EXPECT_NEAR(s.translational, 2, 1e-9);
  EXPECT_NEAR(s.rotational, 0.1, 1e-9);
  EXPECT_THROW(sampled_max_speed(*m, 1, 1, 10), InputError);
}

// ---- DH -------------------------------------------------------------------------------------

TEST(ModelDh, CraigOrderIsRotXTransXTransZRotZ) {
  const double a = 0.3, alpha = M_PI / 2, d = 0.2, theta = M_PI / 2;
  const Pose X = dh_origin(a, alpha, d, theta);
  // Origin: Rot_x(α)·(a, 0, d) = (a, −d, 0) for α = 90° (Rot_x(90°) maps z to −y).
  EXPECT_NEAR((X.translation() - Eigen::Vector3d(a, -d, 0)).norm(), 0, 1e-15);
  // Axes: x' = Rot_x(α)·Rot_z(θ)·x = Rot_x(α)·y = z; z' = Rot_x(α)·z = −y.
  EXPECT_NEAR((X.linear().col(0) - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((X.linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-15);
}

}  // namespace
}  // namespace tvplan
