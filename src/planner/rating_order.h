// tvplan — the global rating of section 8.1 applied to rated trajectories: rating sequences,
// zero (Def. 8.5), the worst section, ε-smaller on a range of sections (Def. 8.4), and the
// reduction of step size and ε near the optimum (section 8.3).
#pragma once

#include <utility>
#include <vector>

#include "planner/planner.h"
#include "planner/rated_trajectory.h"

namespace tvplan {

class RatingOrder {
 public:
  RatingOrder(const PlannerParameters& parameters, const PlanOptions& options) : p_(parameters), options_(options) {}

  /// Extended ratings R^e_i of every section (Def. 8.3).
  std::vector<double> extended(const RatedTrajectory& r) const;
  /// The rating sequence of the extended ratings `all` restricted to sections [first, last]
  /// (the extended ratings themselves depend on the whole trajectory).
  std::vector<double> range_sequence(const std::vector<double>& all, int first, int last) const;
  /// Def. 8.5 on extended ratings: none above c_o.
  bool zero_values(const std::vector<double>& all) const;
  std::vector<double> sequence(const RatedTrajectory& r, int first, int last) const;
  std::vector<double> sequence(const RatedTrajectory& r) const;
  /// The rating sequence of a trajectory given by its section ratings (Def. 8.3).
  std::vector<double> sequence(const std::vector<double>& mandatory, const std::vector<double>& optimisation) const;
  /// Def. 8.5.
  bool zero(const RatedTrajectory& r) const;
  /// maxRating(T) of section 8.2.1: the worst section, the smaller index on ties; −1 if zero.
  int max_rating(const RatedTrajectory& r) const;
  /// The largest extended section rating, c_o if there are none.
  double worst_value(const RatedTrajectory& r) const;

  /// λ'/λ of the step-size reduction near the optimum (section 8.3, PlanOptions::step_reduction_threshold).
  double step_factor(const RatedTrajectory& r) const;
  /// ε' for comparisons against t2 (PlanOptions::reduce_epsilon).
  double epsilon_for(const RatedTrajectory& t2) const;

  /// smaller_on(t1, ts, range) for t1 given by its ratings, against a target made from ts: the
  /// one test of acceptance, for rated trajectories and lower bounds alike. Monotone in the
  /// ratings (see ceiling()).
  bool smaller_than(const std::vector<double>& mandatory, const std::vector<double>& optimisation,
                    const Target& target) const;
  /// smaller(t1, t2) of section 8.1 restricted to the sections `range`.
  bool smaller_on(const RatedTrajectory& t1, const RatedTrajectory& t2, std::pair<int, int> range) const;
  /// smaller(t1, t2) of section 8.1 on the whole trajectories.
  bool smaller_whole(const RatedTrajectory& t1, const RatedTrajectory& t2) const;

  /// Whether bounded ratings may be used (PlanOptions::bounded_ratings, and no optimisation
  /// ratings, whose phase change would need more care).
  bool bounds_allowed() const;
  /// The ceiling of a move against ts on `range`: possible while smaller_on could still hold;
  /// none when ts is zero or bounds are not allowed. Keeps a reference to this object.
  Ceiling ceiling(const RatedTrajectory& ts, std::pair<int, int> range) const;

 private:
  const PlannerParameters& p_;
  const PlanOptions& options_;
};

}  // namespace tvplan
