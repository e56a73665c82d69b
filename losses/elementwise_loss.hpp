// A control loss (any registered one: losses/loss_registry.hpp) applied elementwise, with
// per-control beta and lambda:
//
//   c(u)      = sum_i lambda_i l(u_i; beta_i)                        (NU controls)
//   dc/du_i   = lambda_i l'(u_i; beta_i)
//   d2c/du_i2 = max(lambda_i k(u_i; beta_i), hessian_floor)          (diagonal model)
// The elastic net (l1l2: LossKind::takesLambda2) is L1 plus lambda2_i u_i^2: value + lambda2 u^2,
// gradient + 2 lambda2 u, curvature + 2 lambda2 (lambda2 >= 0 per control, given only for l1l2;
// beta is not used).
//
// The curvature k of the quadratic model, CurvatureModel:
//   Exact   k = l''(u): the loss Hessian, as in the paper.
//   Secant  k = l'(u) / u for |u| > beta, l''(u) inside: the slope of the chord through 0.
//           Beyond the paper: for Huber and SmoothL1 the quadratic model then lies above the
//           loss (the classic IRLS / half-quadratic majoriser), so DDP's full step is not
//           undone by the kinks and the line search stops backtracking. Only the model
//           changes; values, gradients and hence the optimum are the same.
//
// The Hessian floor: L1 has zero curvature everywhere, SmoothL1 and Huber outside
// [-beta, beta]; with no other control cost Q_uu would then be singular and DDP's
// Cholesky fails. The floor (default 1e-6, documented, settable, >= 0) replaces the
// curvature where it is smaller. It changes the quadratic model only, never the cost value
// nor the gradient, so the optimum is unchanged; it acts like a tiny Levenberg term.
//
// Parameters are validated in the constructor: beta > 0, lambda >= 0, all finite, and each
// given either once (broadcast) or once per control.
//
//   jetddp::ElementwiseLoss<1> loss(jetddp::LossKind::Huber, {1e-3}, {25.0});
//   jetddp::ElementwiseLoss<1> net(jetddp::LossKind::L1L2, {1e-3}, {0.025}, 1e-6,
//                                  jetddp::CurvatureModel::Exact, {1e-4});
//   double c = loss.value(u);  loss.gradient(u);  loss.hessianDiagonal(u);
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "losses/loss_kind.hpp"

namespace jetddp {

// The floor on the loss's curvature in the quadratic model (see above).
inline constexpr double kDefaultHessianFloor = 1e-6;

// The curvature of the quadratic model outside [-beta, beta]: the loss's own l'' (exact) or the
// chord l'(u) / u (secant: a majorant of Huber and SmoothL1).
enum class CurvatureModel { Exact, Secant };

// "exact" or "secant".
inline std::string to_string(CurvatureModel model) {
  return model == CurvatureModel::Exact ? "exact" : "secant";
}

// The model named `name`; InvalidInput naming it otherwise.
inline CurvatureModel parseCurvatureModel(const std::string& name) {
  if (name == "exact") return CurvatureModel::Exact;
  if (name == "secant") return CurvatureModel::Secant;
  throw InvalidInput(concat("unknown curvature model '", name, "': expected exact or secant"));
}

// sum_i lambda_i l(u_i; beta_i) (+ lambda2_i u_i^2 for the elastic net) over NU controls, with
// its gradient and floored curvature (the file header has the maths).
template <int NU>
class ElementwiseLoss {
 public:
  using Control = Eigen::Matrix<double, NU, 1>;  // u (NU)

  // beta, lambda (and lambda2): one value for every control, or NU; validated here.
  ElementwiseLoss(LossKind kind, const std::vector<double>& beta, const std::vector<double>& lambda,
                  double hessian_floor = kDefaultHessianFloor,
                  CurvatureModel curvature = CurvatureModel::Exact,
                  const std::vector<double>& lambda2 = {})
      : kind_(kind),
        beta_(expand(beta, "beta")),
        lambda_(expand(lambda, "lambda")),
        lambda2_(lambda2.empty() ? Control::Zero() : expand(lambda2, "lambda2")),
        floor_(hessian_floor),
        curvature_(curvature) {
    require(kind.takesLambda2() || lambda2.empty(), "loss ", to_string(kind),
            ": lambda2 applies to l1l2 only");
    for (int i = 0; i < NU; ++i) {
      require(std::isfinite(beta_[i]) && beta_[i] > 0.0, "loss ", to_string(kind),
              ": beta must be finite and > 0, got ", beta_[i], " for control ", i);
      require(std::isfinite(lambda_[i]) && lambda_[i] >= 0.0, "loss ", to_string(kind),
              ": lambda must be finite and >= 0, got ", lambda_[i], " for control ", i);
      require(std::isfinite(lambda2_[i]) && lambda2_[i] >= 0.0, "loss ", to_string(kind),
              ": lambda2 must be finite and >= 0, got ", lambda2_[i], " for control ", i);
    }
    require(std::isfinite(floor_) && floor_ >= 0.0,
            "loss: hessian floor must be finite and >= 0, got ", floor_);
  }

  // Which loss.
  LossKind kind() const { return kind_; }
  // Its width per control.
  const Control& beta() const { return beta_; }
  // Its weight per control.
  const Control& lambda() const { return lambda_; }
  // The elastic net's quadratic weight.
  const Control& lambda2() const { return lambda2_; }
  // The curvature floor.
  double hessianFloor() const { return floor_; }
  // The curvature model: exact or secant.
  CurvatureModel curvatureModel() const { return curvature_; }

  // sum_i lambda_i l(u_i; beta_i) + lambda2_i u_i^2.
  double value(const Control& u) const {
    double sum = 0.0;
    for (int i = 0; i < NU; ++i)
      sum += lambda_[i] * scalarValue(u[i], beta_[i]) + lambda2_[i] * u[i] * u[i];
    return sum;
  }
  // Its gradient in u.
  Control gradient(const Control& u) const {
    Control g;
    for (int i = 0; i < NU; ++i)
      g[i] = lambda_[i] * scalarGradient(u[i], beta_[i]) + 2.0 * lambda2_[i] * u[i];
    return g;
  }
  // The floored curvature of the model (the diagonal of the Hessian model).
  Control hessianDiagonal(const Control& u) const {
    Control h;
    for (int i = 0; i < NU; ++i) {
      const double x = u[i], beta = beta_[i];
      const bool chord = curvature_ == CurvatureModel::Secant && (x > beta || x < -beta);
      const double k = chord ? scalarGradient(x, beta) / x : scalarHessian(x, beta);
      const double curvature = lambda_[i] * k + 2.0 * lambda2_[i];
      h[i] = curvature < floor_ ? floor_ : curvature;
    }
    return h;
  }

  // l, l', l'' of this loss at one control (losses/loss_kind.hpp dispatches statically).
  double scalarValue(double x, double beta) const {
    return kind_.visit([&](auto loss) { return decltype(loss)::value(x, beta); });
  }
  // l'(x; beta).
  double scalarGradient(double x, double beta) const {
    return kind_.visit([&](auto loss) { return decltype(loss)::gradient(x, beta); });
  }
  // l''(x; beta) (one-sided at a kink: the loss's own convention).
  double scalarHessian(double x, double beta) const {
    return kind_.visit([&](auto loss) { return decltype(loss)::hessian(x, beta); });
  }

 private:
  Control expand(const std::vector<double>& values, const char* what) const {
    require(values.size() == 1 || values.size() == static_cast<std::size_t>(NU), "loss ",
            to_string(kind_), ": ", what, " needs ", perControlCount(NU), ", got ", values.size());
    Control out;
    for (int i = 0; i < NU; ++i) out[i] = values.size() == 1 ? values[0] : values[i];
    return out;
  }

  LossKind kind_;
  Control beta_;
  Control lambda_;
  Control lambda2_;
  double floor_;
  CurvatureModel curvature_;
};

}  // namespace jetddp
