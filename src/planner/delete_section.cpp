// tvplan — deleteSection() of section 8.2.3 (see add_section.h).
#include "planner/add_section.h"
#include "planner/move_section.h"

namespace tvplan {

bool delete_section(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s) {
  const int m = to.num_sections();
  if (m < 2) return false;
  const int d = (s + 1 == m) ? s : s + 1;
  BasePointTrajectory bp = to.bp;
  if (!delete_base_point(bp, d)) return false;
  RatedTrajectory tt = ctx.evaluator.derive_structural(to, std::move(bp), d, -1);
  return readjust_and_accept(ctx, tn, to, std::move(tt));
}

}  // namespace tvplan
