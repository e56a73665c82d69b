// The default demo in C++: swing a cart-pole up with a sparse (Huber) control cost.
//
// This is what `jetddp solve` runs with no flags, written out with the library's API:
// build the problem of the paper's experiment A, solve it with FDDP, inspect the result.
// With an argument, writes the run folder of `jetddp solve --out` there (scripts/plot_run.py
// draws it), with the scene and the page that plays it (view.html). Exits 1 if the pole does not
// end upright.
//
//   build/examples/cartpole_swingup [OUTDIR]
#include <cmath>
#include <iostream>

#include "io/run_folder.hpp"
#include "io/summarize.hpp"
#include "losses/sparsity.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "solvers/ddp_solver.hpp"
#include "view/model_scenes.hpp"
#include "view/view_page.hpp"

int main(int argc, char** argv) {
  // 1. The problem: 200 knots of 0.01 s, explicit Euler, terminal cost 100 |x_N - goal|^2,
  //    control cost lambda * Huber(u; beta) with beta = 1e-3, lambda = 25 (docs/problems.md,
  //    section 4).
  jetddp::CartPoleSwingUpSettings settings;
  settings.control.loss = jetddp::LossKind::Huber;
  settings.control.beta = {1e-3};
  settings.control.lambda = {25.0};
  const jetddp::CartPoleProblem problem = jetddp::makeCartPoleSwingUp(settings);

  // 2. The solver: FDDP, the paper's initial regularisation, stopping tolerances.
  jetddp::SolverOptions options;
  options.kind = jetddp::SolverKind::Fddp;
  options.reg_init = 0.1;
  options.max_iterations = 1000;
  options.gradient_tolerance = 1e-5;
  options.cost_tolerance = 1e-6;
  jetddp::DdpSolver<jetddp::CartPoleModel> solver(problem, options);

  // 3. Solve from zero controls; the result says why it stopped.
  const jetddp::SolverResult result = solver.solve();
  const auto& traj = solver.solution();
  const Eigen::Vector4d& x_final = traj.X.back();

  // 4. Sparsity: how many controls are (numerically) zero.
  const std::size_t zeros = jetddp::countZeroControls(traj.U, Eigen::Matrix<double, 1, 1>(1e-3));
  std::cout << "status: " << to_string(result.status) << " (" << result.message << ")\n"
            << "iterations: " << result.iterations << ", cost " << result.cost << ", time "
            << result.wall_time_s << " s\n"
            << "final state: " << x_final.transpose() << "\n"
            << "zero controls: " << zeros << " of " << traj.U.size() << "\n";

  // 5. The same files as the program writes, for this or any model.
  if (argc > 1) {
    jetddp::RunLabels labels;
    labels.problem = "cartpole";
    labels.solver = "fddp";
    labels.integrator = "euler";
    const jetddp::SolveSummary summary =
        jetddp::summarize(problem, result, traj, jetddp::cartPoleGoal(), labels);
    // With the model's scene: also scene.json and view.html (open it in a browser).
    jetddp::writeRunFolder(argv[1], summary, problem, traj, result.history,
                           jetddp::cartPoleScene(problem.model.model, settings.force_limit));
    std::cout << "wrote " << argv[1]
              << "/summary.json, trajectory.csv, iterations.csv, scene.json, view.html\n";
  }

  const bool upright = std::abs(x_final[1] - M_PI) < 1e-2 && std::abs(x_final[2]) < 1e-2 &&
                       std::abs(x_final[3]) < 1e-2;
  return upright ? 0 : 1;
}
