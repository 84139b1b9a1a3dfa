// tvplan — moveInterval() of section 8.2.1 and the re-adjustment after addSection and
// deleteSection (see move_section.h).
#include "planner/move.h"
#include "planner/move_section.h"

namespace tvplan {

// Only the worst section escalates its steps fully; the neighbours, which readjust, escalate
// once (to 2λ'), since a stuck neighbour would otherwise cost several scans of the list. (The
// OCR's loops start at i − 1 and i + 1; the prose — "then those sections immediately to the
// left and to the right of the worst section" — says s − 1 and s + 1.)
bool move_interval(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int first, int last) {
  ctx.list = generate_list(ctx);
  RatedTrajectory cur = to;
  RatedTrajectory next;
  int s = ctx.order.max_rating(cur);
  bool moved_any = false;
  bool moved_one = true;
  while (moved_one && s >= first && s <= last) {
    moved_one = move_section(ctx, next, cur, s, true);
    if (moved_one) cur = next;
    bool moved = moved_one;
    for (int q = s - 1; q >= first && moved; --q) {
      moved = move_section(ctx, next, cur, q, false);
      if (moved) cur = next;
    }
    moved = moved_one;
    for (int q = s + 1; q <= last && moved; ++q) {
      moved = move_section(ctx, next, cur, q, false);
      if (moved) cur = next;
    }
    if (moved_one) {
      moved_any = true;
      s = ctx.order.max_rating(cur);
    }
  }
  tn = std::move(cur);
  return moved_any;
}

bool readjust_and_accept(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, RatedTrajectory tt) {
  if (tt.partial) return false;  // cut by the termination condition
  RatedTrajectory ts;
  if (ctx.order.zero(tt))
    ts = std::move(tt);
  else
    move_interval(ctx, ts, tt, 0, tt.num_sections() - 1);
  if (!ctx.order.smaller_whole(ts, to)) return false;
  tn = std::move(ts);
  return true;
}

}  // namespace tvplan
