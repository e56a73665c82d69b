// Holding a link of a kinematic tree at a pose (position and orientation), e.g. the feet of
// a standing humanoid at their start pose.
//
//   c(t, x) = w (|p(q) - p0|^2 + |e(R0, R(q))|^2),   e = vee(skew(R0^T R)) = sin(theta) axis
// (models/kinematic_tree.hpp: smooth at R = R0, equal to the log map to first order).
// x = [q (NQ), qd (NQ)]; 6-residual Gauss-Newton with chunked Jets over the chain.
// The held pose is the link's pose at a given posture q0. Kind: task cost.
//
//   auto foot = std::make_shared<jetddp::FramePoseHoldCost<38>>(tree, "leftFoot", q0, 1e3);
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "autodiff/sparse_jacobian.hpp"
#include "core/cost_term.hpp"
#include "core/error.hpp"
#include "costs/gauss_newton_block.hpp"
#include "models/kinematic_tree.hpp"

namespace jetddp {

// Holds a link at its pose at q0 (the file header has the cost).
template <int NQ>
class FramePoseHoldCost : public CostTerm<2 * NQ, 2 * NQ, NQ> {
 public:
  // The term it is.
  using Base = CostTerm<2 * NQ, 2 * NQ, NQ>;
  using typename Base::Control;
  using typename Base::Derivatives;
  using typename Base::State;
  // q (NQ).
  using Coordinates = Eigen::Matrix<double, NQ, 1>;

  // The tree, the held link (InvalidInput naming an unknown one), q0 and the weight w.
  FramePoseHoldCost(std::shared_ptr<const KinematicTree> tree, const std::string& link,
                    const Coordinates& q0, double weight)
      : tree_(std::move(tree)), weight_(weight) {
    require(tree_ != nullptr, "FramePoseHoldCost: no kinematic tree");
    require(tree_->coordinates() == NQ, "FramePoseHoldCost: the tree has ", tree_->coordinates(),
            " coordinates, expected ", NQ);
    require(q0.allFinite(), "FramePoseHoldCost: the posture of '", link, "' is not finite");
    require(std::isfinite(weight_) && weight_ >= 0.0,
            "FramePoseHoldCost: weight must be finite and >= 0, got ", weight_);
    link_ = tree_->linkIndex(link);
    active_ = tree_->chainCoordinates(link_);
    held_ = tree_->linkPose(link_, q0.data());
  }

  CostKind kind() const override { return CostKind::Task; }
  bool nonNegative() const override { return true; }
  std::string name() const override { return "frame_pose_hold_" + tree_->linkName(link_); }
  // The held link's index in the tree.
  int link() const { return link_; }
  // Its pose at q0.
  const FramePose<double>& heldPose() const { return held_; }

  // [position drift (m), orientation drift |e| (sin of the angle)] at x.
  Eigen::Vector2d drift(const State& x) const {
    const Eigen::Matrix<double, 6, 1> r = residual(x.data());
    return {r.template head<3>().norm(), r.template tail<3>().norm()};
  }

  double value(int, const State& x, const Control&) const override {
    return weight_ * residual(x.data()).squaredNorm();
  }

  double addDerivatives(int, const State& x, const Control&, double weight,
                        Derivatives& out) const override {
    const Coordinates q = x.template head<NQ>();
    Eigen::Matrix<double, 6, 1> r;
    Eigen::Matrix<double, 6, NQ> J;
    sparseJacobian<6, NQ>([self = this](const auto* qq) { return self->residual(qq); }, q, active_,
                          r, J);
    addGaussNewton<6, NQ>(J, r, active_, weight * weight_, out.Lx, out.Lxx);
    return weight_ * r.squaredNorm();
  }

 private:
  template <class T>
  Eigen::Matrix<T, 6, 1> residual(const T* q) const {
    const FramePose<T> X = tree_->linkPose(link_, q);
    Eigen::Matrix<T, 6, 1> r;
    for (int i = 0; i < 3; ++i) r[i] = X.p[i] - held_.p[i];
    r.template tail<3>() = orientationError(held_.R, X.R);
    return r;
  }

  std::shared_ptr<const KinematicTree> tree_;
  int link_ = 0;
  std::vector<int> active_;
  FramePose<double> held_;
  double weight_;
};

}  // namespace jetddp
