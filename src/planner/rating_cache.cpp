// tvplan — RatingCache (see rating_cache.h).
#include "planner/rating_cache.h"

#include <algorithm>
#include <utility>

namespace tvplan {

std::string RatingCache::key(const Trajectory& exact, int s, SafetyDistances mode) {
  const BasePointTrajectory& bp = exact.base_points();
  const int last_point = static_cast<int>(bp.points.size()) - 1;
  int lo = last_point, hi = 0;
  for (int k = 0; k <= last_point; ++k) {
    const auto range = exact.affected_sections(k);
    if (range.first <= s && s <= range.second) {
      lo = std::min(lo, k);
      hi = std::max(hi, k);
    }
  }
  // Whatever affected_sections says, a section depends on its own two base points.
  lo = std::min(lo, s);
  hi = std::max(hi, s + 1);
  std::string key;
  auto put = [&key](const void* data, size_t size) { key.append(static_cast<const char*>(data), size); };
  const int header[4] = {static_cast<int>(mode), s - lo, lo == 0, hi == last_point};
  put(header, sizeof header);
  for (int k = lo; k <= hi; ++k) {
    put(&bp.points[k].t, sizeof(double));
    put(bp.points[k].q.data(), sizeof(double) * static_cast<size_t>(bp.points[k].q.size()));
  }
  return key;
}

std::optional<SectionRating> RatingCache::find(const std::string& key, const RatingBound& bound,
                                              std::shared_ptr<const CollisionRecord>* cut_record) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto hit = entries_.find(key);
  if (hit == entries_.end()) return std::nullopt;
  if (hit->second.exceeded && !bound.rejects(hit->second)) {
    if (cut_record) *cut_record = hit->second.record;
    return std::nullopt;
  }
  ++counts_.hits;
  return hit->second;
}

void RatingCache::insert(std::string key, const SectionRating& rating) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_.rated;
  if (rating.exceeded) ++counts_.cut;
  if (entries_.size() >= kCapacity) {  // bounded memory; refills as needed
    entries_.clear();
    record_bytes_ = 0;
  }
  // Records beyond their budget are not kept (a later move made from this rating then tests
  // its links again). A rating that replaces one under the same key (a cut rating, later made
  // in full) gives the old one's record bytes back.
  SectionRating& kept = entries_[std::move(key)];
  record_bytes_ -= record_bytes(kept);
  kept = rating;
  if (record_bytes_ + record_bytes(kept) > kRecordBytes)
    kept.record.reset();
  else
    record_bytes_ += record_bytes(kept);
}

RatingCounts RatingCache::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

}  // namespace tvplan
