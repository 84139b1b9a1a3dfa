// tvplan — checking a robot tree and computing its topology (dissertation section 4.1).
//
// The dissertation describes the robot as a rooted directed tree of links (Def. 4.1) given by
// a Boolean matrix B (b_ij true iff link j follows link i through one joint), closes it
// transitively (Def. 4.5: B* = I ∨ B ∨ B² ∨ … ∨ B^(n-1)) and derives the sets of previous and
// next joints from B* (Def. 4.8–4.10). With dependent joints (Def. 4.6: joint j follows
// configuration dimension d(j) through f_j(x) = a_j·x + b_j) it modifies the closure
// (Def. 4.11: (B̂*)_ij = ∨_{l: d(l) = d(i)} (B*)_lj), so that a joint "moves" everything any
// joint of its dimension moves. The OCR of those definitions is garbled; the reading above is
// the one consistent with the worked soft-gripper example (lines ~1750–1790).
#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>

#include "model/build.h"

namespace tvplan {
namespace {

std::string joint_label(const Joint& j, int index) {
  return j.name.empty() ? "joint #" + std::to_string(index) : "joint '" + j.name + "'";
}
std::string link_label(const Link& l, int index) {
  return l.name.empty() ? "link #" + std::to_string(index) : "link '" + l.name + "'";
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void check_joint_values(const RobotModel& robot, const std::string& file) {
  for (int j = 0; j < robot.num_joints(); ++j) {
    const Joint& jt = robot.joints[j];
    const std::string who = joint_label(jt, j);
    if (std::isnan(jt.lower) || std::isnan(jt.upper) || jt.lower > jt.upper)
      throw InputError(file, jt.source_line,
                       who + ": lower limit " + number(jt.lower) + " is greater than upper limit " + number(jt.upper));
    if (!(jt.max_effort >= 0))
      throw InputError(file, jt.source_line, who + ": maximum effort " + number(jt.max_effort) + " is negative");
    if (!(jt.max_velocity >= 0))
      throw InputError(file, jt.source_line, who + ": maximum velocity " + number(jt.max_velocity) + " is negative");
    if (!(jt.max_acceleration >= 0))
      throw InputError(file, jt.source_line,
                       who + ": maximum acceleration " + number(jt.max_acceleration) + " is negative");
    if (!std::isfinite(jt.dep_a) || jt.dep_a == 0 || !std::isfinite(jt.dep_b))
      throw InputError(file, jt.source_line,
                       who + ": dependency f(x) = a·x + b needs a finite non-zero a and a finite b (a = " +
                           number(jt.dep_a) + ", b = " + number(jt.dep_b) + ")");
    if (!jt.X_PJ.matrix().allFinite())
      throw InputError(file, jt.source_line, who + ": origin transform is not finite");
  }
  for (int l = 0; l < robot.num_links(); ++l) {
    const Link& lk = robot.links[l];
    if (!(lk.mass.mass >= 0) || !std::isfinite(lk.mass.mass))
      throw InputError(file, lk.source_line, link_label(lk, l) + ": mass " + number(lk.mass.mass) + " is not a finite non-negative value");
    if (!lk.mass.inertia.allFinite() || !lk.mass.centre_of_mass.allFinite())
      throw InputError(file, lk.source_line, link_label(lk, l) + ": inertia or centre of mass is not finite");
  }
}

/// The first fault among the joints' ends, in index order, with links' parent_joint and
/// child_joints filled in up to it.
std::optional<TreeFault> link_joint_ends(RobotModel& robot) {
  const int nl = robot.num_links();
  for (Link& l : robot.links) {
    l.parent_joint = -1;
    l.child_joints.clear();
  }
  for (int j = 0; j < robot.num_joints(); ++j) {
    const Joint& jt = robot.joints[j];
    if (jt.parent_link < 0 || jt.parent_link >= nl) return TreeFault{TreeFault::Kind::UnknownParent, j, -1, -1, {}};
    if (jt.child_link < 0 || jt.child_link >= nl) return TreeFault{TreeFault::Kind::UnknownChild, j, -1, -1, {}};
    if (jt.child_link == jt.parent_link) return TreeFault{TreeFault::Kind::SelfLoop, j, jt.child_link, -1, {}};
    if (jt.child_link == 0) return TreeFault{TreeFault::Kind::BaseAsChild, j, 0, -1, {}};
    Link& child = robot.links[jt.child_link];
    if (child.parent_joint >= 0) return TreeFault{TreeFault::Kind::TwoParents, j, jt.child_link, child.parent_joint, {}};
    child.parent_joint = j;
    robot.links[jt.parent_link].child_joints.push_back(j);
  }
  return std::nullopt;
}

/// Breadth-first from the base: joint_order lists parents before children. A link that has a
/// parent but is not reached lies on a cycle or below one (its ancestors never lead to the base).
std::optional<TreeFault> order_joints(RobotModel& robot) {
  const int nl = robot.num_links();
  std::vector<bool> reached(nl, false);
  reached[0] = true;
  std::vector<int>& order = robot.topology.joint_order;
  order.clear();
  std::queue<int> pending;
  pending.push(0);
  while (!pending.empty()) {
    const int l = pending.front();
    pending.pop();
    for (int j : robot.links[l].child_joints) {
      const int c = robot.joints[j].child_link;
      if (reached[c]) continue;  // cannot happen with one parent each, kept as a guard
      reached[c] = true;
      order.push_back(j);
      pending.push(c);
    }
  }
  for (int l = 1; l < nl; ++l) {
    if (reached[l]) continue;
    TreeFault fault{TreeFault::Kind::Cycle, robot.links[l].parent_joint, l, -1, {}};
    for (int at = l; std::find(fault.path.begin(), fault.path.end(), at) == fault.path.end();
         at = robot.joints[robot.links[at].parent_joint].parent_link)
      fault.path.push_back(at);
    return fault;
  }
  return std::nullopt;
}

/// Assigns dimensions and primary joints, then the dimension limits implied by every joint that
/// follows a dimension (intersect_dof_limits).
void complete_dofs(RobotModel& robot, const std::string& file) {
  // A joint without a dimension becomes the primary joint of a new dimension of its own.
  for (int j : robot.topology.joint_order) {
    Joint& jt = robot.joints[j];
    if (jt.dof >= 0) continue;
    jt.dof = robot.num_dofs();
    Dof d;
    d.name = jt.name;
    d.primary_joint = j;
    robot.dofs.push_back(d);
  }
  const int nd = robot.num_dofs();
  std::vector<std::vector<int>> members(nd);
  for (int j : robot.topology.joint_order) {
    const Joint& jt = robot.joints[j];
    if (jt.dof >= nd)
      throw InputError(file, jt.source_line,
                       joint_label(jt, j) + ": configuration dimension " + std::to_string(jt.dof) + " does not exist (robot has " +
                           std::to_string(nd) + ")");
    members[jt.dof].push_back(j);
  }
  for (int i = 0; i < nd; ++i) {
    Dof& d = robot.dofs[i];
    if (members[i].empty())
      throw InputError(file, robot.source_line, "configuration dimension " + std::to_string(i) + " ('" + d.name + "') is followed by no joint");
    if (d.primary_joint >= 0) {
      if (d.primary_joint >= robot.num_joints() || robot.joints[d.primary_joint].dof != i)
        throw InputError(file, robot.source_line,
                         "configuration dimension " + std::to_string(i) + " ('" + d.name + "'): primary joint does not follow it");
    } else {
      // The first (nearest the base) joint with the identity dependency, else the first joint.
      d.primary_joint = members[i].front();
      for (int j : members[i])
        if (robot.joints[j].dep_a == 1 && robot.joints[j].dep_b == 0) {
          d.primary_joint = j;
          break;
        }
    }
    if (d.name.empty()) d.name = robot.joints[d.primary_joint].name;
    if (std::isnan(d.lower) || std::isnan(d.upper) || d.lower > d.upper)
      throw InputError(file, robot.source_line, "configuration dimension '" + d.name + "': lower limit is greater than upper limit");
  }
  if (const std::optional<DofLimitFault> fault = intersect_dof_limits(robot)) {
    const Dof& d = robot.dofs[fault->dof];
    const Joint& jt = robot.joints[members[fault->dof].back()];
    throw InputError(file, jt.source_line,
                     "configuration dimension '" + d.name + "': the limits of its joints leave no valid value (implied range [" +
                         number(d.lower) + ", " + number(d.upper) + "])");
  }
}

void compute_topology(RobotModel& robot) {
  const int nj = robot.num_joints(), nd = robot.num_dofs();
  // Joint j lies on the path from the base to joint i iff j's child link reaches i's parent
  // link in the closure B* of B (Def. 4.5, 4.8); never for j = i (the tree is acyclic). In a
  // tree that path is the chain of parent joints from i's parent link up to the base, so one
  // walk per joint gives row i of `previous` without forming B*: O(joints · depth), at most
  // quadratic, where closing B would be cubic.
  Topology& T = robot.topology;
  T.previous.assign(nj, std::vector<bool>(nj, false));
  T.next.assign(nj, std::vector<bool>(nj, false));
  // Modified closure (Def. 4.11) lifted to dimensions: dimension l moves dimension k when a
  // joint of l precedes a joint of k. The diagonal is true only when one joint of a dimension
  // moves another joint of the same dimension (e.g. the soft gripper).
  T.dof_previous.assign(nd, std::vector<bool>(nd, false));
  for (int i = 0; i < nj; ++i)
    for (int at = robot.joints[i].parent_link; at != 0;) {
      const int j = robot.links[at].parent_joint;
      T.previous[i][j] = true;
      T.next[j][i] = true;
      T.dof_previous[robot.joints[i].dof][robot.joints[j].dof] = true;
      at = robot.joints[j].parent_link;
    }

  // Bottom-up order of dimensions: "the first joint of the dependent joints gives the position
  // in the bottom-up or top-down sequence" (section 8.2, line ~5651). joint_order is
  // breadth-first, so the first joint met is the one nearest the base.
  T.dof_order_bottom_up.clear();
  std::vector<bool> seen(nd, false);
  for (int j : T.joint_order) {
    const int d = robot.joints[j].dof;
    if (!seen[d]) {
      seen[d] = true;
      T.dof_order_bottom_up.push_back(d);
    }
  }
}

}  // namespace

std::optional<TreeFault> link_tree(RobotModel& robot) {
  if (robot.links.empty()) return TreeFault{TreeFault::Kind::NoLinks, -1, -1, -1, {}};
  if (std::optional<TreeFault> fault = link_joint_ends(robot)) return fault;
  for (int l = 1; l < robot.num_links(); ++l)
    if (robot.links[l].parent_joint < 0) return TreeFault{TreeFault::Kind::NoParent, -1, l, -1, {}};
  return order_joints(robot);
}

InputError tree_error(const RobotModel& robot, const TreeFault& fault, const std::string& file) {
  const auto joint = [&]() -> const Joint& { return robot.joints[fault.joint]; };
  const auto link = [&](int l) { return link_label(robot.links[l], l); };
  const std::string who = fault.joint >= 0 ? joint_label(joint(), fault.joint) : "";
  switch (fault.kind) {
    case TreeFault::Kind::NoLinks: return InputError(file, robot.source_line, "robot '" + robot.name + "' has no links");
    case TreeFault::Kind::UnknownParent:
      return InputError(file, joint().source_line, who + ": unknown parent link (index " + std::to_string(joint().parent_link) + ")");
    case TreeFault::Kind::UnknownChild:
      return InputError(file, joint().source_line, who + ": unknown child link (index " + std::to_string(joint().child_link) + ")");
    case TreeFault::Kind::SelfLoop:
      return InputError(file, joint().source_line, who + ": connects " + link(fault.link) + " to itself (cycle)");
    case TreeFault::Kind::BaseAsChild:
      return InputError(file, joint().source_line, who + ": the base " + link(0) + " cannot be a child");
    case TreeFault::Kind::TwoParents:
      return InputError(file, joint().source_line,
                        link(fault.link) + " has two parents: " +
                            joint_label(robot.joints[fault.first_parent], fault.first_parent) + " and " + who);
    case TreeFault::Kind::NoParent:
      return InputError(file, robot.links[fault.link].source_line, link(fault.link) + " is not connected to the robot by any joint");
    case TreeFault::Kind::Cycle:
      return InputError(file, joint().source_line,
                        link(fault.link) + " lies on a cycle of joints and is not reachable from the base " + link(0));
  }
  return InputError(file, robot.source_line, "robot '" + robot.name + "': bad tree");
}

std::optional<DofLimitFault> intersect_dof_limits(RobotModel& robot) {
  std::optional<DofLimitFault> fault;
  for (int i = 0; i < robot.num_dofs(); ++i) {
    Dof& d = robot.dofs[i];
    for (int j = 0; j < robot.num_joints(); ++j) {
      const Joint& jt = robot.joints[j];
      if (jt.dof != i) continue;
      // Invert υ = a·x + b at both limits; a < 0 swaps them. ±∞ stays ±∞ (a is finite, non-zero).
      double lo = (jt.lower - jt.dep_b) / jt.dep_a;
      double hi = (jt.upper - jt.dep_b) / jt.dep_a;
      if (jt.dep_a < 0) std::swap(lo, hi);
      d.lower = std::max(d.lower, lo);
      d.upper = std::min(d.upper, hi);
      const double abs_a = std::fabs(jt.dep_a);
      d.max_velocity = std::min(d.max_velocity, jt.max_velocity / abs_a);
      d.max_acceleration = std::min(d.max_acceleration, jt.max_acceleration / abs_a);
      if (d.lower > d.upper && !fault) fault = DofLimitFault{i, j};
    }
  }
  return fault;
}

void finalize_robot(RobotModel& robot, const std::string& file) {
  check_joint_values(robot, file);
  if (const std::optional<TreeFault> fault = link_tree(robot)) throw tree_error(robot, *fault, file);
  complete_dofs(robot, file);
  compute_topology(robot);

  for (auto& p : robot.self_collision_excluded) {
    if (p.first > p.second) std::swap(p.first, p.second);
    if (p.first < 0 || p.second >= robot.num_links())
      throw InputError(file, robot.source_line, "self-collision exclusion names an unknown link");
  }
  for (const Joint& jt : robot.joints)
    robot.self_collision_excluded.emplace_back(std::min(jt.parent_link, jt.child_link), std::max(jt.parent_link, jt.child_link));
  std::sort(robot.self_collision_excluded.begin(), robot.self_collision_excluded.end());
  robot.self_collision_excluded.erase(std::unique(robot.self_collision_excluded.begin(), robot.self_collision_excluded.end()),
                                      robot.self_collision_excluded.end());
}

// Craig's modified DH: the joint frame follows the previous link frame by Rot_x(α)·Trans_x(a)
// ·Trans_z(d)·Rot_z(θ_offset); the joint variable then acts about/along the new z axis
// (section 4.1.1: iD_j is "the Denavit–Hartenberg notation of a joint in zero position").
Pose dh_origin(double a, double alpha, double d, double theta_offset) {
  Pose X = Pose::Identity();
  X.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  X.translate(Eigen::Vector3d(a, 0, d));
  X.rotate(Eigen::AngleAxisd(theta_offset, Eigen::Vector3d::UnitZ()));
  return X;
}

}  // namespace tvplan
