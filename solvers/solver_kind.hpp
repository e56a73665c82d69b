// The DDP-family solvers by name: "ddp", "ilqr", "fddp", "boxddp", "boxfddp".
//
//   ddp      full DDP (Mayne 1966): Q includes V'_x . f_xx, f_ux, f_uu; single shooting
//   ilqr     Gauss-Newton DDP: the same without the second-order dynamics terms
//   fddp     feasibility-driven DDP (Mastalli et al. 2020): multiple shooting, Gauss-Newton,
//            accepts infeasible state guesses and closes the gaps along its line search
//   boxddp   control-limited DDP (Tassa, Mansard, Todorov 2014): iLQR whose backward pass
//            solves a box QP for k, with feedback only on the free controls
//   boxfddp  FDDP with the box-QP backward pass and the controls projected in the rollout
//
//   jetddp::SolverKind k = jetddp::parseSolverKind("fddp");
#pragma once

#include <array>
#include <string>

#include "core/error.hpp"

namespace jetddp {

enum class SolverKind { Ddp, Ilqr, Fddp, BoxDdp, BoxFddp };

inline std::string to_string(SolverKind kind) {
  switch (kind) {
    case SolverKind::Ddp: return "ddp";
    case SolverKind::Ilqr: return "ilqr";
    case SolverKind::Fddp: return "fddp";
    case SolverKind::BoxDdp: return "boxddp";
    case SolverKind::BoxFddp: return "boxfddp";
  }
  return "unknown";
}

inline constexpr std::array<SolverKind, 5> allSolverKinds() {
  return {SolverKind::Ddp, SolverKind::Ilqr, SolverKind::Fddp, SolverKind::BoxDdp,
          SolverKind::BoxFddp};
}

inline SolverKind parseSolverKind(const std::string& name) {
  for (SolverKind k : allSolverKinds())
    if (to_string(k) == name) return k;
  throw InvalidInput(
      concat("unknown solver '", name, "': expected one of ddp, ilqr, fddp, boxddp, boxfddp"));
}

// Multiple shooting: keeps the states of a guess and closes the gaps (FDDP, BoxFDDP).
inline bool isMultipleShooting(SolverKind k) {
  return k == SolverKind::Fddp || k == SolverKind::BoxFddp;
}
// Solves a box QP in the backward pass and projects the rollout onto the bounds.
inline bool isBoxConstrained(SolverKind k) {
  return k == SolverKind::BoxDdp || k == SolverKind::BoxFddp;
}

}  // namespace jetddp
