// The support polish (solvers/support_polish.hpp, SolverOptions::polish_support): with it the
// cart-pole's solves end at their optimum's sparsity pattern, not near it. Measured
// (docs/sparse_convergence.md, section 6): every setting converges in at most 250 iterations
// within 0.1% of its best known cost with at least 97% of that optimum's zeros (exact zeros for
// L1); without the polish Huber 25 stops with 146 of 153 and L1 in 293 iterations. The zero
// counts of the optima (bench/best_known_costs.csv, where the polish found the L1 optimum
// 0.3281592 with 153 exact zeros; the table had 0.3281735 with 133). Also: the quadrotor, whose
// unstable flight the polish's closed-loop rollout keeps near its linear model, and the hand
// back to DDP's iterations where the polish stops short.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "problems/cart_pole_swingup.hpp"
#include "problems/quadrotor_flight.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {
namespace {

struct Setting {
  LossKind loss;
  double lambda;
  double best_cost;  // the best known optimum
  int zeros;         // its zeros: |u| <= beta (exactly 0.0 for L1)
};

constexpr Setting kSettings[] = {
    {LossKind::Huber, 25.0, 0.3281454, 153},      {LossKind::Huber, 7.0, 0.0919353, 153},
    {LossKind::SmoothL1, 0.023, 0.3019137, 153},  {LossKind::SmoothL1, 0.01, 0.1313231, 153},
    {LossKind::PseudoHuber, 25.0, 0.3281368, 90}, {LossKind::PseudoHuber, 9.0, 0.1181915, 90},
    {LossKind::L1, 0.025, 0.3281592, 153}};

struct Outcome {
  SolverResult result;
  int zeros = 0;
};

Outcome solve(const Setting& setting, bool polish) {
  CartPoleSwingUpSettings s;
  s.control.loss = setting.loss;
  s.control.lambda = {setting.lambda};
  SolverOptions o = cartPoleSwingUpSolverOptions();
  o.polish_support = polish;
  DdpSolver<CartPoleModel> solver(makeCartPoleSwingUp(s), o);
  Outcome out{solver.solve()};
  const double beta = 1e-3;  // the cart-pole's zero criterion (docs/problems.md, section 4)
  for (const auto& u : solver.solution().U)
    out.zeros += setting.loss == LossKind::L1 ? u[0] == 0.0 : std::abs(u[0]) <= beta;
  return out;
}

TEST(SupportPolish, CartPoleSettingsEndAtTheirOptimumsPattern) {
  for (const Setting& setting : kSettings) {
    const Outcome o = solve(setting, true);
    const std::string what = to_string(setting.loss) + " " + std::to_string(setting.lambda);
    EXPECT_EQ(o.result.status, SolverStatus::Converged) << what << ": " << o.result.message;
    EXPECT_LE(o.result.iterations, 250) << what;
    EXPECT_LE(o.result.cost, setting.best_cost * 1.001) << what;
    EXPECT_GE(o.zeros, 0.97 * setting.zeros) << what;
  }
}

// Without it the stop comes with the pattern unsettled: Huber 25 with 146 of 153 zeros (95.4%).
TEST(SupportPolish, WithoutItHuber25StopsShortOfThePattern) {
  const Outcome o = solve(kSettings[0], false);
  EXPECT_LT(o.zeros, 0.97 * kSettings[0].zeros);
}

// L1: the polish ends on the optimum itself, 153 controls exactly 0.0, stationarity (the
// minimum-norm subgradient, relative) to 1e-6 where the stop without it leaves 1e-4.
TEST(SupportPolish, L1EndsOnTheExactOptimum) {
  const Outcome o = solve(kSettings[6], true);
  EXPECT_GE(o.zeros, 152);
  EXPECT_LT(o.result.cost, 0.32816);
  EXPECT_LE(o.result.stationarity, 1e-6);
  EXPECT_NE(o.result.message.find("support polished in"), std::string::npos) << o.result.message;
}

// The quadrotor (the sparse loss on the thrusts' deviation from hover): its optimum's 390
// controls in the well (bench/best_known_costs.csv, 0.0143778); measured from the solver's
// default start 164 iterations (the program's start: 136, 0.0143781, 390). With open-loop
// polish steps the flyer drifted from the linear model, the
// steps were accepted only at mu 1e-3, and the solve stopped with 381.
TEST(SupportPolish, QuadrotorEndsAtItsOptimumsPattern) {
  const QuadrotorFlightSettings settings;
  DdpSolver<Quadrotor> solver(makeQuadrotorFlight(settings), quadrotorFlightSolverOptions());
  const SolverResult& r = solver.solve();
  EXPECT_EQ(r.status, SolverStatus::Converged) << r.message;
  EXPECT_NE(r.message.find("support polished in"), std::string::npos) << r.message;
  EXPECT_LE(r.iterations, 200);
  EXPECT_LE(r.cost, 0.0143778378 * 1.001);
  const double hover = settings.model.hoverThrust(), beta = settings.control.beta[0];
  int zeros = 0;
  for (const auto& u : solver.solution().U)
    for (int i = 0; i < 4; ++i) zeros += u[i] >= hover - beta && u[i] <= hover + beta;
  EXPECT_GE(zeros, 0.97 * 390);
}

// A polish that stops short (here after one step) does not end the solve: DDP's iterations go
// on under the rule that waits for the pattern to hold, and the message says so.
TEST(SupportPolish, StoppingShortHandsBackToTheIterations) {
  CartPoleSwingUpSettings s;
  SolverOptions o = cartPoleSwingUpSolverOptions();
  o.polish_steps = 1;
  DdpSolver<CartPoleModel> solver(makeCartPoleSwingUp(s), o);
  const SolverResult& r = solver.solve();
  EXPECT_EQ(r.status, SolverStatus::Converged) << r.message;
  EXPECT_NE(r.message.find("support polished in 1 steps, ended by its step limit (DDP "
                           "iterations went on after it)"),
            std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("sparsity pattern held for"), std::string::npos);
  // The iterations after the polish ran until the pattern held (settle_iterations).
  int held = 0;
  for (auto it = r.history.rbegin(); it != r.history.rend() && it->support_changes == 0; ++it)
    ++held;
  EXPECT_GE(held, o.settle_iterations - 1);
}

}  // namespace
}  // namespace jetddp
