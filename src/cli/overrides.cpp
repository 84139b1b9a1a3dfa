#include <cmath>
#include <filesystem>
#include <system_error>

#include "cli/commands.h"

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
}  // namespace

void apply_overrides(const ParameterOverrides& o, PlannerParameters& p) {
  if (o.trajectory_type) {
    if (*o.trajectory_type == "bang_bang_path") p.trajectory_type = TrajectoryType::BangBangPath;
    else if (*o.trajectory_type == "bang_bang_point_to_point") p.trajectory_type = TrajectoryType::BangBangPointToPoint;
    else p.trajectory_type = TrajectoryType::CubicPointToPoint;
  }
  if (o.precision) p.precision = positive("precision", *o.precision);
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
  if (o.max_random) p.max_random = static_cast<int>(non_negative("max-random", *o.max_random));
  if (o.random_set) p.random_set = static_cast<int>(positive("random-set", *o.random_set));
  if (o.time_limit) p.time_limit = positive("time-limit", *o.time_limit);
  if (o.seed) p.seed = *o.seed;
}

void make_output_folder(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw InputError(path, 0, "cannot create the output folder: " + ec.message());
}

}  // namespace tvplan::cli
