// The sparsity pattern of a control trajectory, and how it changes from one iteration to the
// next. Each control u_t,i (t = 0 .. N-2, i = 0 .. NU-1), e = u_t,i - c_i (c: the loss's
// reference), is in one of four pattern states:
//   zero       e == 0.0 exactly when the zeros are exact (an L1 kink: L1, the elastic net),
//              else |e| <= beta_i (the paper's zero criterion: Huber, SmoothL1, PseudoHuber;
//              compared in u, losses/sparsity.hpp's inZeroWell)
//   at lower   u_t,i <= lower_i and not zero      (bounded problems only)
//   at upper   u_t,i >= upper_i and not zero
//   free       anything else
// update(U) counts the zeros (exact and within beta, for the logs), the bound contacts and the
// controls whose pattern state changed since the last update. Why this pattern and no finer
// one: a thruster that flickers between u = 0 at its lower bound and u = 1e-6 is off either
// way, and a Huber control that crosses no beta has not changed the pattern. The DDP solvers
// log these per iteration (IterationRecord) and do not stop on a small cost change until the
// pattern has held for SolverOptions::settle_iterations iterations. Buffers are allocated once;
// update() allocates nothing.
//
//   jetddp::SupportTracker<1> s(199, beta, center, lower, upper, true, false);
//   s.reset(traj.U);  ...  const jetddp::SupportCounts& c = s.update(traj.U);
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "losses/group_loss.hpp"
#include "losses/kinked_loss.hpp"
#include "losses/sparsity.hpp"

namespace jetddp {

// The support's counts after an update.
struct SupportCounts {
  int exact_zero = 0;   // e == 0.0
  int within_beta = 0;  // |e| <= beta, exact zeros included
  int at_bound = 0;     // at a bound and not zero
  int changed = 0;      // controls whose pattern state changed since the last update
};

// Each control's state (zero, at a bound, free) and its changes (file header).
template <int NU>
class SupportTracker {
 public:
  // u (NU).
  using Control = Eigen::Matrix<double, NU, 1>;

  SupportTracker() = default;
  // `exact_zeros`: a zero of the pattern is e == 0.0 (else |e| <= beta). `sparse`: the problem
  // has a loss that makes zeros (else the pattern is only logged, never waited for).
  SupportTracker(int intervals, const Control& beta, const Control& center, const Control& lower,
                 const Control& upper, bool bounded, bool exact_zeros, bool sparse = true)
      : beta_(beta),
        center_(center),
        lower_(lower),
        upper_(upper),
        bounded_(bounded),
        exact_zeros_(exact_zeros),
        sparse_(sparse),
        state_(static_cast<std::size_t>(intervals) * static_cast<std::size_t>(beta.size()), kFree) {
  }

  // The support of U becomes the reference of the next update (no change counted).
  void reset(const std::vector<Control>& U) {
    counts_ = SupportCounts{};
    classify(U, false);
  }

  // Counts the states of U and the controls that changed state since the last reset/update.
  const SupportCounts& update(const std::vector<Control>& U) {
    counts_ = SupportCounts{};
    classify(U, true);
    return counts_;
  }

  // The last update's counts.
  const SupportCounts& counts() const { return counts_; }
  // Zeros are exact (e == 0.0).
  bool exactZeros() const { return exact_zeros_; }
  // The problem has a loss that makes zeros.
  bool sparse() const { return sparse_; }

 private:
  enum State : std::uint8_t { kFree, kZero, kAtLower, kAtUpper };

  void classify(const std::vector<Control>& U, bool count_changes) {
    std::size_t k = 0;
    for (const Control& u : U) {
      for (int i = 0; i < u.size(); ++i, ++k) {
        const double e = u[i] - center_[i];
        const bool exact = e == 0.0;
        const bool within = inZeroWell(u[i], center_[i], beta_[i]);
        State s = kFree;
        if (exact_zeros_ ? exact : within)
          s = kZero;
        else if (bounded_ && u[i] <= lower_[i])
          s = kAtLower;
        else if (bounded_ && u[i] >= upper_[i])
          s = kAtUpper;
        counts_.exact_zero += exact;
        counts_.within_beta += within;
        counts_.at_bound += s == kAtLower || s == kAtUpper;
        if (count_changes) counts_.changed += s != state_[k];
        state_[k] = s;
      }
    }
  }

  Control beta_ = Control::Zero(), center_ = Control::Zero();
  Control lower_ = Control::Zero(), upper_ = Control::Zero();
  bool bounded_ = false;
  bool exact_zeros_ = false;
  bool sparse_ = false;
  std::vector<State> state_;
  SupportCounts counts_;
};

// The tracker of a ShootingProblem: the zero criterion of its first running term with one
// (SparseControlPart::zeroCriterion; none: exact zeros of u), exact zeros where that term's
// exact part is an L1 kink on every control it weights (SparseControlPart::kinkedPart, width
// 0) or a group lasso, its bounds where the solver keeps the controls within them (`bounded`);
// sparse when such a term exists.
template <class Problem>
SupportTracker<Problem::NU> supportTrackerFor(const Problem& problem, bool bounded) {
  using Control = typename Problem::Control;
  Control beta = Control::Zero(), center = Control::Zero();
  bool exact = true, sparse = false;
  for (const auto& term : problem.running) {
    const auto* part = term->sparsePart();
    if (part == nullptr || !part->zeroCriterion(beta, center)) continue;
    sparse = true;
    KinkedLoss<Problem::NU> phi;
    GroupLoss<Problem::NU> groups;
    exact = (part->kinkedPart(phi) && phi.any() &&
             ((phi.slope.array() == 0.0) || (phi.width.array() == 0.0)).all()) ||
            (part->groupPart(groups) && groups.any());
    break;
  }
  return SupportTracker<Problem::NU>(problem.knots - 1, beta, center, problem.lower, problem.upper,
                                     bounded, exact, sparse);
}

}  // namespace jetddp
