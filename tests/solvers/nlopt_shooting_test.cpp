// NLopt single shooting: the adjoint gradient against finite differences, the LQR optimum,
// the cart-pole against BoxFDDP, honest statuses and the failure paths.
#include "solvers/nlopt_shooting.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "problems/cart_pole_swingup.hpp"
#include "problems/double_integrator_reach.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/support/tight_options.hpp"

namespace jetddp {
namespace {

// Controls at least 0.1 away from the kinks at +-beta, so central differences are exact.
std::vector<double> randomControlsAwayFromKinks(std::size_t n, double beta, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> magnitude(0.1, 4.0);
  std::bernoulli_distribution sign(0.5), inside(0.3);
  std::vector<double> U(n);
  for (auto& u : U) {
    const double m =
        inside(rng) && beta > 0.3 ? 0.5 * beta * magnitude(rng) / 4.0 : beta + magnitude(rng);
    u = sign(rng) ? m : -m;
  }
  return U;
}

template <class Problem>
void checkAdjointGradient(const Problem& problem, double beta, unsigned seed) {
  NloptShootingSolver<typename Problem::Model> solver(problem);
  const std::vector<double> U = randomControlsAwayFromKinks(
      static_cast<std::size_t>((problem.knots - 1) * Problem::NU), beta, seed);
  std::vector<double> g;
  const double J = solver.costAndGradient(U, &g);
  EXPECT_TRUE(std::isfinite(J));
  const double h = 1e-6;
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < U.size(); k += 7) {  // every 7th control keeps the test quick
    std::vector<double> up = U, um = U;
    up[k] += h;
    um[k] -= h;
    const double fd =
        (solver.costAndGradient(up, nullptr) - solver.costAndGradient(um, nullptr)) / (2 * h);
    worst = std::max(worst, std::abs(fd - g[k]));
    scale = std::max(scale, std::abs(g[k]));
  }
  EXPECT_LT(worst, 1e-6 * std::max(1.0, scale)) << "beta " << beta;
}

TEST(NloptShooting, AdjointGradientMatchesFiniteDifferences) {
  for (LossKind loss :
       {LossKind::L2, LossKind::L1, LossKind::SmoothL1, LossKind::Huber, LossKind::PseudoHuber}) {
    SCOPED_TRACE(to_string(loss));
    CartPoleSwingUpSettings c;
    c.control.loss = loss;
    c.control.beta = {0.5};
    c.knots = 60;
    checkAdjointGradient(makeCartPoleSwingUp(c), 0.5, 1);
    DoubleIntegratorReachSettings d;
    d.control.loss = loss;
    d.control.beta = {0.5};
    d.knots = 40;
    checkAdjointGradient(makeDoubleIntegratorReach(d), 0.5, 2);
  }
}

TEST(NloptShooting, LbfgsReachesTheLqrOptimum) {
  // Double integrator, L2 control cost, quadratic terminal cost, no bounds: an LQR problem
  // whose optimum iLQR finds exactly in one iteration (tests/solvers/lqr_test.cpp).
  DoubleIntegratorReachSettings s;
  s.control.loss = LossKind::L2;
  s.control.lambda = {0.1};
  s.control.hessian_floor = 0.0;
  auto problem = makeDoubleIntegratorReach(s);
  problem.has_bounds = false;
  SolverOptions o = tightOptions();
  o.kind = SolverKind::Ilqr;
  o.reg_init = 0.0;
  o.reg_min = 1e-14;
  o.max_iterations = 2;
  DdpSolver<DoubleIntegratorModel> exact(problem, o);
  const double optimum = exact.solve().cost;
  NloptOptions n;
  n.ftol_rel = 1e-14;
  n.max_evaluations = 20000;
  NloptShootingSolver<DoubleIntegratorModel> lbfgs(problem, n);
  const SolverResult r = lbfgs.solve();
  EXPECT_NEAR(r.cost, optimum, 1e-6 * optimum) << r.message;
}

TEST(NloptShooting, CartPoleL2WithinOnePercentOfBoxFddpAndInsideBounds) {
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::L2;
  const auto problem = makeCartPoleSwingUp(s);
  SolverOptions o = tightOptions();
  o.kind = SolverKind::BoxFddp;
  o.reg_init = 0.1;
  o.gradient_tolerance = 1e-7;
  DdpSolver<CartPoleModel> box(problem, o);
  const double reference = box.solve().cost;
  NloptShootingSolver<CartPoleModel> lbfgs(problem);
  const SolverResult r = lbfgs.solve();
  EXPECT_LT(r.cost, 1.01 * reference) << r.message;
  for (const auto& u : lbfgs.solution().U) EXPECT_LE(std::abs(u[0]), 30.0);
  EXPECT_EQ(r.evaluations, static_cast<int>(r.history.size()));
  std::cout << "[ info     ] l2: boxfddp cost " << reference << ", lbfgs cost " << r.cost << " ("
            << to_string(r.status) << ", " << r.evaluations << " evaluations)\n";
}

// One stationarity for every solver: NLopt's is the projected gradient relative to its value
// at the start (the first evaluation), as the DDP family's; its converged test stays on the
// absolute projected gradient (gradient_norm) against gradient_tolerance.
TEST(NloptShooting, StationarityIsRelativeToTheStartLikeTheDdpFamilys) {
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::L2;
  s.knots = 60;
  NloptShootingSolver<CartPoleModel> lbfgs(makeCartPoleSwingUp(s));
  const SolverResult r = lbfgs.solve();
  ASSERT_GT(r.history.size(), 2u);
  const double start = r.history.front().stop_measure;
  ASSERT_GT(start, 0.0);
  EXPECT_DOUBLE_EQ(r.history.front().stationarity, 1.0);
  EXPECT_DOUBLE_EQ(r.stationarity, r.gradient_norm / start);
  EXPECT_LT(r.stationarity, 1e-3) << r.message;
  for (const IterationRecord& e : r.history) {
    EXPECT_TRUE(std::isfinite(e.stationarity)) << e.iteration;
    EXPECT_DOUBLE_EQ(e.stationarity, e.stop_measure / start) << e.iteration;
  }
  EXPECT_EQ(r.converged(), r.gradient_norm <= NloptOptions{}.gradient_tolerance) << r.message;
}

TEST(NloptShooting, CallbackSeesEveryEvaluationAndStopsTheSolve) {
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::L2;
  const auto problem = makeCartPoleSwingUp(s);
  NloptShootingSolver<CartPoleModel> lbfgs(problem);
  std::vector<IterationRecord> seen;
  lbfgs.setCallback([&](const IterationRecord& r) {
    seen.push_back(r);
    return r.iteration < 12;
  });
  const SolverResult r = lbfgs.solve();
  EXPECT_EQ(r.status, SolverStatus::StoppedByCallback) << r.message;
  ASSERT_EQ(seen.size(), 12u);
  ASSERT_EQ(r.history.size(), 12u);  // nothing evaluated after the stop is kept
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].iteration, static_cast<int>(i) + 1);
    EXPECT_EQ(seen[i].cost, r.history[i].cost);
  }
  // The best point so far: no worse than the first evaluation (the zero controls).
  EXPECT_LE(r.cost, seen.front().cost);
  // Without a stop the callback sees the whole solve and changes nothing.
  NloptShootingSolver<CartPoleModel> plain(problem), watched(problem);
  int calls = 0;
  watched.setCallback([&](const IterationRecord&) { return ++calls > 0; });
  const SolverResult a = plain.solve(), b = watched.solve();
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(calls, b.evaluations);
}

TEST(NloptShooting, HonoursBindingBounds) {
  CartPoleSwingUpSettings s;
  s.control.loss = LossKind::Huber;  // bang-bang: the bounds bind
  NloptShootingSolver<CartPoleModel> lbfgs(makeCartPoleSwingUp(s));
  const SolverResult r = lbfgs.solve();
  double largest = 0.0;
  for (const auto& u : lbfgs.solution().U) largest = std::max(largest, std::abs(u[0]));
  EXPECT_LE(largest, 30.0);
  EXPECT_GT(largest, 29.0) << "expected the bounds to bind";
  EXPECT_TRUE(std::isfinite(r.cost));
}

TEST(NloptShooting, SparseLossStatusesAreHonest) {
  for (LossKind loss : {LossKind::Huber, LossKind::PseudoHuber, LossKind::SmoothL1}) {
    CartPoleSwingUpSettings s;
    s.control.loss = loss;
    const auto problem = makeCartPoleSwingUp(s);
    NloptOptions n;
    n.ftol_rel = 1e-6;  // loose: NLopt stops early, and must not be believed blindly
    NloptShootingSolver<CartPoleModel> lbfgs(problem, n);
    const SolverResult r = lbfgs.solve();
    ASSERT_TRUE(std::isfinite(r.cost));
    if (r.converged()) {
      // Verify the claim: the projected gradient really is small at the returned point.
      std::vector<double> U, g;
      for (const auto& u : lbfgs.solution().U) U.push_back(u[0]);
      lbfgs.costAndGradient(U, &g);
      for (std::size_t k = 0; k < U.size(); ++k) {
        const bool held = (U[k] <= -30.0 && g[k] > 0) || (U[k] >= 30.0 && g[k] < 0);
        if (!held) {
          EXPECT_LE(std::abs(g[k]), n.gradient_tolerance) << to_string(loss);
        }
      }
    } else {
      EXPECT_NE(r.message.find("NLopt"), std::string::npos) << r.message;
    }
  }
}

TEST(NloptShooting, RejectsUnknownAndDerivativeFreeAlgorithms) {
  const auto problem = makeCartPoleSwingUp();
  NloptOptions unknown;
  unknown.algorithm = "LD_NOPE";
  try {
    NloptShootingSolver<CartPoleModel> s(problem, unknown);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("unknown NLopt algorithm 'LD_NOPE'"), std::string::npos);
  }
  NloptOptions free_;
  free_.algorithm = "LN_NELDERMEAD";
  try {
    NloptShootingSolver<CartPoleModel> s(problem, free_);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("derivative-free"), std::string::npos);
  }
  NloptOptions mma;
  mma.algorithm = "LD_MMA";
  EXPECT_NO_THROW(NloptShootingSolver<CartPoleModel>(problem, mma));
  // Every supported name constructs; those that need a subsidiary optimiser (NLopt would
  // crash) or are missing from the build are refused before NLopt sees them.
  for (const char* const* n = supportedGradientAlgorithms(); *n != nullptr; ++n) {
    NloptOptions o;
    o.algorithm = *n;
    EXPECT_NO_THROW(NloptShootingSolver<CartPoleModel>(problem, o)) << *n;
  }
  for (const char* name : {"LD_AUGLAG", "LD_AUGLAG_EQ", "G_MLSL", "GD_MLSL_LDS", "GD_STOGO",
                           "GD_STOGO_RAND", "LD_LBFGS_NOCEDAL"}) {
    NloptOptions o;
    o.algorithm = name;
    EXPECT_THROW(NloptShootingSolver<CartPoleModel>(problem, o), InvalidInput) << name;
  }
  NloptOptions huge;
  huge.lbfgs_memory = 1000000000;
  EXPECT_THROW(huge.validate(), InvalidInput);
}

// x+ = x + dt u, NaN once u > 0.5: the optimiser will walk into it.
struct NanAbove {
  static constexpr int NX = 1, NU = 1;
  template <class T>
  Eigen::Matrix<T, 1, 1> step(const Eigen::Matrix<T, 1, 1>& x, const Eigen::Matrix<T, 1, 1>& u,
                              double dt) const {
    Eigen::Matrix<T, 1, 1> out;
    out[0] = x[0] + dt * u[0];
    if (valueOf(u[0]) > 0.5) out[0] = out[0] * std::numeric_limits<double>::quiet_NaN();
    return out;
  }
};

TEST(NloptShooting, NanInsideTheObjectiveIsReportedWithoutException) {
  ShootingProblem<NanAbove> p(NanAbove{}, 10, 0.1, Eigen::Matrix<double, 1, 1>(0.0));
  p.running.push_back(std::make_shared<ControlLossCost<1, 1, 1>>(
      Eigen::Matrix<double, 1, 1>(1e-3), ElementwiseLoss<1>(LossKind::L2, {1.0}, {0.0})));
  p.terminal.push_back(std::make_shared<StateTrackingCost<EuclideanSpace<1>, 1>>(
      Eigen::Matrix<double, 1, 1>(5.0), Eigen::Matrix<double, 1, 1>(100.0)));
  NloptShootingSolver<NanAbove> solver(p);
  SolverResult r;
  EXPECT_NO_THROW(r = solver.solve());
  EXPECT_EQ(r.status, SolverStatus::NonFinite) << r.message;
  EXPECT_NE(r.message.find("non-finite cost or gradient at evaluation"), std::string::npos)
      << r.message;
  EXPECT_LT(r.evaluations, 100);  // stopped, no hang
}

}  // namespace
}  // namespace jetddp
