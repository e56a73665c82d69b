// What a control loss may say about itself beyond its value, slope and curvature: the
// defaults every loss inherits (losses/*.hpp derive from LossTraits and override what applies).
//
// A loss is a struct with static members, for l(x; beta) with x one control, beta > 0 its shape:
//   kName                        the name the program, Python, grids and files use
//   value, gradient, hessian     l, l', l'' (analytic: never differentiated with Jets)
//   kScale                       how its weight lambda compares across losses (LossScale)
//   kSparse                      it makes controls (near) zero: |u| <= beta counts as zero
//   kTakesLambda2                it has the elastic net's second weight (lambda2 u^2)
//   kink(lambda, beta)           its exact nonsmooth part, lambda l = s h(u; b) (KinkShape,
//                                losses/kinked_loss.hpp), or none: then the DDP family uses
//                                its Taylor model
//   smoothed(lambda, beta, w)    the loss the smoothing continuation solves first, its kink or
//                                well widened to at least w with its slope far from zero kept
//                                (SmoothedShape), or none
//
//   struct MyLoss : jetddp::LossTraits {      // or UnitWellLossTraits<MyLoss>
//     static constexpr const char* kName = "myloss";
//     static double value(double x, double beta);  ...
//   };
//   // and one line in losses/loss_registry.hpp
#pragma once

#include <algorithm>
#include <optional>

namespace jetddp {

// The weight scale of a loss, which sets the default lambda of a problem (one value per scale):
//   Quadratic    lambda x^2 (L2)
//   UnitWell     x^2 / 2 near 0 and slope beta far from it (Huber, pseudo-Huber, log-cosh):
//                lambda beta is its L1 weight
//   UnitSlope    slope 1 far from 0 (L1, smooth L1, the elastic net): lambda is its L1 weight
enum class LossScale { Quadratic, UnitWell, UnitSlope };

// lambda l(u; beta) = slope * h(u; width) (losses/kinked_loss.hpp: width 0 is L1).
struct KinkShape {
  double slope = 0.0;  // s >= 0
  double width = 0.0;  // b >= 0 (0: the L1 kink)
};

// The loss a smoothing stage solves instead: by name, with its shape and weight.
struct SmoothedShape {
  const char* loss = "";  // a registered loss's name
  double beta = 0.0;      // its shape
  double lambda = 0.0;    // its weight
};

// The defaults of every loss (the file header lists what each says).
struct LossTraits {
  static constexpr LossScale kScale = LossScale::UnitSlope;  // lambda is its L1 weight
  static constexpr bool kSparse = true;                      // |u| <= beta counts as zero
  static constexpr bool kTakesLambda2 = false;               // no elastic-net weight
  // No exact nonsmooth part: the DDP family uses its Taylor model.
  static std::optional<KinkShape> kink(double /*lambda*/, double /*beta*/) { return std::nullopt; }
  // No smoothed version: the continuation leaves the loss as it is.
  static std::optional<SmoothedShape> smoothed(double /*lambda*/, double /*beta*/,
                                               double /*width*/) {
    return std::nullopt;
  }
};

// The traits of a loss with a quadratic well x^2 / 2 and slope beta far from 0 (Huber,
// pseudo-Huber, log-cosh; CRTP on the loss for its name): lambda beta is its L1 weight, and
// its smoothed version widens beta to at least the width with lambda scaled by beta / beta', so
// that the slope lambda beta far from 0 stays.
template <class Loss>
struct UnitWellLossTraits : LossTraits {
  static constexpr LossScale kScale = LossScale::UnitWell;  // lambda beta is its L1 weight
  // beta widened to max(beta, width), lambda scaled by beta / beta' (the slope kept).
  static std::optional<SmoothedShape> smoothed(double lambda, double beta, double width) {
    const double wide = std::max(beta, width);
    return SmoothedShape{Loss::kName, wide, lambda * beta / wide};
  }
};

}  // namespace jetddp
