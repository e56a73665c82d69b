// Model-predictive control with the library: the cart-pole swung up and balanced in closed
// loop, re-solved every 10 ms from the measured state, on a plant whose masses are 10% off
// and whose input is noisy. What `jetddp mpc --problem cartpole --mass-error 0.1 --noise 0.5`
// runs, in one short file. Exits 1 unless the pole ends upright.
#include <iostream>
#include <random>

#include "problems/cart_pole_swingup.hpp"
#include "solvers/receding_horizon.hpp"

int main() {
  const jetddp::CartPoleProblem problem = jetddp::makeCartPoleSwingUp();  // 2 s horizon
  jetddp::SolverOptions options = jetddp::cartPoleSwingUpSolverOptions();

  // An offline solve to convergence gives the first guess.
  jetddp::DdpSolver<jetddp::CartPoleModel> offline(problem, options);
  offline.solve();

  // Then 3 iterations per control cycle, warm-started from the shifted last solution.
  options.max_iterations = 3;
  jetddp::RecedingHorizon<jetddp::CartPoleModel> mpc(problem, options);
  mpc.start(offline.solution());

  jetddp::CartPoleModel plant = problem.model;  // the real system differs from the model
  plant.model.cart_mass *= 1.1;
  plant.model.pole_mass *= 1.1;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.5);

  Eigen::Vector4d x = problem.x0;
  double worst_cycle = 0.0;
  for (int k = 0; k < 400; ++k) {  // 4 s
    const Eigen::Matrix<double, 1, 1> u = mpc.control(x);
    worst_cycle = std::max(worst_cycle, mpc.lastResult().wall_time_s);
    x = plant.step(x, Eigen::Matrix<double, 1, 1>(u[0] + noise(rng)), problem.dt);
  }
  const double error = (x - jetddp::cartPoleGoal()).norm();
  std::cout << "final state " << x.transpose() << " (error " << error << " from upright)\n"
            << "slowest control cycle " << worst_cycle * 1e6 << " us (the step is 10000 us)\n";
  return error < 0.1 ? 0 : 1;
}
