// Writing a new model from scratch: a unicycle parked with sparse controls.
//
// Everything a user writes is in this file: the model (a struct with its sizes and one
// templated step), a custom cost (a templated residual), the derivative check, the solve.
// Nothing in the library needs to change. With an argument, writes the run folder there with
// the unicycle's own scene (a few lines: which state moves which body), so that `jetddp view
// DIR` or DIR/view.html plays it. Exits 1 if the unicycle misses its parking spot.
//
//   build/examples/custom_model [OUTDIR]
#include <cmath>
#include <iostream>
#include <memory>

#include "autodiff/derivative_check.hpp"
#include "costs/autodiff_cost.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "io/summarize.hpp"
#include "losses/sparsity.hpp"
#include "solvers/ddp_solver.hpp"
#include "view/view_page.hpp"

// State [px, py, heading], control [forward speed, turn rate]. Written once for any scalar T:
// double for values, ceres::Jet for derivatives. Constants stay plain doubles in expressions.
struct Unicycle {
  static constexpr int NX = 3, NU = 2;
  template <class T>
  Eigen::Matrix<T, 3, 1> step(const Eigen::Matrix<T, 3, 1>& x, const Eigen::Matrix<T, 2, 1>& u,
                              double dt) const {
    using std::cos;
    using std::sin;
    Eigen::Matrix<T, 3, 1> next;
    next[0] = x[0] + dt * u[0] * cos(x[2]);
    next[1] = x[1] + dt * u[0] * sin(x[2]);
    next[2] = x[2] + dt * u[1];
    return next;
  }
};

// A custom running cost: stay near the line y = x (a lane), as a weighted residual.
struct StayInLane {
  template <class T>
  Eigen::Matrix<T, 1, 1> operator()(int /*knot*/, const Eigen::Matrix<T, 3, 1>& x,
                                    const Eigen::Matrix<T, 2, 1>& /*u*/) const {
    return Eigen::Matrix<T, 1, 1>((x[1] - x[0]) / std::sqrt(2.0));
  }
};

// What the viewer draws: a body on the plane, moved by the states (px, py, heading), an arrow
// for the forward speed (control 0); the parking
// spot and the lane y = x.
jetddp::Scene unicycleScene(const Eigen::Vector3d& goal) {
  jetddp::Scene s;
  s.title = "unicycle";
  const int body = s.addFrame("body", -1, jetddp::SceneJoint::planar(0, 1, 2));
  s.addBox(body, {0.0, 0.0, 0.05}, {0.3, 0.18, 0.1}, "#4c72b0");
  s.addArrow(body, {0.15, 0.0, 0.05}, {1.0, 0.0, 0.0}, 0, 0.0, 0.5, 0.015);
  s.addMarker(-1, {goal[0], goal[1], 0.05}, 0.06, "#2ca02c", "parking spot");
  s.paths.push_back({{{-0.5, -0.5, 0.0}, {2.5, 2.5, 0.0}}, "#9a9a9a"});
  s.traces.push_back(body);
  s.grid_size = 6.0;
  s.view_direction = {0.3, -1.0, 1.2};
  return s;
}

int main(int argc, char** argv) {
  using Space = jetddp::EuclideanSpace<3>;
  const Unicycle model;

  // Check the Jet derivatives of the new model against central finite differences.
  const jetddp::DerivativeCheck check = jetddp::checkDynamicsDerivatives(
      model, Eigen::Vector3d(0.3, -0.2, 0.7), Eigen::Vector2d(1.5, -0.4), 0.05);
  std::cout << "derivative check: " << check.report() << "\n";
  if (!check.passed(1e-6)) return 1;

  // Drive from the origin (heading +x) to (2, 2) heading +y in 4 s.
  jetddp::ShootingProblem<Unicycle> problem(model, 81, 0.05, Eigen::Vector3d::Zero());
  problem.running.push_back(std::make_shared<jetddp::AutoDiffResidualCost<StayInLane, Space, 2, 1>>(
      StayInLane{}, Eigen::Matrix<double, 1, 1>(1.0), jetddp::CostKind::Task, "lane"));
  problem.running.push_back(std::make_shared<jetddp::ControlLossCost<3, 3, 2>>(
      Eigen::Vector2d::Zero(),
      jetddp::ElementwiseLoss<2>(jetddp::LossKind::PseudoHuber, {1e-2}, {0.5, 0.1})));
  const Eigen::Vector3d goal(2.0, 2.0, M_PI / 2);
  problem.terminal.push_back(std::make_shared<jetddp::StateTrackingCost<Space, 2>>(
      goal, Eigen::Vector3d::Constant(200.0)));

  jetddp::SolverOptions options;
  options.kind = jetddp::SolverKind::Ddp;  // full DDP: the unicycle's step is scalar code
  options.reg_init = 1e-3;
  options.gradient_tolerance = 1e-8;
  options.cost_tolerance = 1e-12;  // stop on the gradient rule only
  jetddp::DdpSolver<Unicycle> solver(problem, options);
  const jetddp::SolverResult result = solver.solve();
  const auto& traj = solver.solution();

  const double error = (traj.X.back() - goal).norm();
  std::cout << "status: " << to_string(result.status) << " after " << result.iterations
            << " iterations, cost " << result.cost << "\n"
            << "final pose: " << traj.X.back().transpose() << " (error " << error << ")\n"
            << "controls below 1e-2: " << jetddp::countSmallControls(traj.U, 1e-2) << " of "
            << 2 * traj.U.size() << "\n";
  if (argc > 1) {
    jetddp::RunLabels labels;
    labels.problem = "unicycle";
    labels.solver = "ddp";
    labels.integrator = "euler";
    const jetddp::SolveSummary summary = jetddp::summarize(problem, result, traj, goal, labels);
    jetddp::writeRunFolder(argv[1], summary, problem, traj, result.history, unicycleScene(goal));
    std::cout << "wrote " << argv[1] << " (view.html plays it)\n";
  }
  return result.converged() && error < 5e-2 ? 0 : 1;
}
