// Every loss against central finite differences: both sides of each kink, at 0, and at
// seeded random points; plus known values and continuity at the kinks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "losses/huber.hpp"
#include "losses/l1.hpp"
#include "losses/l2.hpp"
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
  // The spec's form of the curvature, beta^4 s / (beta^2 + x^2)^2.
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
