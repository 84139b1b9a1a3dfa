// tvplan — randomSection() of section 8.2.4 (see random_section.h).
#include "planner/random_section.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

#include "planner/add_section.h"
#include "planner/global_rating.h"

namespace tvplan {

namespace {

/// Draws random trajectories made from `base` around time t_r (one random configuration each).
class RandomDraw {
 public:
  RandomDraw(SearchContext& ctx, BasePointTrajectory base, double tr, Eigen::VectorXd q_mid)
      : ctx_(ctx), base_(std::move(base)), tr_(tr), q_mid_(std::move(q_mid)) {}

  BasePointTrajectory operator()() {
    const int n = ctx_.n;
    Eigen::VectorXd qr(n);
    for (int j = 0; j < n; ++j) {
      const Dof& dof = ctx_.robot.dofs[j];
      double lo = dof.lower, hi = dof.upper;
      if (!std::isfinite(lo) || !std::isfinite(hi)) {
        // Unlimited dimension: half a turn either way for revolute ones, ten steps for others.
        const double half = ctx_.revolute[j] ? 3.14159265358979323846 : 10 * ctx_.step[j];
        lo = std::max(lo, q_mid_[j] - half);
        hi = std::min(hi, q_mid_[j] + half);
      }
      qr[j] = lo + ctx_.random.uniform() * (hi - lo);
    }
    const double ts = base_.points.front().t, tg = base_.points.back().t;
    BasePointTrajectory bp = base_;
    for (size_t k = 1; k + 1 < bp.points.size(); ++k) {
      BasePoint& b = bp.points[k];
      const double w = b.t < tr_ ? (tr_ - b.t) / (tr_ - ts) : (b.t - tr_) / (tg - tr_);
      b.q = w * b.q + (1 - w) * qr;
      for (int j = 0; j < n; ++j) b.q[j] = std::clamp(b.q[j], ctx_.robot.dofs[j].lower, ctx_.robot.dofs[j].upper);
    }
    return bp;
  }

 private:
  SearchContext& ctx_;
  BasePointTrajectory base_;
  double tr_;
  Eigen::VectorXd q_mid_;
};

/// The lexicographically best of the random set, or nullopt if none was rated fully. The set is
/// drawn first (the random numbers in the same order as one by one), then rated on all threads.
/// Trajectory i is taken iff it is better than every earlier one and no later one is better
/// than it; so its rating stops (branch and bound) once its ratings so far show it is not
/// better than an earlier one rated fully, or that a later one rated fully is better.
/// Lexicographic order is monotone as Def. 8.4 is (RatingOrder::ceiling): raising ratings only
/// makes a sequence larger. The trajectories dropped are those the full ratings would not take.
std::optional<RatedTrajectory> best_of_set(SearchContext& ctx, RandomDraw& draw, std::vector<double>& best_seq) {
  std::vector<BasePointTrajectory> drawn;
  for (int i = 0; i < ctx.parameters.random_set; ++i) drawn.push_back(draw());
  std::mutex done_mutex;
  std::vector<std::pair<size_t, std::vector<double>>> done;  // fully rated: index, sequence
  auto ceiling_of = [&](size_t i) {
    Ceiling c;
    if (!ctx.order.bounds_allowed()) return c;
    c.possible = [&, i](const std::vector<double>& mandatory) {
      const std::vector<double> seq = ctx.order.sequence(mandatory, {});
      std::lock_guard<std::mutex> lock(done_mutex);
      for (const auto& [j, other] : done)
        if (j < i ? !lexicographically_better(seq, other) : lexicographically_better(other, seq)) return false;
      return true;
    };
    return c;
  };
  auto rated = [&](size_t i, const RatedTrajectory& c) {
    if (c.partial) return;
    std::lock_guard<std::mutex> lock(done_mutex);
    done.emplace_back(i, ctx.order.sequence(c));
  };
  std::optional<RatedTrajectory> best;
  for (RatedTrajectory& c : ctx.evaluator.rate_all(std::move(drawn), ceiling_of, rated)) {
    if (c.partial) continue;
    std::vector<double> seq = ctx.order.sequence(c);
    if (!best || lexicographically_better(seq, best_seq)) {
      best = std::move(c);
      best_seq = std::move(seq);
    }
  }
  return best;
}

}  // namespace

bool random_section(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s) {
  BasePointTrajectory base = to.bp;
  const double t0 = base.points[s].t, t1 = base.points[s + 1].t;
  const double tr = (t0 + t1) / 2;
  if (base.num_sections() == 1) {
    // "If the trajectory consists of only one section … we have to add a base point before
    // making the random movement."
    if (!spaced(t0, tr, ctx.parameters.time_distance) || !spaced(tr, t1, ctx.parameters.time_distance)) return false;
    base.points.insert(base.points.begin() + 1, on_trajectory(to, tr));
  }
  RandomDraw draw(ctx, std::move(base), tr, on_trajectory(to, tr).q);
  std::vector<double> best_seq;
  std::optional<RatedTrajectory> best = best_of_set(ctx, draw, best_seq);
  if (!best) return false;
  // Then more, one by one, as long as each is better than the one taken.
  for (int i = 0; i < 10 * ctx.parameters.random_set; ++i) {
    Ceiling c;
    if (ctx.order.bounds_allowed())
      c.possible = [&](const std::vector<double>& mandatory) {
        return lexicographically_better(ctx.order.sequence(mandatory, {}), best_seq);
      };
    RatedTrajectory next = ctx.evaluator.rate_all(draw(), kMainThread, c);
    if (next.partial) break;
    std::vector<double> seq = ctx.order.sequence(next);
    if (!lexicographically_better(seq, best_seq)) break;
    best = std::move(next);
    best_seq = std::move(seq);
  }
  tn = std::move(*best);
  return true;
}

}  // namespace tvplan
