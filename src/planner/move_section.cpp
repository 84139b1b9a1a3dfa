// tvplan — moveSection() of section 8.2.1 (see move_section.h), with the speculative rating of
// later tuples' first steps on helper threads (PlanOptions::helper_raters).
//
// (The OCR's test "if (first ∧ moved)" must mean "this tuple improved": `moved` is always false
// when its loop ends.)
#include <cmath>
#include <memory>
#include <optional>
#include <unordered_map>

#include "planner/move.h"
#include "planner/move_section.h"
#include "planner/section_share.h"

namespace tvplan {

namespace {

/// A moved trajectory rated ahead of the scan, with statistics.moves when it was rated (which
/// tells whether ts has changed since).
struct Prefetched {
  RatedTrajectory rated;
  long long moves;
};
/// Moved trajectories rated ahead of the scan, by index into the move list.
using Prefetch = std::unordered_map<size_t, Prefetched>;

/// The first steps of the possible tuples e, e+1, … of the list from anchor ta, rated against
/// ts on every thread in list order until the earliest accepted one is known: the sequential
/// scan stops there too, and every tuple before it has been taken. Entries after an accepted
/// one are cancelled (RatingBound::cancel) and dropped. Returns tuple e's rating; the others
/// go to `prefetch`. `bp`/`changed` are tuple e's move.
std::optional<RatedTrajectory> rate_ahead(SearchContext& ctx, Prefetch& prefetch, const RatedTrajectory& ta,
                                          const RatedTrajectory& ts, int s, std::pair<int, int> range, double scale0,
                                          size_t e, BasePointTrajectory bp, std::vector<int> changed, const Ceiling& c) {
  std::vector<size_t> index{e};
  std::vector<BasePointTrajectory> moved{std::move(bp)};
  std::vector<std::vector<int>> moved_points{changed};
  for (size_t f = e + 1; f < ctx.list.size(); ++f) {
    if (prefetch.count(f) || !move(ctx, ta.bp, s, ctx.list[f], scale0, bp, changed)) continue;
    index.push_back(f);
    moved.push_back(bp);
    moved_points.push_back(changed);
  }
  const size_t n = index.size();
  std::vector<std::optional<RatedTrajectory>> out(n);
  std::atomic<bool> decided{false};
  std::atomic<size_t> earliest{n};  // the earliest accepted entry found so far
  // unneeded[i]: entry i comes after an accepted one. halt[i]: its rating's cancel, set then
  // and by its own rejection (Ceiling::cancel). shares[i]: its sections, offered to the other
  // threads while it is in its full phase (SectionShare).
  std::unique_ptr<std::atomic<bool>[]> unneeded(new std::atomic<bool>[n]), halt(new std::atomic<bool>[n]);
  for (size_t i = 0; i < n; ++i) unneeded[i] = halt[i] = false;
  std::unique_ptr<SectionShare[]> shares(new SectionShare[n]);
  std::atomic<long long> dropped{0};
  ctx.evaluator.for_each_index(n, kMainThread, decided, [&](size_t i, const Worker& w) {
    if (i > earliest) return;
    Ceiling ci = c;
    ci.cancel = &halt[i];
    if (ctx.options.share_sections) ci.share = &shares[i];
    out[i] = ctx.evaluator.derive(ta, moved[i], moved_points[i], ci, w);
    if (unneeded[i]) {
      out[i].reset();
      ++dropped;
    } else if (!out[i]->partial && ctx.order.smaller_on(*out[i], ts, range)) {
      for (size_t k = earliest; i < k && !earliest.compare_exchange_weak(k, i);) {
      }
      for (size_t k = i + 1; k < n; ++k) unneeded[k] = halt[k] = true;
      decided = true;
    }
    // Before a later entry: help those still being rated up to the earliest accepted one.
    // They are needed whatever is decided, and the batch ends only once they are.
    for (size_t j = 0; j < n && j <= earliest && ctx.options.share_sections; ++j)
      if (j != i) shares[j].help(w);
  });
  ctx.statistics.speculative_dropped += dropped;
  for (size_t i = 1; i < index.size(); ++i)
    if (out[i]) {
      prefetch.emplace(index[i], Prefetched{std::move(*out[i]), ctx.statistics.moves});
      ++ctx.statistics.speculative_ratings;
    }
  return std::move(out[0]);
}

/// The first step (scale0·λ) of tuple e of the list from anchor ta, rated against ts; nullopt
/// if the move is impossible. Speculation changes no decision: a prefetched trajectory is the
/// one the scan would generate (same anchor — the prefetch is cleared when the anchor moves),
/// and its rating is the full one unless it was rejected against ts (partial). A partial one is
/// used only if ts is still the one it was rejected against (with best search ts improves while
/// the anchor stays); otherwise it is rated again.
std::optional<RatedTrajectory> first_step(SearchContext& ctx, Prefetch& prefetch, const RatedTrajectory& ta,
                                          const RatedTrajectory& ts, int s, std::pair<int, int> range, double scale0,
                                          size_t e) {
  const auto hit = prefetch.find(e);
  if (hit != prefetch.end()) {
    const bool valid = !hit->second.rated.partial || hit->second.moves == ctx.statistics.moves;
    std::optional<RatedTrajectory> r = std::move(hit->second.rated);
    prefetch.erase(hit);
    if (valid) return r;
    ++ctx.statistics.speculative_dropped;  // rejected against an earlier ts: rated again
  }
  BasePointTrajectory bp;
  std::vector<int> changed;
  if (!move(ctx, ta.bp, s, ctx.list[e], scale0, bp, changed)) return std::nullopt;
  const Ceiling c = ctx.order.ceiling(ts, range);
  if (ctx.evaluator.helpers() == 0 || !c.bounded()) return ctx.evaluator.derive(ta, std::move(bp), changed, c);
  return rate_ahead(ctx, prefetch, ta, ts, s, range, scale0, e, std::move(bp), std::move(changed), c);
}

/// Clears the prefetched trajectories (the anchor moved, or the scan ended), counting them as
/// dropped.
void drop(SearchContext& ctx, Prefetch& prefetch) {
  ctx.statistics.speculative_dropped += static_cast<long long>(prefetch.size());
  prefetch.clear();
}

/// Step memory of a first-improvement scan (PlanOptions::step_memory): per tuple (by
/// tuple_key), the exponent k of its last accepted step scale0·2^k in its last run of steps.
using StepMemory = std::unordered_map<int, int>;

int tuple_key(const MoveTuple& t) { return (t.dim * 3 + (t.dp + 1)) * 3 + (t.dn + 1); }

/// The steps of tuple e from anchor ta: the first at scale0·λ, each further one doubled ("if a
/// step in one direction was successful, the step size is doubled"), while each is ε-smaller
/// than ts, which takes every accepted step. Returns whether the tuple improved ts.
///
/// With `memory` (our extension, PlanOptions::step_memory): the anchor is where the tuple's last
/// steps ended, scale0·2^k beyond their anchor, because scale0·2^(k+1) was not ε-smaller. The
/// dissertation starts again at λ' and doubles, which climbs λ', 2λ', … back towards the point
/// that failed, one fully rated trajectory per step. The first step is tried at half the last
/// accepted one, scale0·2^(k−1), instead — a bisection towards that point — and at scale0 as
/// before if it is not ε-smaller. So a tuple is still given up only when its step at λ' fails,
/// as in 8.2.1.
bool step_tuple(SearchContext& ctx, Prefetch& prefetch, const RatedTrajectory& ta, RatedTrajectory& ts, int s,
                std::pair<int, int> range, double scale0, size_t e, StepMemory* memory) {
  const MoveTuple mt = ctx.list[e];
  BasePointTrajectory bp;
  std::vector<int> changed;
  bool improved = false;
  double scale = scale0;
  int exponent = 0;  // of the last accepted step: scale0·2^exponent
  if (memory) {
    const auto last = memory->find(tuple_key(mt));
    const int k = last == memory->end() ? 0 : last->second - 1;
    if (k > 0 && !ctx.order.zero(ts) && move(ctx, ta.bp, s, mt, std::ldexp(scale0, k), bp, changed)) {
      RatedTrajectory tt = ctx.evaluator.derive(ta, bp, changed, ctx.order.ceiling(ts, range));
      ++ctx.statistics.move_attempts;
      if (!tt.partial && ctx.order.smaller_on(tt, ts, range)) {
        ts = std::move(tt);
        ++ctx.statistics.moves;
        improved = true;
        exponent = k;
        scale = std::ldexp(scale0, k + 1);
      }
    }
  }
  while (!ctx.order.zero(ts)) {
    std::optional<RatedTrajectory> tt;
    if (!improved) {
      tt = first_step(ctx, prefetch, ta, ts, s, range, scale0, e);
      if (!tt) break;
    } else {
      if (!move(ctx, ta.bp, s, mt, scale, bp, changed)) break;
      // Clipping at a limit can make a doubled step land where the last one did.
      if (same_point(bp.points[s], ts.bp.points[s]) && same_point(bp.points[s + 1], ts.bp.points[s + 1])) break;
      // ts, the step before, is nearer the doubled step than the anchor.
      tt = ctx.evaluator.derive(ta, bp, changed, ctx.order.ceiling(ts, range), kMainThread, &ts);
    }
    ++ctx.statistics.move_attempts;
    if (tt->partial || !ctx.order.smaller_on(*tt, ts, range)) break;
    ts = std::move(*tt);
    ++ctx.statistics.moves;
    if (improved) ++exponent;
    improved = true;
    scale *= 2;
  }
  if (memory) {
    if (improved)
      (*memory)[tuple_key(mt)] = exponent;
    else
      memory->erase(tuple_key(mt));
  }
  return improved;
}

/// One moveSection scan of the list with initial step scale0·λ.
bool move_section_at(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s,
                     std::pair<int, int> range, double scale0) {
  RatedTrajectory ta = to;  // anchor of the moves
  RatedTrajectory ts = to;  // best trajectory found so far
  bool moved_any = false;
  bool moved_one = true;
  Prefetch prefetch;  // first steps of later tuples, rated ahead from the anchor ta
  StepMemory memory;  // of this scan; best search keeps its anchor, so it has none
  StepMemory* const steps = ctx.first && ctx.options.step_memory ? &memory : nullptr;
  while (moved_one && !ctx.order.zero(ts)) {
    moved_one = false;
    size_t e = 0;
    drop(ctx, prefetch);
    while (e < ctx.list.size() && !ctx.order.zero(ts)) {
      const bool improved = step_tuple(ctx, prefetch, ta, ts, s, range, scale0, e, steps);
      if (improved) moved_one = moved_any = true;
      if (ctx.first && improved) {
        ta = ts;
        move_to_front(ctx.list, ctx.list[e].dim);
        e = 0;
        drop(ctx, prefetch);  // rated from the old anchor
        continue;
      }
      ++e;
    }
    if (!ctx.first && moved_one) ta = ts;
  }
  drop(ctx, prefetch);
  tn = std::move(ts);
  return moved_any;
}

}  // namespace

bool move_section(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s, bool escalate) {
  tn = to;
  if (ctx.order.zero(to)) return false;
  const std::pair<int, int> range = compare_range(to, s);
  if (range.first > range.second) return false;  // a single section: nothing can move
  // Zero on the range but not as a whole: a move changes only the range, so the moved
  // trajectory is not zero either, and nothing is ε-smaller than an empty rating sequence
  // (Def. 8.4). No move can be accepted; rating them would only cost time.
  if (ctx.order.sequence(to, range.first, range.second).empty()) return false;
  const double reduced = ctx.order.step_factor(to);
  const int escalations = ctx.options.step_escalations;
  const int levels = escalate ? escalations : std::min(1, escalations);
  for (int level = 0; level <= levels; ++level)
    if (move_section_at(ctx, tn, to, s, range, std::ldexp(reduced, level))) return true;
  tn = to;
  return false;
}

}  // namespace tvplan
