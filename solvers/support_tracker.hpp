// The support of a control trajectory, and how it changes from one iteration to the next.
//
// Each control u_t,i (t = 0 .. N-2, i = 0 .. NU-1) is in one of five states:
//   exact zero     e == 0.0 exactly                 e = u_t,i - c_i (c: the loss's reference)
//   within beta    0 < |e| <= beta_i                (the paper's zero criterion)
//   at lower       u_t,i <= lower_i                 (bounded problems only)
//   at upper       u_t,i >= upper_i
//   free           anything else
// (a control both at a bound and within beta counts as within beta). update(U) counts each
// state and how many controls changed state since the last update; the DDP solvers log these
// per iteration (IterationRecord) and do not stop on a small cost change while the structural
// support (exact zeros, bounds) is still changing. Buffers are allocated once; update() allocates
// nothing.
//
//   jetddp::SupportTracker<1> s(199, beta, center, lower, upper, true);
//   s.reset(traj.U);  ...  const jetddp::SupportCounts& c = s.update(traj.U);
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace jetddp {

struct SupportCounts {
  int exact_zero = 0;   // e == 0.0
  int within_beta = 0;  // |e| <= beta, exact zeros included
  int at_bound = 0;     // at a bound and not within beta
  int changed = 0;      // controls whose state changed since the last update
  // Of those, the ones that entered or left an exact zero or a bound: the structural part of
  // the support (crossing |e| = beta alone is a smooth change of a Huber-type loss).
  int structural_changes = 0;
};

template <int NU>
class SupportTracker {
 public:
  using Control = Eigen::Matrix<double, NU, 1>;

  SupportTracker() = default;
  SupportTracker(int intervals, const Control& beta, const Control& center, const Control& lower,
                 const Control& upper, bool bounded)
      : beta_(beta),
        center_(center),
        lower_(lower),
        upper_(upper),
        bounded_(bounded),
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

  const SupportCounts& counts() const { return counts_; }

 private:
  enum State : std::uint8_t { kFree, kExactZero, kWithinBeta, kAtLower, kAtUpper };

  State stateOf(int i, double u) const {
    const double e = u - center_[i];
    if (e == 0.0) return kExactZero;
    if (e <= beta_[i] && e >= -beta_[i]) return kWithinBeta;
    if (bounded_ && u <= lower_[i]) return kAtLower;
    if (bounded_ && u >= upper_[i]) return kAtUpper;
    return kFree;
  }

  // The structural state: exact zero, at lower, at upper, or neither.
  static State structural(State s) { return s == kWithinBeta ? kFree : s; }

  void classify(const std::vector<Control>& U, bool count_changes) {
    std::size_t k = 0;
    for (const Control& u : U) {
      for (int i = 0; i < u.size(); ++i, ++k) {
        const State s = stateOf(i, u[i]);
        counts_.exact_zero += s == kExactZero;
        counts_.within_beta += s == kExactZero || s == kWithinBeta;
        counts_.at_bound += s == kAtLower || s == kAtUpper;
        if (count_changes) {
          counts_.changed += s != state_[k];
          counts_.structural_changes += structural(s) != structural(state_[k]);
        }
        state_[k] = s;
      }
    }
  }

  Control beta_ = Control::Zero(), center_ = Control::Zero();
  Control lower_ = Control::Zero(), upper_ = Control::Zero();
  bool bounded_ = false;
  std::vector<State> state_;
  SupportCounts counts_;
};

// The tracker of a ShootingProblem: the zero criterion of its first running term with one
// (SparseControlPart::zeroCriterion; none: exact zeros of u), its bounds where the solver keeps the
// controls within them (`bounded`).
template <class Problem>
SupportTracker<Problem::NU> supportTrackerFor(const Problem& problem, bool bounded) {
  using Control = typename Problem::Control;
  Control beta = Control::Zero(), center = Control::Zero();
  for (const auto& term : problem.running)
    if (term->sparsePart() != nullptr && term->sparsePart()->zeroCriterion(beta, center)) break;
  return SupportTracker<Problem::NU>(problem.knots - 1, beta, center, problem.lower, problem.upper,
                                     bounded);
}

}  // namespace jetddp
