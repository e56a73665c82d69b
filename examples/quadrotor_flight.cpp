// A quadrotor flies 1.2 m to a new hover pose with sparse rotor commands.
//
// The model (models/quadrotor.hpp) has a unit-quaternion attitude and four bounded rotor
// thrusts; the control cost is Huber on each rotor's deviation from hover thrust, so rotors
// sit exactly at hover except for short bursts. Solved with BoxFDDP (the rotor bounds) and,
// for comparison, with full DDP (exact second-order dynamics terms, 16 nested-Jet variables;
// forward-pass clamping keeps it within the bounds).
// With an argument, writes the BoxFDDP run folder there with its scene and view.html.
// Exits 1 if either solve misses the pose by more than 2 cm / 0.02 rad or leaves the bounds.
//
//   build/examples/quadrotor_flight [OUTDIR]
#include "problems/quadrotor_flight.hpp"

#include <cmath>
#include <iostream>

#include "io/summarize.hpp"
#include "losses/sparsity.hpp"
#include "solvers/ddp_solver.hpp"
#include "view/model_scenes.hpp"
#include "view/view_page.hpp"

int main(int argc, char** argv) {
  const jetddp::QuadrotorFlightSettings settings;
  const jetddp::QuadrotorProblem problem = jetddp::makeQuadrotorFlight(settings);
  const Eigen::Matrix<double, 13, 1> goal = jetddp::quadrotorFlightGoal(settings);
  const Eigen::Vector4d hover = Eigen::Vector4d::Constant(settings.model.hoverThrust());

  // Start from hover thrust everywhere: the quadrotor stays put until the solver moves it.
  jetddp::Trajectory<13, 4> guess(problem.knots);
  for (auto& u : guess.U) u = hover;

  bool ok = true;
  for (const jetddp::SolverKind kind : {jetddp::SolverKind::BoxFddp, jetddp::SolverKind::Ddp}) {
    jetddp::SolverOptions options = jetddp::quadrotorFlightSolverOptions();
    options.kind = kind;
    // Full DDP has no box subproblem: its forward pass clamps the thrusts to their bounds.
    options.clamp_controls = kind == jetddp::SolverKind::Ddp;
    jetddp::DdpSolver<jetddp::Quadrotor> solver(problem, options);
    const jetddp::SolverResult result = solver.solve(guess, false);
    const auto& traj = solver.solution();

    const Eigen::Matrix<double, 12, 1> error =
        jetddp::RigidBodyStateSpace::difference(goal, traj.X.back());
    std::size_t at_hover = 0;
    double lowest = INFINITY, highest = -INFINITY;
    for (const auto& u : traj.U) {
      for (int i = 0; i < 4; ++i) at_hover += std::abs(u[i] - hover[i]) <= settings.control.beta[0];
      lowest = std::min(lowest, u.minCoeff());
      highest = std::max(highest, u.maxCoeff());
    }
    std::cout << to_string(kind) << ": " << to_string(result.status) << " after "
              << result.iterations << " iterations (" << result.wall_time_s << " s), cost "
              << result.cost << "\n"
              << "  position error " << error.head<3>().norm() << " m, attitude error "
              << error.segment<3>(3).norm() << " rad\n"
              << "  rotor commands within beta of hover: " << at_hover << " of "
              << 4 * traj.U.size() << "; thrust range [" << lowest << ", " << highest
              << "] N within [0, " << problem.upper[0] << "]\n";
    if (argc > 1 && kind == jetddp::SolverKind::BoxFddp) {
      jetddp::RunLabels labels;
      labels.problem = "quadrotor";
      labels.solver = "boxfddp";
      labels.integrator = "semi-implicit-euler";
      jetddp::writeRunFolder(
          argv[1], jetddp::summarize(problem, result, traj, goal, labels), problem, traj,
          result.history, jetddp::quadrotorScene(problem.model, problem.upper[0], settings.target));
      std::cout << "  wrote " << argv[1] << " (view.html plays it)\n";
    }
    ok = ok && error.head<3>().norm() < 2e-2 && error.segment<3>(3).norm() < 2e-2 &&
         lowest >= -1e-12 && highest <= problem.upper[0] + 1e-12;
  }
  return ok ? 0 : 1;
}
