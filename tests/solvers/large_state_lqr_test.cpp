// The backward pass for large states (48 tangent coordinates or more: column halves, on one or
// two threads) is exact on a linear-quadratic problem: one iLQR iteration reproduces the
// Riccati solution computed here, both when Fx and Fu are mostly zeros (a double integrator:
// the column-sparse products, solvers/column_sparse_products.hpp) and when they are dense (a
// random linear system: Eigen's blocked products), with the same bits on 1 and 2 threads.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstring>
#include <random>

#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "solvers/ddp_solver.hpp"
#include "tests/solvers/same_bits.hpp"
#include "tests/support/tight_options.hpp"

namespace jetddp {
namespace {

constexpr int kNx = 48, kNu = 8;
constexpr int kKnots = 12;
constexpr double kDt = 0.1;
using MatA = Eigen::Matrix<double, kNx, kNx>;
using MatB = Eigen::Matrix<double, kNx, kNu>;
using VecX = Eigen::Matrix<double, kNx, 1>;
using VecU = Eigen::Matrix<double, kNu, 1>;

// x+ = A x + B u, differentiated by Jets like any user's model.
struct LinearSystem {
  static constexpr int NX = kNx, NU = kNu;
  MatA A;
  MatB B;
  template <class T>
  Eigen::Matrix<T, NX, 1> step(const Eigen::Matrix<T, NX, 1>& x, const Eigen::Matrix<T, NU, 1>& u,
                               double) const {
    // Entry by entry: A.cast<T>() would put a 48 x 48 matrix of Jets on the stack.
    Eigen::Matrix<T, NX, 1> out;
    for (int i = 0; i < NX; ++i) {
      T sum(0.0);
      for (int j = 0; j < NX; ++j) sum += A(i, j) * x[j];
      for (int j = 0; j < NU; ++j) sum += B(i, j) * u[j];
      out[i] = sum;
    }
    return out;
  }
};
using Problem = ShootingProblem<LinearSystem>;

struct Weights {
  VecX q, qf;
  VecU r;
};

Problem makeLqr(const LinearSystem& model, const Weights& w, const VecX& x0) {
  Problem p(model, kKnots, kDt, x0);
  using Space = EuclideanSpace<kNx>;
  p.running.push_back(std::make_shared<StateTrackingCost<Space, kNu>>(VecX::Zero(), w.q));
  p.running.push_back(std::make_shared<ControlLossCost<kNx, kNx, kNu>>(
      w.r, ElementwiseLoss<kNu>(LossKind::L2, {1.0}, {0.0}, 0.0)));
  p.terminal.push_back(std::make_shared<StateTrackingCost<Space, kNu>>(VecX::Zero(), w.qf));
  return p;
}

// The Riccati controls of J = sum dt (x^T Q x + u^T R u) + x_N^T Qf x_N.
std::vector<VecU> riccatiControls(const LinearSystem& m, const Weights& w, const VecX& x0) {
  MatA P = w.qf.asDiagonal();
  std::vector<Eigen::Matrix<double, kNu, kNx>> K(kKnots - 1);
  for (int t = kKnots - 2; t >= 0; --t) {
    const Eigen::Matrix<double, kNu, kNu> S =
        kDt * Eigen::Matrix<double, kNu, kNu>(w.r.asDiagonal()) + m.B.transpose() * P * m.B;
    K[t] = S.ldlt().solve(m.B.transpose() * P * m.A);
    P = kDt * MatA(w.q.asDiagonal()) + m.A.transpose() * P * (m.A - m.B * K[t]);
  }
  std::vector<VecU> U(kKnots - 1);
  VecX x = x0;
  for (int t = 0; t + 1 < kKnots; ++t) {
    U[t] = -K[t] * x;
    x = m.A * x + m.B * U[t];
  }
  return U;
}

void expectExactOnOneAndTwoThreads(const LinearSystem& model) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  Weights w;
  for (int i = 0; i < kNx; ++i) w.q[i] = uniform(rng), w.qf[i] = 20.0 * uniform(rng);
  for (int i = 0; i < kNu; ++i) w.r[i] = 0.1 * uniform(rng);
  VecX x0;
  for (int i = 0; i < kNx; ++i) x0[i] = uniform(rng) - 1.25;
  const Problem p = makeLqr(model, w, x0);
  SolverOptions o = tightOptions();
  o.kind = SolverKind::Ilqr;
  o.reg_init = 0.0;
  o.reg_min = 1e-14;
  o.max_iterations = 1;
  o.threads = 1;
  SolverResult one;
  const auto reference = solveForBits(p, o, false, one);
  ASSERT_EQ(one.iterations, 1) << one.message;
  EXPECT_EQ(one.history[0].step_length, 1.0);
  const auto U = riccatiControls(model, w, x0);
  double worst = 0.0, largest = 0.0;
  for (int t = 0; t + 1 < kKnots; ++t) {
    worst = std::max(worst, (reference.U[t] - U[t]).cwiseAbs().maxCoeff());
    largest = std::max(largest, U[t].cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-8 * (1.0 + largest));
  EXPECT_GT(largest, 0.1);  // the controls are not trivially zero
  o.threads = 2;
  SolverResult two;
  const auto teamed = solveForBits(p, o, false, two);
  EXPECT_EQ(std::memcmp(&two.cost, &one.cost, sizeof(double)), 0);
  EXPECT_TRUE(bitwiseEqual(teamed.U, reference.U));
  EXPECT_TRUE(bitwiseEqual(teamed.X, reference.X));
}

TEST(LargeStateLqr, ColumnSparseDoubleIntegratorIsExactInOneIteration) {
  LinearSystem m;
  m.A.setIdentity();
  m.A.topRightCorner<kNx / 2, kNx / 2>().diagonal().setConstant(kDt);
  m.B.setZero();
  for (int i = 0; i < kNu; ++i) m.B(kNx / 2 + 3 * i, i) = kDt;
  expectExactOnOneAndTwoThreads(m);
}

TEST(LargeStateLqr, DenseSystemIsExactInOneIteration) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  LinearSystem m;
  for (int j = 0; j < kNx; ++j)
    for (int i = 0; i < kNx; ++i) m.A(i, j) = (i == j ? 1.0 : 0.0) + 0.02 * n(rng);
  for (int j = 0; j < kNu; ++j)
    for (int i = 0; i < kNx; ++i) m.B(i, j) = 0.1 * n(rng);
  expectExactOnOneAndTwoThreads(m);
}

}  // namespace
}  // namespace jetddp
