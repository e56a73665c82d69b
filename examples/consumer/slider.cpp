// A user's own model built against an installed JetDDP (jetddp::core only): a block on a
// rail with friction, pushed to x = 1 m and parked, with a sparse (Huber) force cost.
// Writes the same run folder as `jetddp solve --out` (summary.json, trajectory.csv,
// iterations.csv). Exits 1 unless the block parks within 1 cm and most forces are zero.
//
//   slider_solve OUTDIR
#include <iostream>
#include <memory>

#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "io/run_folder.hpp"
#include "io/summarize.hpp"
#include "solvers/ddp_solver.hpp"

struct Slider {
  static constexpr int NX = 2, NU = 1;
  double mass = 2.0, friction = 0.5;

  std::vector<std::string> stateNames() const { return {"position", "velocity"}; }
  std::vector<std::string> controlNames() const { return {"force"}; }

  template <class T>
  Eigen::Matrix<T, 2, 1> step(const Eigen::Matrix<T, 2, 1>& x, const Eigen::Matrix<T, 1, 1>& u,
                              double dt) const {
    Eigen::Matrix<T, 2, 1> next;
    next[1] = x[1] + dt * (u[0] - friction * x[1]) / mass;
    next[0] = x[0] + dt * next[1];
    return next;
  }
};

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: slider_solve OUTDIR\n";
    return 2;
  }
  using Control = Eigen::Matrix<double, 1, 1>;
  jetddp::ShootingProblem<Slider> problem(Slider{}, 101, 0.03, Eigen::Vector2d::Zero());
  problem.running.push_back(std::make_shared<jetddp::ControlLossCost<2, 2, 1>>(
      Control::Zero(), jetddp::ElementwiseLoss<1>(jetddp::LossKind::Huber, {1e-3}, {5.0})));
  const Eigen::Vector2d goal(1.0, 0.0);
  problem.terminal.push_back(
      std::make_shared<jetddp::StateTrackingCost<jetddp::EuclideanSpace<2>, 1>>(
          goal, Eigen::Vector2d::Constant(1000.0)));
  problem.setControlBounds(Control(-3.0), Control(3.0));

  jetddp::DdpSolver<Slider> solver(problem, jetddp::SolverOptions{});  // BoxFDDP defaults
  const jetddp::SolverResult result = solver.solve();
  jetddp::RunLabels labels;
  labels.problem = "slider";
  labels.solver = "boxfddp";
  const jetddp::SolveSummary summary =
      jetddp::summarize(problem, result, solver.solution(), goal, labels);
  jetddp::writeRunFolder(argv[1], summary, problem, solver.solution(), result.history);
  std::cout << jetddp::summaryText(summary);
  const bool ok =
      summary.final_state_error < 1e-2 && 2 * summary.zero_controls > summary.num_controls;
  return ok ? 0 : 1;
}
