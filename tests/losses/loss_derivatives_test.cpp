// Every loss against central finite differences: both sides of each kink, at 0, and at
// seeded random points; plus known values and continuity at the kinks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "losses/huber.hpp"
#include "losses/l1.hpp"
#include "losses/l2.hpp"
#include "losses/log_cosh.hpp"
#include "losses/loss_kind.hpp"
#include "losses/pseudo_huber.hpp"
#include "losses/smooth_l1.hpp"

namespace jetddp {
namespace {

// Central differences with a step well inside the smooth piece around x: 1e-3 of the
// distance to the nearest kink (+-beta, and 0 for L1), so no difference straddles a kink.
struct Probe {
  double x, step;
};

std::vector<Probe> probes(double beta, bool kink_at_zero, unsigned seed) {
  std::vector<double> points = {0.0};
  for (double kink : {-beta, beta})
    for (double offset : {-1e-3, 1e-3}) points.push_back(kink + offset * beta);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> wide(-5.0, 5.0), near(-3.0, 3.0);
  for (int i = 0; i < 25; ++i) {
    points.push_back(wide(rng));
    points.push_back(beta * near(rng));
  }
  std::vector<Probe> out;
  for (double x : points) {
    double distance = std::min(std::abs(x - beta), std::abs(x + beta));
    if (kink_at_zero && x != 0.0) distance = std::min(distance, std::abs(x));
    out.push_back({x, 1e-3 * std::min(distance, 1.0)});
  }
  return out;
}

template <class Loss>
void checkDerivatives(bool kink_at_zero) {
  for (double beta : {1e-3, 0.5, 1.0, 2.0}) {
    for (const Probe& p : probes(beta, kink_at_zero, 42)) {
      const double x = p.x, h = p.step;
      const double fd_gradient = (Loss::value(x + h, beta) - Loss::value(x - h, beta)) / (2 * h);
      const double fd_hessian =
          (Loss::gradient(x + h, beta) - Loss::gradient(x - h, beta)) / (2 * h);
      const double g = Loss::gradient(x, beta), H = Loss::hessian(x, beta);
      EXPECT_NEAR(g, fd_gradient, 1e-6 * std::max(1.0, std::abs(g)))
          << "gradient at x = " << x << ", beta = " << beta;
      // At L1's kink the curvature is a Dirac: no finite difference to compare with.
      if (kink_at_zero && x == 0.0) continue;
      EXPECT_NEAR(H, fd_hessian, 1e-6 * std::max(1.0, std::abs(H)))
          << "hessian at x = " << x << ", beta = " << beta;
    }
  }
}

TEST(LossDerivatives, L2MatchesFiniteDifferences) { checkDerivatives<L2Loss>(false); }
TEST(LossDerivatives, L1MatchesFiniteDifferences) { checkDerivatives<L1Loss>(true); }
TEST(LossDerivatives, SmoothL1MatchesFiniteDifferences) { checkDerivatives<SmoothL1Loss>(false); }
TEST(LossDerivatives, HuberMatchesFiniteDifferences) { checkDerivatives<HuberLoss>(false); }
TEST(LossDerivatives, PseudoHuberMatchesFiniteDifferences) {
  checkDerivatives<PseudoHuberLoss>(false);
}

TEST(LossDerivatives, LogCoshMatchesFiniteDifferences) { checkDerivatives<LogCoshLoss>(false); }

// Every registered loss, so that a new one is checked without a test of its own: the kink at
// zero is the one its traits declare (an exact part of width 0).
TEST(LossDerivatives, EveryRegisteredLossMatchesFiniteDifferences) {
  for (LossKind kind : LossKind::all()) {
    SCOPED_TRACE(to_string(kind));
    kind.visit([](auto loss) {
      using Loss = decltype(loss);
      const auto kink = Loss::kink(1.0, 1.0);
      checkDerivatives<Loss>(kink && kink->width == 0.0);
    });
  }
}

TEST(LossValues, LogCoshKnownValuesAndNoOverflow) {
  // beta^2 log cosh(x / beta): x^2 / 2 near 0 to full precision, beta |x| - beta^2 log 2 far.
  EXPECT_NEAR(LogCoshLoss::value(1e-9, 1.0) / 5e-19, 1.0, 1e-12);
  EXPECT_NEAR(LogCoshLoss::value(1.0, 1.0), std::log(std::cosh(1.0)), 1e-15);
  EXPECT_NEAR(LogCoshLoss::value(-3.0, 0.5), 0.25 * std::log(std::cosh(6.0)), 1e-14);
  EXPECT_NEAR(LogCoshLoss::value(1e3, 1e-3), 1e-3 * 1e3 - 1e-6 * std::log(2.0), 1e-15);
  EXPECT_TRUE(std::isfinite(LogCoshLoss::value(1e300, 1e-3)));
  // Continuous where the two forms of the value meet (|x / beta| = 20).
  EXPECT_NEAR(LogCoshLoss::value(20.0 * (1 - 1e-15), 1.0), LogCoshLoss::value(20.0, 1.0), 1e-13);
  EXPECT_NEAR(LogCoshLoss::gradient(1e3, 0.5), 0.5, 1e-15);
  EXPECT_EQ(LogCoshLoss::gradient(0.0, 0.5), 0.0);
  EXPECT_EQ(LogCoshLoss::hessian(0.0, 0.5), 1.0);
  EXPECT_EQ(LogCoshLoss::hessian(1e3, 1e-3), 0.0);  // sech^2 underflows, never NaN
  // Symmetric, and both sides of 0 agree to the curvature 1.
  for (double x : {1e-7, 1e-3, 0.3, 7.0}) {
    EXPECT_EQ(LogCoshLoss::value(-x, 0.5), LogCoshLoss::value(x, 0.5));
    EXPECT_EQ(LogCoshLoss::gradient(-x, 0.5), -LogCoshLoss::gradient(x, 0.5));
  }
  EXPECT_NEAR(LogCoshLoss::gradient(1e-6, 1.0), 1e-6, 1e-18);
  EXPECT_NEAR(LogCoshLoss::gradient(-1e-6, 1.0), -1e-6, 1e-18);
}

TEST(LossValues, KnownValues) {
  EXPECT_DOUBLE_EQ(L2Loss::value(-3.0, 1.0), 9.0);
  EXPECT_DOUBLE_EQ(L1Loss::value(-3.0, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(SmoothL1Loss::value(0.5, 1.0), 0.125);
  EXPECT_DOUBLE_EQ(SmoothL1Loss::value(3.0, 1.0), 2.5);
  EXPECT_DOUBLE_EQ(HuberLoss::value(0.5, 1.0), 0.125);
  EXPECT_DOUBLE_EQ(HuberLoss::value(-3.0, 2.0), 2.0 * (3.0 - 1.0));
  EXPECT_NEAR(PseudoHuberLoss::value(1.0, 1.0), std::sqrt(2.0) - 1.0, 1e-15);
  // Far from 0 the pseudo-Huber slope tends to beta, its curvature to 0.
  EXPECT_NEAR(PseudoHuberLoss::gradient(1e3, 0.5), 0.5, 1e-6);
  EXPECT_NEAR(PseudoHuberLoss::hessian(0.0, 0.5), 1.0, 1e-15);
  // The paper's form of the curvature, beta^4 s / (beta^2 + x^2)^2.
  const double b = 0.7, x = 1.3, s = std::sqrt(1 + x * x / (b * b));
  EXPECT_NEAR(PseudoHuberLoss::hessian(x, b), std::pow(b, 4) * s / std::pow(b * b + x * x, 2),
              1e-14);
  // Tiny |x| << beta: no cancellation in the value (x^2 / 2 to full precision).
  EXPECT_NEAR(PseudoHuberLoss::value(1e-9, 1.0) / 5e-19, 1.0, 1e-12);
}

TEST(LossValues, SubgradientAndCurvatureAtZero) {
  EXPECT_EQ(L1Loss::gradient(0.0, 1.0), 0.0);
  EXPECT_EQ(L1Loss::hessian(0.0, 1.0), 0.0);
  EXPECT_EQ(HuberLoss::gradient(0.0, 1.0), 0.0);
  EXPECT_EQ(HuberLoss::hessian(0.0, 0.1), 1.0);
  EXPECT_EQ(SmoothL1Loss::hessian(0.0, 0.1), 10.0);
}

template <class Loss>
void checkContinuityAtKinks() {
  for (double beta : {1e-3, 1.0, 3.0}) {
    for (double kink : {-beta, beta}) {
      const double h = 1e-10 * beta;
      EXPECT_NEAR(Loss::value(kink - h, beta), Loss::value(kink + h, beta), 1e-9 * beta);
      EXPECT_NEAR(Loss::gradient(kink - h, beta), Loss::gradient(kink + h, beta), 1e-8);
    }
  }
}
TEST(LossValues, SmoothL1IsC1AtKinks) { checkContinuityAtKinks<SmoothL1Loss>(); }
TEST(LossValues, HuberIsC1AtKinks) { checkContinuityAtKinks<HuberLoss>(); }

TEST(LossValues, CurvatureJumpsAtKinksOnTheRightSide) {
  const double beta = 0.5;
  EXPECT_EQ(HuberLoss::hessian(beta * (1 - 1e-9), beta), 1.0);
  EXPECT_EQ(HuberLoss::hessian(beta * (1 + 1e-9), beta), 0.0);
  EXPECT_EQ(SmoothL1Loss::hessian(-beta * (1 - 1e-9), beta), 2.0);
  EXPECT_EQ(SmoothL1Loss::hessian(-beta * (1 + 1e-9), beta), 0.0);
}

}  // namespace
}  // namespace jetddp
