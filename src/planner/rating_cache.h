// tvplan — the planner's cache of section ratings (section 8.1: "recalculation of a rating is
// only necessary for parts of the trajectory which have changed").
//
// The search rates the same local motion again and again (moveInterval re-scans a section whose
// last scan found nothing, addSection and deleteSection re-scan sections moveInterval just
// failed on). The cache changes no result, only the number of ratings made. A rating that
// stopped at its bound is kept as a lower bound: it answers later requests whose bound rejects
// it too. Safe to use from several threads.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "rating/rating.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// Counts of the ratings asked for (PlanStatistics' rating counters).
struct RatingCounts {
  long long rated = 0;  ///< calls of SectionRater::rate_section
  long long hits = 0;   ///< answered from the cache
  long long cut = 0;    ///< of `rated`: stopped early by their bound
};

class RatingCache {
 public:
  /// The key of section s of `exact` rated with `mode`: the mode, the base points the section's
  /// exact motion depends on (those k whose affected_sections(k) contain s), the section's place
  /// among them, and whether they include the start or the goal. Two sections with equal keys
  /// are the same motion over the same times, hence rated alike.
  static std::string key(const Trajectory& exact, int s, SafetyDistances mode);

  /// The rating kept under `key` if it answers a request with `bound` (a full rating, or a
  /// lower bound that `bound` rejects too); counts a hit. Otherwise `cut_record` (optional)
  /// receives the record of the lower bound kept under `key`, if any (RatingBound::own_record:
  /// its tests need not be made again).
  std::optional<SectionRating> find(const std::string& key, const RatingBound& bound,
                                    std::shared_ptr<const CollisionRecord>* cut_record = nullptr);
  /// Keeps a rating just made (and counts it). Its record is dropped beyond the record budget.
  void insert(std::string key, const SectionRating& rating);

  RatingCounts counts() const;

 private:
  static constexpr size_t kCapacity = 100000;                ///< entries; cleared when full
  static constexpr size_t kRecordBytes = size_t{64} << 20;   ///< [bytes] of records kept

  mutable std::mutex mutex_;
  std::unordered_map<std::string, SectionRating> entries_;
  size_t record_bytes_ = 0;
  RatingCounts counts_;
};

}  // namespace tvplan
