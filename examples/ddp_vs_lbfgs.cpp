// One problem, two solvers: BoxFDDP against NLopt's L-BFGS on single shooting.
//
// Builds the pendulum swing-up with a pseudo-Huber control cost and +-5 N m torque limits,
// solves it with the box-constrained FDDP and with L-BFGS (exact adjoint gradients, the limits
// as bound constraints), and prints both results. Exits 1 if either misses the upright goal.
#include <cmath>
#include <cstdio>

#include "losses/sparsity.hpp"
#include "problems/pendulum_swingup.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/nlopt_shooting.hpp"

int main() {
  jetddp::PendulumSwingUpSettings settings;
  settings.control.loss = jetddp::LossKind::PseudoHuber;
  settings.control.beta = {1e-2};
  settings.control.lambda = {5.0};
  const jetddp::PendulumProblem problem = jetddp::makePendulumSwingUp(settings);

  // The DDP side: BoxFDDP, box QP in every backward step.
  jetddp::SolverOptions ddp_options;
  ddp_options.kind = jetddp::SolverKind::BoxFddp;
  ddp_options.reg_init = 0.1;
  ddp_options.gradient_tolerance = 1e-7;
  ddp_options.cost_tolerance = 1e-12;  // stop on the gradient rule only
  jetddp::DdpSolver<jetddp::PendulumModel> ddp(problem, ddp_options);
  const jetddp::SolverResult ddp_result = ddp.solve();

  // The quasi-Newton side: the same problem object, controls as the only unknowns.
  jetddp::NloptOptions nlopt_options;
  nlopt_options.algorithm = "LD_LBFGS";
  nlopt_options.max_evaluations = 20000;
  jetddp::NloptShootingSolver<jetddp::PendulumModel> lbfgs(problem, nlopt_options);
  const jetddp::SolverResult lbfgs_result = lbfgs.solve();

  bool ok = true;
  std::printf("%-9s %-16s %6s %7s %12s %9s %8s\n", "solver", "status", "iters", "evals", "cost",
              "angle", "time_s");
  auto report = [&](const char* name, const jetddp::SolverResult& r, const auto& traj) {
    const double angle = traj.X.back()[0];
    std::printf("%-9s %-16s %6d %7d %12.6f %9.5f %8.4f\n", name, to_string(r.status).c_str(),
                r.iterations, r.evaluations, r.cost, angle, r.wall_time_s);
    ok = ok && std::abs(angle - M_PI) < 2e-2;
  };
  report("boxfddp", ddp_result, ddp.solution());
  report("lbfgs", lbfgs_result, lbfgs.solution());
  return ok ? 0 : 1;
}
