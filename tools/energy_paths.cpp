// Issue 17, item 5: the energy criterion of src/optimise (the joints' work ∫ Σ_j |τ_j·q̇_j| dt,
// no recuperation) of given base-point trajectories, joint by joint, and whether each is
// feasible (every section's mandatory ratings zero, exact safety distances). Used to ask
// whether very different paths than the planned one reach −20 % (README, optimisation).
//   energy_paths SCENE.xml BASEPOINTS.csv...
#include <cmath>
#include <cstdio>

#include "dynamics/dynamics.h"
#include "io/io.h"
#include "optimise/optimise.h"
#include "rating/rating.h"
#include "trajectory/differential_drive.h"
#include "trajectory/trajectory.h"

int main(int argc, char** argv) {
  using namespace tvplan;
  if (argc < 3) {
    std::fprintf(stderr, "usage: energy_paths SCENE.xml BASEPOINTS.csv...\n");
    return 2;
  }
  const Scene scene = load_scene(argv[1]);
  const Task& task = scene.tasks[0];
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  auto rater = make_section_rater(scene, 0, scene.parameters);
  for (int a = 2; a < argc; ++a) {
    const BasePointTrajectory bp = read_basepoints_csv(argv[a], robot);
    const auto trajectory = make_robot_trajectory(scene.parameters.trajectory_type, bp, robot);
    SampledTrajectory s = sample_trajectory(*trajectory, 0.01);
    add_efforts(robot, scene.gravity, s);
    const JointWork w = joint_work(robot, s);
    const std::vector<double>& work = w.absolute;
    const std::vector<double>& net = w.net;
    double peak = 0;
    for (size_t i = 1; i < s.t.size(); ++i)
      for (int j = 0; j < robot.num_joints(); ++j) {
        const Joint& joint = robot.joints[static_cast<size_t>(j)];
        if (std::isfinite(joint.max_effort)) peak = std::max(peak, std::abs(s.effort[i][j]) / joint.max_effort);
      }
    bool feasible = true;
    for (int k = 0; k < trajectory->num_sections() && feasible; ++k) {
      const SectionRating r = rater->rate_section(*trajectory, k, SafetyDistances::Exact, RatingBound::ceiling(0));
      feasible = !(r.exceeded || r.collision > 0 || r.torque > 0 || r.limits > 0);
    }
    double total = 0, total_net = 0;
    for (size_t j = 0; j < work.size(); ++j) total += work[j], total_net += net[j];
    std::printf("%s: energy %.3f J (net %.3f J), peak effort %.2f of the limit, %s\n", argv[a], total, total_net, peak,
                feasible ? "feasible" : "INFEASIBLE");
    for (size_t j = 0; j < work.size(); ++j) std::printf("  %s %.3f J (net %.3f)\n", robot.joints[j].name.c_str(), work[j], net[j]);
  }
  return 0;
}
