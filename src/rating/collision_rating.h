// tvplan — the collision rating of trajectory sections (sections 7.3 and 7.4).
//
// A section [t_i, t_{i+1}] is tested by static tests at the midpoints of time intervals, each
// with safety distances large enough to cover every movement of robot and obstacles inside
// the interval (the dynamic collision test, 7.3). Where a test is not free and the safety
// distances still exceed the precision p, the interval is bisected (rateCollision, 7.4).
// Once they are at most p, 7.4 rates the configuration with safety distance p (section 7.2);
// tvplan first tests it with the interval's own safety distances (what the motion needs), and
// bisects a little finer where that does not prove it free (the clearance criterion,
// schemas/FORMAT.md "Clearance"). The section's rating is the largest rated value: 0 means the
// section is free.
//
// Two kinds of safety distance (enum SafetyDistances, rating.h):
//   Exact        — sound. Link l: the link-chain bound D_l of 7.3 from the trajectory's
//                  per-dimension bounds and speeds over the section; obstacle O: the σ bound
//                  σ_t·h + 2·sin(min(σ_r·h, π)/2)·e_O with h the half-interval.
//   Approximate  — the movement of reference points between the interval's ends and its middle
//                  (7.3, end; 6.3): smaller, usually right, not guaranteed.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "collision/collision.h"
#include "kinematics/kinematics.h"
#include "rating/rating.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// World positions of the reference points of every link and moving obstacle at one time
/// (section 6.3), for the approximate safety distances.
struct ReferenceSample {
  double t = 0;
  std::vector<std::array<Eigen::Vector3d, 3>> links, obstacles;
};

/// The scratch of one level of the bisection (rate_collision): the reference sample at the
/// interval's middle, what the interval's test found (which links are free), and which links
/// stay to be tested.
struct BisectionLevel {
  ReferenceSample sample;
  SafetyDistanceResult result;
  std::vector<char> still;
};

/// What the free tests of one section's rating found (section 7.4's bisection), kept with the
/// rating (SectionRating::record): per bisection interval visited, the outcomes of its
/// safety-distance test (free_with_safety_distances). A move in one dimension leaves the links
/// that dimension does not move where they were, so the rating of the moved section takes
/// their outcomes from here (RatingBound::precedent) where it visits the same interval.
/// Intervals are named by their place in the bisection: the section is 1, the halves of
/// interval k are 2k and 2k + 1 (the depth guard keeps the names within 64 bits).
/// Likewise for the rated instants (the intervals Section::decide rates): the
/// safety distance d of the rating, the active links and the per-link values C_l
/// (rate_configuration's link_values), taken for a link that moves alike with every body it
/// is rated against, where d and the active links it depends on are the same.
struct CollisionRecord {
  SafetyDistances mode = SafetyDistances::Approximate;
  double precision = 0;  ///< p of the rating [m]
  size_t entries = 0;    ///< outcomes per interval (num_test_outcomes of the world)
  std::vector<std::pair<std::uint64_t, std::uint32_t>> intervals;  ///< (name, offset into outcomes), sorted by name
  std::vector<TestOutcome> outcomes;
  struct RatedInstant {
    std::uint64_t name;
    double d;              ///< [m]
    std::uint32_t offset;  ///< into active and values (num_links each)
    bool operator<(const RatedInstant& o) const { return name < o.name; }
  };
  std::vector<RatedInstant> rated;  ///< sorted by name
  std::vector<char> active;
  std::vector<double> values;       ///< [m], NaN where not rated
  /// The contact tests made (Section::decide's "does the midpoint touch?"): (name, whether it
  /// touches), sorted by name. For RatingBound::own_record only: they test every active link
  /// against everything, so a precedent that shares some links' motion cannot take them.
  std::vector<std::pair<std::uint64_t, char>> touches;
  /// The outcomes of interval `name`, or null if it was not tested.
  const TestOutcome* find(std::uint64_t name) const;
  /// The rated instant of interval `name`, or null.
  const RatedInstant* find_rated(std::uint64_t name) const;
  /// The contact test of interval `name`: 1 touching, 0 not, −1 not made.
  int find_touch(std::uint64_t name) const;
  size_t bytes() const {
    return sizeof *this + intervals.capacity() * sizeof intervals[0] + outcomes.capacity() * sizeof(TestOutcome) +
           rated.capacity() * sizeof(RatedInstant) + active.capacity() + values.capacity() * sizeof(double) +
           touches.capacity() * sizeof touches[0];
  }
};

/// Per-query scratch of the collision rating (one per thread).
struct CollisionRatingData {
  KinematicsData kinematics;
  CollisionData collision;
  TrajectoryState state;
  SafetyDistanceRequest test;  ///< the current interval's safety-distance test (its distances: place_interval)
  SafetyDistanceRequest contact;        ///< the test with safety distance 0 (does the midpoint touch?)
  SafetyDistanceResult contact_result;  ///< its result (the touching pair)
  std::vector<std::vector<int>> chains;  ///< per link: the joints from the base to it, base first
  std::vector<BisectionLevel> levels;    ///< one per depth of the bisection (never resized: frames hold them)
  std::vector<std::pair<int, int>> self_pairs;  ///< world.self_pairs as a list (list_self_pairs; walked at every interval)
  /// The record of the section being rated: rate_collision fills it and keeps an exactly sized
  /// copy with the rating. Its vectors keep their capacity from one section to the next, so
  /// building a record grows none of them (growing and then trimming each record's vectors
  /// cost allocations, copies and fresh pages at every section).
  CollisionRecord record;
  TrajectoryState ref_state;      ///< approximate mode: the reference samples' trajectory state
  KinematicsData ref_kinematics;  ///< and forward kinematics (sized by the first rating)
  std::array<ReferenceSample, 2> ends;  ///< approximate mode: the reference samples at the section's ends
};
CollisionRatingData make_collision_rating_data(const CollisionWorld& world);

/// Counters of one or more section ratings.
struct CollisionRatingStatistics {
  long long tests = 0;        ///< static tests (safety-distance tests and rated tests)
  long long rated_tests = 0;  ///< of which rated (safety distances ≤ p)
  long long intervals = 0;    ///< time intervals examined
  int max_depth = 0;          ///< deepest bisection level
  long long reused_outcomes = 0;  ///< link and self-pair test outcomes taken from a precedent
  long long reused_values = 0;    ///< link values C_l taken from a precedent
  long long pruned_intervals = 0;  ///< intervals not visited: none of their instants could raise the rating
  long long own_tests = 0;  ///< tests not made: taken whole from an earlier rating of the same motion (RatingBound::own_record)
  double test_seconds = 0;    ///< wall time inside the static tests [s]
  void add(const CollisionRatingStatistics& o);
};

struct CollisionRatingResult {
  double rating = 0;  ///< r_c ≥ 0 (max over rated instants of Σ_l Ĉ_l); 0 = free with the safety distances used
  double worst_time = std::numeric_limits<double>::quiet_NaN(); ///< [s] instant of the max (earliest on ties); NaN if 0
  bool exceeded = false; ///< stopped once rating > ceiling (rating is then a lower bound)
  CollisionRatingStatistics statistics;
  std::shared_ptr<const CollisionRecord> record;  ///< the outcomes of the free tests made
};

/// rateCollision (section 7.4) of section `section` of `trajectory` with precision p [m] (the
/// largest safety distance of a pair at a rated instant). Links found free in an interval are
/// not tested again in its sub-intervals; configurations are rated only once all safety
/// distances are ≤ p and the interval is not proven free by the clearance criterion
/// (FORMAT.md, Clearance). Throws InputError for a bad section index or p ≤ 0.
/// With `bound` (rating.h): returns as soon as the largest rated instant so far is one
/// bound.rejects, visiting the half-interval that contains bound.hint_time first at every level.
/// With bound.precedent, tests of links that move alike are taken from its record.
CollisionRatingResult rate_collision(const CollisionWorld& world, CollisionRatingData& data, const Trajectory& trajectory,
                                     int section, double precision, SafetyDistances mode,
                                     const RatingBound& bound = RatingBound{});

/// Rating of one static configuration q at time t with safety distance d ≥ 0 [m] (for
/// configuration-space pictures). `per_link` (optional) receives Ĉ_l.
double rate_collision_at(const CollisionWorld& world, CollisionRatingData& data, const Eigen::VectorXd& q, double t,
                         double d, std::vector<double>* per_link = nullptr);

/// The first collision of a section, for `tvplan verify` messages.
struct SectionCollision {
  enum class Status {
    Free,       ///< proven free with the exact safety distances
    Collision,  ///< a configuration of the section collides (at t, between pair.link and pair.other)
    TooClose,   ///< nothing touches, but at t pair.link comes within `distance` of pair.other (not proven free)
  };
  Status status = Status::Free;
  double t = 0;        ///< [s]
  CollisionPair pair;
  double distance = 0; ///< [m] TooClose: the largest safety distance of the interval the pair was not free with
  std::string message; ///< e.g. "link 'forearm' collides with obstacle 'cube' at t = 3.2 s"
};
/// Levels the clearance criterion bisects below the first interval within p, down to safety
/// distances of p/2^levels (schemas/FORMAT.md, Clearance): what the planner, `rate` and `check`
/// call free.
constexpr int kClearanceFinerLevels = 6;
/// The finer levels verify re-checks an interval with that the criterion does not prove free
/// (issue 21): its sample intervals lie elsewhere than the planner's bisection, so a pass
/// within about p/64 that the planner proved free may not be proven at the same floor there.
/// The exact safety distances keep the finer proof sound; 12 levels resolve p/4096.
constexpr int kVerifyFinerLevels = 12;

/// Searches the section left to right with the exact safety distances and precision p [m],
/// by the rating's clearance criterion: with finer_levels = kClearanceFinerLevels, Free
/// exactly when rate_collision in Exact mode rates the section 0. More levels (at most
/// kVerifyFinerLevels) prove closer passes free.
SectionCollision first_collision(const CollisionWorld& world, CollisionRatingData& data, const Trajectory& trajectory,
                                 int section, double precision, int finer_levels = kClearanceFinerLevels);

/// first_collision of the robot resting at q from ta to tb (ta < tb [s]): what the planner's
/// refusal of a start or goal (section 4.5) and `tvplan check` decide with.
SectionCollision rest_collision(const CollisionWorld& world, CollisionRatingData& data, const Eigen::VectorXd& q,
                                double ta, double tb, double precision);

/// The link-chain bound of section 7.3: D[l] ≥ the distance any point of link l can move when
/// the configuration moves from q_mid to any q with q_lo ≤ q ≤ q_hi (q_lo ≤ q_mid ≤ q_hi). Per
/// joint i on the way from the base to l: a revolute joint turning by at most δ_i moves the
/// points by at most 2·sin(min(δ_i, π)/2)·R_i, R_i the largest distance of a point of l from the
/// joint's origin (sum of the joint offsets after it, prismatic travel included, plus the
/// link's vertex radius); a prismatic joint by δ_i. The sum over the chain bounds the total.
void link_chain_safety_distances(const CollisionWorld& world, const CollisionRatingData& data,
                                 const Eigen::VectorXd& q_mid, const Eigen::VectorXd& q_lo,
                                 const Eigen::VectorXd& q_hi, std::vector<double>& D);

/// The σ bound of section 7.3 for an obstacle over a time interval of half-length h [s]:
/// how far any point of its geometry can move from where it is at the interval's middle [m].
double obstacle_safety_distance(const ObstacleCollisionGeometry& obstacle, double h);

}  // namespace tvplan
