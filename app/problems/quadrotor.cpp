// --problem quadrotor: a flight to a hover pose with sparse rotor commands
// (problems/quadrotor_flight.hpp), started from hover thrust.
#include "app/run_solver.hpp"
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
  e.flags = {{"--target", "X,Y,Z", "hover position to reach in m", "1,0.5,0.3"},
             {"--yaw", "RAD", "heading to reach about z", "0.5"}};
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
    const Scene scene = quadrotorScene(problem.model, upperBounds(problem)[0], s.target);
    return withScene<QuadrotorProblem>(
        preparedProblem(std::move(problem), quadrotorFlightGoal(s), run, NoExtras{}, hover), scene);
  };
  return e;
}

}  // namespace
JETDDP_REGISTER_PROBLEM(quadrotorEntry)
}  // namespace jetddp
