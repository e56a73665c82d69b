// --problem satellite: the spec's experiment B (problems/satellite_tracking.hpp), with the
// per-thruster impulses and the stage-end tracking errors in the summary.
#include <cmath>

#include "app/run_solver.hpp"
#include "problems/satellite_tracking.hpp"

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

ProblemEntry satelliteEntry() {
  ProblemEntry e;
  e.name = "satellite";
  e.description = "18 thrusters tracking 4 stages on SE(3), 1400 knots (spec section 5)";
  e.integrator_choice = false;
  e.flags = {{"--urdf", "PATH",
              "the model (default: the shipped numbers, as in data/satellite/satellite.urdf)", ""},
             {"--reference", "PATH",
              "per-knot tracking reference CSV (default: the generated 4 stages, "
              "as in data/satellite/com_tracking_reference.csv)",
              ""}};
  e.defaults = [](LossKind loss) {
    const SatelliteTrackingSettings s;
    ProblemDefaults d;
    d.options = satelliteTrackingSolverOptions();
    d.control = s.control;
    d.control.loss = loss;
    d.knots = s.knots;
    d.dt = s.dt;
    d.integrator = "semi-implicit-euler";
    d.umin = {0.0};
    d.umax = {s.main_thrust_limit, s.main_thrust_limit};
    for (int i = 2; i < kSatelliteThrusters; ++i) d.umax.push_back(s.steering_thrust_limit);
    return d;
  };
  e.prepare = [](const ArgParser& args, const RunSettings& run) {
    SatelliteTrackingSettings s;
    s.control = run.control;
    s.knots = run.knots;
    s.dt = run.dt;
    s.urdf = args.value("--urdf", "");
    s.reference_csv = args.value("--reference", "");
    std::vector<RigidBodyState> references;
    SatelliteProblem problem = makeSatelliteTracking(s, &references);
    return preparedProblem(std::move(problem), references.back(), run, satelliteExtras);
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(satelliteEntry)
}  // namespace jetddp
