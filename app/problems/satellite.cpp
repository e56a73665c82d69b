// --problem satellite: the paper's experiment B (problems/satellite_tracking.hpp), with the
// per-thruster impulses and the stage-end tracking errors in the summary.
#include <cmath>

#include "app/closed_loop.hpp"
#include "app/run_solver.hpp"
#include "app/sphere_flags.hpp"
#include "problems/satellite_tracking.hpp"
#include "view/model_scenes.hpp"

namespace jetddp {
namespace {

// Impulse per thruster (sum of |u| dt, N s, control order); position and orientation errors
// against the reference at the last knot and at each stage end (every 350 knots).
SummaryExtras satelliteExtras(const SatelliteProblem& problem,
                              const Trajectory<13, kSatelliteThrusters>& traj) {
  std::vector<double> impulse(kSatelliteThrusters, 0.0);
  for (const auto& u : traj.U)
    for (int i = 0; i < kSatelliteThrusters; ++i) impulse[i] += std::abs(u[i]) * problem.dt;
  std::vector<double> stage_position, stage_orientation;
  const auto* tracking =
      dynamic_cast<const StateTrackingCost<RigidBodyStateSpace, kSatelliteThrusters>*>(
          problem.running.front().get());
  Eigen::Matrix<double, 12, 1> final_error = Eigen::Matrix<double, 12, 1>::Zero();
  if (tracking != nullptr) {
    final_error =
        RigidBodyStateSpace::difference(tracking->reference(problem.knots - 1), traj.X.back());
    for (int end = 349; end < problem.knots; end += 350) {
      const auto d = RigidBodyStateSpace::difference(tracking->reference(end), traj.X[end]);
      stage_position.push_back(d.head<3>().norm());
      stage_orientation.push_back(d.segment<3>(3).norm());
    }
  }
  SummaryExtras extras;
  extras.numbers = {{"thruster_impulse_Ns", impulse},
                    {"final_position_error_m", {final_error.head<3>().norm()}},
                    {"final_orientation_error_rad", {final_error.segment<3>(3).norm()}},
                    {"stage_end_position_error_m", stage_position},
                    {"stage_end_orientation_error_rad", stage_orientation}};
  return extras;
}

// The satellite with its thrusters where the URDF puts them, and the reference's path.
Scene sceneOf(const SatelliteProblem& p, const std::vector<RigidBodyState>& reference) {
  std::vector<Eigen::Vector3d> path;
  for (const RigidBodyState& x : reference) path.push_back(x.head<3>());
  Scene scene = thrusterBodyScene(p.model, upperBounds(p), path);
  scene.title = "satellite";
  return scene;
}

ProblemEntry satelliteEntry() {
  ProblemEntry e;
  e.name = "satellite";
  e.description = "18 thrusters tracking 4 stages on SE(3), 1400 knots (the paper's experiment B)";
  e.task_tolerance =
      0.05;  // reached: the last stage's pose and twist within 0.05 (m, rad, m/s, rad/s)
  e.integrator_choice = false;
  e.flags = {{"--urdf", "PATH",
              "the model (default: the shipped numbers, as in data/satellite/satellite.urdf)", ""},
             {"--reference", "PATH",
              "per-knot tracking reference CSV (default: the generated 4 stages, "
              "as in data/satellite/com_tracking_reference.csv)",
              ""},
             {"--keep-out", "X,Y,Z,R",
              "a sphere (centre and radius in m) that the centre of mass may not enter, a "
              "constraint (the augmented Lagrangian around the chosen solver)",
              "", true}};
  e.defaults = [](LossKind loss) {
    SatelliteTrackingSettings s;
    s.control.loss = loss;
    std::vector<double> umax = {s.main_thrust_limit, s.main_thrust_limit};
    for (int i = 2; i < kSatelliteThrusters; ++i) umax.push_back(s.steering_thrust_limit);
    return defaultsOf(s, satelliteTrackingSolverOptions(), {0.0}, umax,
                      Integrator::SemiImplicitEuler);
  };
  e.prepare = [](const ArgParser& args, const RunSettings& run) {
    SatelliteTrackingSettings s;
    takeRunSettings(s, run);
    s.urdf = args.value("--urdf", "");
    s.reference_csv = args.value("--reference", "");
    std::vector<RigidBodyState> references;
    SatelliteProblem problem = makeSatelliteTracking(s, &references);
    applyBounds(problem, run);
    for (const auto& c : keepOutSpheresFrom<RigidBodyStateSpace, kSatelliteThrusters>(
             args, "--keep-out", 0, "keep_out"))
      problem.constraints.push_back(c);
    const Scene scene = sceneOf(problem, references);
    return withScene<SatelliteProblem>(
        preparedProblem(std::move(problem), references.back(), run, satelliteExtras), scene);
  };
  // Tracking the whole reference (and 10 s of holding its end) with a 100-knot (10 s) window
  // that moves every cycle; the
  // plant's mass and inertia are off by the mass error.
  e.mpc_horizon = 100;
  e.mpc_carry_regularization = true;  // its reg_init (10) would damp every cycle's 3 steps
  e.mpc_duration = SatelliteTrackingSettings{}.knots * SatelliteTrackingSettings{}.dt + 10.0;
  e.mpc = [](const ArgParser& args, const RunSettings& run, const MpcSettings& m) {
    if (args.has("--keep-out"))
      throw UsageError(
          "mpc: --keep-out applies to solve, compare, grid and path (the closed "
          "loop has no constraints yet)");
    SatelliteTrackingSettings s;
    takeRunSettings(s, run);  // knots: the window
    s.urdf = args.value("--urdf", "");
    s.reference_csv = args.value("--reference", "");
    const int cycles = static_cast<int>(std::llround(m.duration / s.dt));
    const std::vector<RigidBodyState> full = satelliteReference(s, std::max(cycles + 1, run.knots));
    SatelliteTrackingTerms terms;
    SatelliteProblem problem = makeSatelliteTracking(s, nullptr, &terms);
    applyBounds(problem, run);
    SatelliteModel plant = problem.model;
    plant.mass *= 1.0 + m.mass_error;
    plant.inertia *= 1.0 + m.mass_error;
    const int last = static_cast<int>(full.size()) - 1;
    auto at = [&full, last](int k) { return full[static_cast<std::size_t>(std::min(k, last))]; };
    auto window = [&terms, &at, h = run.knots](int k) {
      for (int j = 0; j < h; ++j) terms.running->setReference(j, at(k + j));
      terms.terminal->setReference(0, at(k + h - 1));
    };
    MpcRun out = closedLoop(problem, plant, run, m, at, window, {}, 0.1);
    out.scene_json = sceneJson(sceneOf(problem, full));
    return out;
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(satelliteEntry)
}  // namespace jetddp
