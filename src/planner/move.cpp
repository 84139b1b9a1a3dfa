// tvplan — generateList() and move() of section 8.2.1 (see move.h).
#include "planner/move.h"

#include <algorithm>

namespace tvplan {

std::vector<MoveTuple> generate_list(SearchContext& ctx) {
  const int n = ctx.n;
  std::vector<int> order = ctx.robot.topology.dof_order_bottom_up;
  if (static_cast<int>(order.size()) != n) {
    order.resize(n);
    for (int j = 0; j < n; ++j) order[j] = j;
  }
  if (ctx.list_order == SearchStrategy::TopDown) std::reverse(order.begin(), order.end());
  order.push_back(n);
  if (ctx.parameters.random_start && ctx.first) {
    const int start = static_cast<int>(ctx.random.next() % static_cast<std::uint64_t>(order.size()));
    std::rotate(order.begin(), order.begin() + start, order.end());
  }
  // The order of the 8 tuples within a dimension is not given; we try shifting the whole
  // section first, then one end, then tilting it.
  static const int kTuples[8][2] = {{1, 1}, {-1, -1}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, -1}, {-1, 1}};
  std::vector<MoveTuple> list;
  for (int dim : order)
    for (const auto& t : kTuples) list.push_back(MoveTuple{dim, t[0], t[1]});
  return list;
}

void move_to_front(std::vector<MoveTuple>& list, int dim) {
  std::stable_partition(list.begin(), list.end(), [dim](const MoveTuple& t) { return t.dim == dim; });
}

bool move(const SearchContext& ctx, const BasePointTrajectory& from, int s, const MoveTuple& mt, double scale,
          BasePointTrajectory& to, std::vector<int>& changed) {
  const int m = from.num_sections();
  if ((s == 0 && mt.dp != 0) || (s + 1 == m && mt.dn != 0)) return false;
  const double dp = mt.dp * ctx.step[mt.dim] * scale;
  const double dn = mt.dn * ctx.step[mt.dim] * scale;
  to = from;
  if (mt.dim < ctx.n) {
    const Dof& dof = ctx.robot.dofs[mt.dim];
    Eigen::VectorXd& qp = to.points[s].q;
    Eigen::VectorXd& qn = to.points[s + 1].q;
    if (mt.dp != 0) qp[mt.dim] = std::clamp(qp[mt.dim] + dp, dof.lower, dof.upper);
    if (mt.dn != 0) qn[mt.dim] = std::clamp(qn[mt.dim] + dn, dof.lower, dof.upper);
  } else if (!shift_section_times(to, s, dp, dn, ctx.parameters.time_distance)) {
    return false;
  }
  changed.clear();
  if (!same_point(to.points[s], from.points[s])) changed.push_back(s);
  if (!same_point(to.points[s + 1], from.points[s + 1])) changed.push_back(s + 1);
  return !changed.empty();
}

std::pair<int, int> compare_range(const RatedTrajectory& r, int s) {
  int a = r.num_sections(), b = -1;
  for (int k : {s, s + 1}) {
    if (k == 0 || k == r.num_sections()) continue;
    const auto range = r.exact->affected_sections(k);
    a = std::min(a, range.first);
    b = std::max(b, range.second);
  }
  return {std::max(a, 0), std::min(b, r.num_sections() - 1)};
}

}  // namespace tvplan
