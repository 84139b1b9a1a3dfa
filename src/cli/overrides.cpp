#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "cli/commands.h"
#include "io/limits.h"

namespace tvplan::cli {

namespace {
double positive(const char* option, double v) {
  if (!std::isfinite(v) || v <= 0) throw InputError("--" + std::string(option) + ": must be a positive number, got " + std::to_string(v));
  return v;
}
double non_negative(const char* option, double v) {
  if (!std::isfinite(v) || v < 0) throw InputError("--" + std::string(option) + ": must be a non-negative number, got " + std::to_string(v));
  return v;
}
/// v if it is at most `limit`, else the limit's error naming the option.
double at_most(const char* option, double v, double limit, const char* what) {
  if (v > limit) throw InputError("--" + std::string(option) + ": " + std::to_string(static_cast<long long>(v)) +
                                  " is above the limit of " + std::to_string(static_cast<long long>(limit)) + " " + what);
  return v;
}
/// The precision p [m] if doubles resolve it over the scene's extent (io/limits.h), as the
/// scene reader requires of a scene's own p.
double resolvable_precision(double p, double extent) {
  const double least = std::max(limits::kMinPrecision, limits::kPrecisionPerExtent * extent);
  if (p < least) {
    std::ostringstream s;
    s << "--precision: " << p << " m is below the least precision " << least << " m (at least " << limits::kMinPrecision
      << " m and " << limits::kPrecisionPerExtent << " x the scene's largest coordinate or size, " << extent << " m)";
    throw InputError(s.str());
  }
  return p;
}
}  // namespace

void apply_overrides(const ParameterOverrides& o, PlannerParameters& p, double extent) {
  if (o.trajectory_type) {
    if (*o.trajectory_type == "bang_bang_path") p.trajectory_type = TrajectoryType::BangBangPath;
    else if (*o.trajectory_type == "bang_bang_point_to_point") p.trajectory_type = TrajectoryType::BangBangPointToPoint;
    else p.trajectory_type = TrajectoryType::CubicPointToPoint;
  }
  if (o.precision) p.precision = resolvable_precision(positive("precision", *o.precision), extent);
  if (o.epsilon) p.epsilon = non_negative("epsilon", *o.epsilon);
  if (o.zero) p.zero = non_negative("zero", *o.zero);
  if (o.step_revolute_deg) p.step_size_revolute = positive("step-revolute", *o.step_revolute_deg) * M_PI / 180;
  if (o.step_prismatic) p.step_size_prismatic = positive("step-prismatic", *o.step_prismatic);
  if (o.step_time) p.step_size_time = positive("step-time", *o.step_time);
  if (o.time_distance) p.time_distance = positive("time-distance", *o.time_distance);
  if (o.search) {
    if (*o.search == "bottom_up") p.search = SearchStrategy::BottomUp;
    else if (*o.search == "top_down") p.search = SearchStrategy::TopDown;
    else p.search = SearchStrategy::Best;
  }
  if (o.random_start) p.random_start = *o.random_start;
  if (o.max_random)
    p.max_random = static_cast<int>(at_most("max-random", non_negative("max-random", *o.max_random), limits::kMaxRandom, "random moves"));
  if (o.random_set)
    p.random_set = static_cast<int>(at_most("random-set", positive("random-set", *o.random_set), limits::kMaxRandomSet,
                                            "trajectories held at once"));
  if (o.time_limit) p.time_limit = positive("time-limit", *o.time_limit);
  if (o.seed) p.seed = *o.seed;
  if (o.planner) p.planner = *o.planner == "dkp" ? PlannerKind::Dkp : PlannerKind::BasePoints;
  if (o.dkp_mode)
    p.dkp_mode = *o.dkp_mode == "greedy" ? DkpMode::Greedy : *o.dkp_mode == "backtracking" ? DkpMode::Backtracking : DkpMode::Optimal;
}

void make_output_folder(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw InputError(path, 0, "cannot create the output folder: " + ec.message());
}

}  // namespace tvplan::cli
