// The result of a step subproblem (box_qp.hpp, kinked_qp.hpp, group_qp.hpp): one type for all
// of them, so that the backward pass takes its gains from any (step_subproblem.hpp).
//
//   x           the step k (N controls)
//   free        the controls the step leaves free: off the bounds, off a kink, in no zero
//               group; free_index[0 .. num_free) lists them in order
//   factor      the Cholesky factor L of the free block of H (+ the loss's curvature there),
//               in its leading num_free x num_free block: the feedback gains are
//               K_F = -(L L^T)^-1 Q_ux,F and K = 0 on the held controls
//   slope       an exact loss's gradient at u + k on the free controls (0 elsewhere, and for
//               the box QP, which has no loss)
//   curvature   the kinked loss's curvature on each free control's piece (kinked QP only)
//   value, residual, iterations: the objective, the optimality residual (kinked QP), the
//               iterations (Newton steps; sweeps for the group QP)
//
//   const jetddp::QPResult<2>& r = qp.solve(...);
//   if (r.ok()) use(r.x);   else if (r.status == jetddp::QPStatus::NotPositiveDefinite) ...
#pragma once

#include <Eigen/Core>
#include <string>

namespace jetddp {

// How a step subproblem ended.
enum class QPStatus {
  Converged,            // the optimality test held
  AllClamped,           // box QP: every variable on an active bound, x is optimal
  MaxIterations,        // the iteration budget ran out; the last iterate is returned
  StepTooSmall,         // box QP: the line search shrank the step below its minimum
  RoundOff,             // kinked QP: no step decreases the objective any further
  NotPositiveDefinite,  // the free block has no Cholesky factor
  NoDescent,            // box QP: the Newton direction does not descend (H badly conditioned)
  NotFinite,            // group QP: a non-finite iterate
};

// "converged", "all_clamped", ..., as the messages name them.
inline std::string to_string(QPStatus s) {
  switch (s) {
    case QPStatus::Converged: return "converged";
    case QPStatus::AllClamped: return "all_clamped";
    case QPStatus::MaxIterations: return "max_iterations";
    case QPStatus::StepTooSmall: return "step_too_small";
    case QPStatus::RoundOff: return "round_off";
    case QPStatus::NotPositiveDefinite: return "not_positive_definite";
    case QPStatus::NoDescent: return "no_descent";
    case QPStatus::NotFinite: return "not_finite";
  }
  return "unknown";
}

// The vectors and matrices of an N-variable QP.
template <int N>
using QPVector = Eigen::Matrix<double, N, 1>;
// (N x N)
template <int N>
using QPMatrix = Eigen::Matrix<double, N, N>;

// The result of an N-variable step subproblem (the file header says what each field holds).
template <int N>
struct QPResult {
  using Vec = QPVector<N>;                    // N values
  QPStatus status = QPStatus::MaxIterations;  // how it ended
  int iterations = 0;                         // Newton steps (group QP: sweeps)
  Vec x = Vec::Zero();                        // the step k
  double value = 0.0;                         // the objective at x
  double residual = 0.0;                      // the optimality residual (kinked QP)
  Eigen::Matrix<bool, N, 1> free;             // the controls the step leaves free
  int num_free = 0;                           // how many
  Eigen::Matrix<int, N, 1> free_index;        // their indices, in order
  Vec curvature = Vec::Zero();                // the loss's curvature on the free pieces
  Vec slope = Vec::Zero();                    // the exact loss's gradient at u + k, free ones
  Eigen::Matrix<double, N, N> factor;         // Cholesky L of the free block (leading part)

  // The step is usable: the optimum, or an iterate the budget or round-off stopped at.
  bool ok() const {
    return status == QPStatus::Converged || status == QPStatus::AllClamped ||
           status == QPStatus::MaxIterations || status == QPStatus::StepTooSmall ||
           status == QPStatus::RoundOff;
  }
};

}  // namespace jetddp
