// tvplan — rate_bounded (see evaluator.h): rating a moved trajectory against a ceiling, so that
// a move which cannot be accepted costs only the tests that show it.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "planner/evaluator.h"
#include "planner/section_share.h"

namespace tvplan {

namespace {

/// One bounded rating of sections [first, last] of r. lower[i] is a lower bound of the
/// mandatory rating of section first + i, shared with the other threads; the other threads
/// write r.mandatory[first … last], so only the sections outside are read from r.
class BoundedRating {
 public:
  BoundedRating(Evaluator& evaluator, RatedTrajectory& r, const RatedTrajectory* base, int first, int last,
                const Ceiling& ceiling)
      : ev_(evaluator), r_(r), base_(base), first_(first), last_(last), ceiling_(ceiling) {
    for (int s = first; s <= last; ++s) order_.push_back(s);
    if (base)
      std::stable_sort(order_.begin(), order_.end(),
                       [&](int x, int y) { return base->ratings[x].collision > base->ratings[y].collision; });
    lower_.reset(new std::atomic<double>[order_.size()]);
    for (size_t i = 0; i < order_.size(); ++i) lower_[i] = 0.0;
    rated_.assign(order_.size(), 0);
    if (!possible(-1, 0)) reject();
  }

  void run(const Worker& worker) {
    const size_t n = order_.size();
    // First each section's hint path alone — its rating where it was worst, a lower bound in a
    // few tests. A move is dropped at once if these bounds show it, and otherwise they let each
    // full rating below stop earlier: one section's bisection is cut by what the others are
    // known to reach.
    tests_ = &probe_tests_;
    if (base_ && n >= 2) ev_.for_each_index(n, worker, rejected_, [&](size_t i, const Worker& w) { probe(i, w); });
    tests_ = &instant_tests_;
    // Then the hint paths to where ratings of these sections were last cut (RejectionInstants),
    // the latest instants first: a move often fails where the last one failed. On this thread
    // alone: a few tests each, less than handing them to the helper threads costs.
    if (RejectionInstants* instants = ev_.rejection_instants())
      for (int k = 0; k < RejectionInstants::kKept; ++k)
        for (size_t i = 0; i < n && !rejected_; ++i)
          probe_at_instant(i, instants->of(order_[i])[static_cast<size_t>(k)], worker);
    tests_ = &full_tests_;
    if (ceiling_.share && n >= 2 && !rejected_)
      shared_full(worker);
    else
      ev_.for_each_index(n, worker, rejected_, [&](size_t i, const Worker& w) { full(i, w); });
    r_.partial = rejected_;
    ev_.count_bounded_tests(probe_tests_, instant_tests_, full_tests_, !r_.partial);
  }

 private:
  /// The move is rejected: r stays partial, and its sections rated on other threads (the helper
  /// threads', or those it is shared with) stop at their next cancel check.
  void reject() {
    rejected_ = true;
    if (ceiling_.cancel) *ceiling_.cancel = true;
  }

  /// The full phase with the sections offered to the threads of the batch this rating belongs
  /// to (Ceiling::share): each thread takes the next section in order_ until none is left or
  /// the move is rejected, as for_each_index shares them among the helper threads.
  void shared_full(const Worker& worker) {
    std::atomic<size_t> next{0};
    const SectionShare::Help take = [&](const Worker& w) {
      while (!rejected_) {  // checked before a section is taken: every section taken is rated
        const size_t i = next++;
        if (i >= order_.size()) break;
        if (w.main != worker.main || w.helper != worker.helper) ev_.count_shared_section();
        full(i, w);
      }
    };
    ceiling_.share->offer(take);
    struct Withdraw {  // also when a rating throws: the other threads stop using `take` first
      SectionShare& share;
      ~Withdraw() { share.withdraw(); }
    } withdraw{*ceiling_.share};
    take(worker);
  }

  /// Whether r can still be kept with section s at mandatory rating m (s < 0: none).
  bool possible(int s, double m) const {
    std::vector<double> mandatory(r_.mandatory.size());
    for (int k = 0; k < static_cast<int>(mandatory.size()); ++k)
      mandatory[k] = k < first_ || k > last_ ? r_.mandatory[k]
                     : k == s                ? m
                                             : lower_[k - first_].load(std::memory_order_relaxed);
    return ceiling_.possible(mandatory);
  }

  RatingBound bound_of(int s) const {
    RatingBound bound;
    if (base_) bound.hint_time = base_->ratings[s].worst_time;
    if (base_ && ev_.take_from_precedent()) {
      bound.precedent = base_->exact.get();
      bound.precedent_record = base_->ratings[s].record;
    }
    // A move rated ahead of the scan is cancelled when it is no longer needed (rate_ahead); a
    // section rated beside others on the helper threads stops as soon as another one has
    // rejected the move, which rating it in order would not have started.
    bound.cancel = ceiling_.cancel ? ceiling_.cancel : &rejected_;  // reject() sets both
    bound.rejects_collision = [this, s](double rc) { return !possible(s, ev_.weighted_collision(rc)); };
    bound.rejects_rating = [this, s](const SectionRating& lower) { return !possible(s, ev_.mandatory(lower)); };
    return bound;
  }

  /// A section's rating is final: its lower bound becomes its rating.
  void done(size_t i, const SectionRating& rating) {
    const int s = order_[i];
    ev_.store(r_, s, rating);
    rated_[i] = 1;
    lower_[static_cast<size_t>(s - first_)] = r_.mandatory[s];
    if (!possible(-1, 0)) reject();
  }

  void probe(size_t i, const Worker& w) {
    const int s = order_[i];
    if (!std::isfinite(base_->ratings[s].worst_time)) return;
    probe_path(i, base_->ratings[s].worst_time, w);
  }

  /// probe() at instant t, if it lies inside the section and the section is not rated yet.
  void probe_at_instant(size_t i, double t, const Worker& w) {
    const int s = order_[i];
    const double t0 = r_.bp.points[static_cast<size_t>(s)].t, t1 = r_.bp.points[static_cast<size_t>(s) + 1].t;
    if (rated_[i] || !(t > t0 && t < t1)) return;
    if (base_ && t == base_->ratings[s].worst_time) return;  // probe() went there already
    const bool rejects = probe_path(i, t, w);
    ev_.count_instant_probe(rejects);
  }

  /// The rating of section order_[i] on the hint path to instant t: a lower bound of its rating
  /// (or the rating itself, if the rater rated it fully). Returns whether it rejected the move.
  bool probe_path(size_t i, double t, const Worker& w) {
    const int s = order_[i];
    if (ev_.stop(w)) {
      reject();
      return false;
    }
    RatingBound probe = bound_of(s);
    probe.hint_time = t;
    probe.hint_path_only = true;
    const SectionRating rating = ev_.rate_section(*r_.exact, s, probe, w, tests_);
    if (!rating.exceeded) {
      done(i, rating);
      return rejected_;
    }
    // Every part of a cut rating is a lower bound (torque too, when a cached rating was cut in
    // its torque rating; limits are exact). Raised only: a later probe may find less.
    std::atomic<double>& lower = lower_[static_cast<size_t>(s - first_)];
    const double m = ev_.mandatory(rating);
    if (m > lower.load(std::memory_order_relaxed)) lower = m;
    if (!possible(-1, 0)) reject();
    return rejected_;
  }

  void full(size_t i, const Worker& w) {
    if (rated_[i]) return;
    const int s = order_[i];
    if (ev_.stop(w)) {
      reject();
      return;
    }
    const SectionRating rating = ev_.rate_section(*r_.exact, s, bound_of(s), w, tests_);
    if (rating.exceeded) {
      ev_.store(r_, s, rating);
      // Cut by its own bound, not because another section or thread rejected the move first.
      if (!rejected_)
        if (RejectionInstants* instants = ev_.rejection_instants()) instants->note(s, rating.worst_time);
      reject();
      return;
    }
    done(i, rating);
  }

  Evaluator& ev_;
  RatedTrajectory& r_;
  const RatedTrajectory* base_;
  const int first_, last_;
  const Ceiling& ceiling_;
  std::vector<int> order_;
  std::unique_ptr<std::atomic<double>[]> lower_;
  std::vector<char> rated_;  ///< each entry written by one thread; read after the join
  std::atomic<bool> rejected_{false};
  /// Collision tests of the phases (BoundedRatingTests), and the current phase's counter: set
  /// by the rating's own thread between phases, read by the threads rating in the phase.
  std::atomic<long long> probe_tests_{0}, instant_tests_{0}, full_tests_{0};
  std::atomic<long long>* tests_ = &probe_tests_;
};

}  // namespace

void rate_bounded(Evaluator& evaluator, RatedTrajectory& r, const RatedTrajectory* base, int first, int last,
                  const Ceiling& ceiling, const Worker& worker) {
  BoundedRating(evaluator, r, base, first, last, ceiling).run(worker);
}

}  // namespace tvplan
