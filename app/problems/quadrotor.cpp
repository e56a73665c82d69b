// --problem quadrotor: a flight to a hover pose with sparse rotor commands
// (problems/quadrotor_flight.hpp), started from hover thrust.
#include "app/run_solver.hpp"
#include "app/sphere_flags.hpp"
#include "constraints/state_bounds_constraint.hpp"
#include "problems/quadrotor_flight.hpp"
#include "view/model_scenes.hpp"

namespace jetddp {
namespace {

ProblemEntry quadrotorEntry() {
  ProblemEntry e;
  e.name = "quadrotor";
  e.description = "flight to a hover pose, 101 knots, rotor thrusts in [0, 2.5 x hover]";
  e.task_tolerance = 0.05;  // reached: the hover pose within 5 cm and 0.05 rad, nearly at rest
  e.integrator_choice = false;
  e.flags = {
      {"--target", "X,Y,Z", "hover position to reach in m", "1,0.5,0.3"},
      {"--yaw", "RAD", "heading to reach about z", "0.5"},
      {"--obstacle", "X,Y,Z,R",
       "a sphere (centre and radius in m) to fly around, a constraint (the augmented "
       "Lagrangian around the chosen solver)",
       "", true},
      {"--min-altitude", "H", "stay at or above height H in m at every knot, a constraint", ""}};
  e.defaults = [](LossKind loss) {
    QuadrotorFlightSettings s;
    s.control.loss = loss;
    return defaultsOf(s, quadrotorFlightSolverOptions(), {0.0},
                      {s.max_thrust_factor * s.model.hoverThrust()}, Integrator::SemiImplicitEuler);
  };
  e.prepare = [](const ArgParser& args, const RunSettings& run) {
    QuadrotorFlightSettings s;
    takeRunSettings(s, run);
    const std::vector<double> target =
        args.numbers("--target", {s.target[0], s.target[1], s.target[2]});
    if (target.size() != 3)
      throw UsageError(concat("--target needs 3 values (x,y,z in m), got ", target.size()));
    s.target = {target[0], target[1], target[2]};
    s.target_yaw = args.number("--yaw", s.target_yaw);
    const std::vector<Eigen::Vector4d> hover(static_cast<std::size_t>(std::max(s.knots - 1, 0)),
                                             Eigen::Vector4d::Constant(s.model.hoverThrust()));
    QuadrotorProblem problem = makeQuadrotorFlight(s);
    applyBounds(problem, run);
    for (const auto& c :
         keepOutSpheresFrom<RigidBodyStateSpace, 4>(args, "--obstacle", 0, "obstacle"))
      problem.constraints.push_back(c);
    if (args.has("--min-altitude")) {
      const double h = args.number("--min-altitude", 0.0);
      if (h > problem.x0[2])
        throw UsageError(
            concat("--min-altitude ", h, " m is above the start's height ", problem.x0[2], " m"));
      problem.constraints.push_back(stateBounds<RigidBodyStateSpace, 4, 1>(
          {2}, Eigen::Matrix<double, 1, 1>(h), Eigen::Matrix<double, 1, 1>(INFINITY),
          "min_altitude"));
    }
    const Scene scene = quadrotorScene(problem.model, upperBounds(problem)[0], s.target);
    return withScene<QuadrotorProblem>(
        preparedProblem(std::move(problem), quadrotorFlightGoal(s), run, NoExtras{}, hover), scene);
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(quadrotorEntry)
}  // namespace jetddp
