// The SectionRater the planner uses: the collision rating (ch. 7), the torque and force
// rating (ch. 6) and the velocity and acceleration limit rating (limit_rating.h) of one robot
// in one scene, with the time shares of Table 9.2.
#include <chrono>
#include <functional>
#include <utility>
#include <vector>

#include "collision/collision.h"
#include "rating/collision_rating.h"
#include "rating/limit_rating.h"
#include "rating/planar_base_rating.h"
#include "rating/rating.h"
#include "rating/torque_rating.h"

namespace tvplan {

namespace {

/// A lower bound of a section's rating with these components (RatingBound::rejects_rating).
SectionRating lower_bound(double collision, double torque, double limits) {
  SectionRating r;
  r.collision = collision;
  r.torque = torque;
  r.limits = limits;
  return r;
}

class SceneSectionRater final : public SectionRater {
 public:
  SceneSectionRater(const Scene& scene, const Task& task, double precision, std::vector<Obstacle> moving_bodies)
      : scene_(scene),
        precision_(precision),
        robot_(scene.robots.at(static_cast<size_t>(task.robot))),
        world_(make_collision_world(scene, task.robot, std::move(moving_bodies))),
        collision_(make_collision_rating_data(world_)),
        torque_(make_torque_rating_data(robot_)) {}

  SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode) override {
    return rate_section(trajectory, section, mode, RatingBound{});
  }
  SectionRating rate_section(const Trajectory& trajectory, int section, SafetyDistances mode,
                             const RatingBound& bound) override {
    using Clock = std::chrono::steady_clock;
    const double p = precision_;
    SectionRating r;
    const auto tl = Clock::now();
    r.limits = rate_limits(robot_.dofs, trajectory, section).rating;  // analytic, cheap: always exact
    if (robot_.planar_base) r.limits += rate_planar_base(robot_, trajectory, section);  // issue 16
    auto t0 = Clock::now();
    stats_.limit_rating_seconds += std::chrono::duration<double>(t0 - tl).count();
    // With a bound on the whole rating, the exact limit rating counts towards the collision
    // rating's bound and the torque rating's (RatingBound::rejects_rating).
    RatingBound collision_bound;
    const RatingBound* cb = &bound;
    if (bound.rejects_rating) {
      if (bound.rejects(lower_bound(0, 0, r.limits))) {
        r.exceeded = true;  // the limits alone reject the section
        return r;
      }
      collision_bound = bound;
      collision_bound.rejects_collision = [&bound, limits = r.limits](double rc) {
        return bound.rejects(lower_bound(rc, 0, limits));
      };
      cb = &collision_bound;
    }
    CollisionRatingResult c = rate_collision(world_, collision_, trajectory, section, p, mode, *cb);
    auto t1 = Clock::now();
    r.collision = c.rating;
    r.worst_time = c.worst_time;
    r.exceeded = c.exceeded;
    r.record = std::move(c.record);
    stats_.collision_rating_seconds += std::chrono::duration<double>(t1 - t0).count();
    stats_.collision_test_seconds += c.statistics.test_seconds;
    stats_.collision_tests += c.statistics.tests;
    stats_.outcomes_taken += c.statistics.reused_outcomes + c.statistics.reused_values;
    if (c.exceeded) return r;  // the caller rejects the section whatever its torque rating
    std::function<bool(double)> torque_rejects;
    if (bound.rejects_rating)
      torque_rejects = [&bound, rc = r.collision, limits = r.limits](double rt) {
        return bound.rejects(lower_bound(rc, rt, limits));
      };
    TorqueRating t = rate_torque(robot_, torque_, trajectory, section, p, scene_.gravity, bound.termination,
                                 torque_rejects ? &torque_rejects : nullptr);
    auto t2 = Clock::now();
    r.torque = t.rating;
    stats_.torque_rating_seconds += std::chrono::duration<double>(t2 - t1).count();
    stats_.torque_evaluations += t.evaluations;
    r.exceeded = t.cut;  // a lower bound, like a cancelled rating
    return r;
  }
  const RatingStatistics& statistics() const override { return stats_; }

 private:
  const Scene& scene_;
  double precision_;  ///< p [m]
  const RobotModel& robot_;
  CollisionWorld world_;
  CollisionRatingData collision_;
  TorqueRatingData torque_;
  RatingStatistics stats_;
};

}  // namespace

std::unique_ptr<SectionRater> make_section_rater(const Scene& scene, int task, const PlannerParameters& parameters,
                                                 std::vector<Obstacle> moving_bodies) {
  if (task < 0 || task >= static_cast<int>(scene.tasks.size()))
    throw InputError(scene.source_file, 0, "task index " + std::to_string(task) + " out of range (the scene has " +
                                               std::to_string(scene.tasks.size()) + " tasks)");
  return std::make_unique<SceneSectionRater>(scene, scene.tasks[static_cast<size_t>(task)], parameters.precision,
                                             std::move(moving_bodies));
}

}  // namespace tvplan
