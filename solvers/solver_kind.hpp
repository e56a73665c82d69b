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

// The five solvers of the DDP family (presets of SolverVariant).
enum class SolverKind { Ddp, Ilqr, Fddp, BoxDdp, BoxFddp };

// ddp, ilqr, fddp, boxddp, boxfddp.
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

// Every preset, in that order.
inline constexpr std::array<SolverKind, 5> allSolverKinds() {
  return {SolverKind::Ddp, SolverKind::Ilqr, SolverKind::Fddp, SolverKind::BoxDdp,
          SolverKind::BoxFddp};
}

// The preset named name; InvalidInput listing the names otherwise.
inline SolverKind parseSolverKind(const std::string& name) {
  for (SolverKind k : allSolverKinds())
    if (to_string(k) == name) return k;
  throw InvalidInput(
      concat("unknown solver '", name, "': expected one of ddp, ilqr, fddp, boxddp, boxfddp"));
}

// What a preset computes on a given problem, as independent parts: the second-order
// dynamics terms (ddp), the box subproblem (boxddp, boxfddp: only where some control has a
// finite bound) and multiple shooting (fddp, boxfddp: only from a guess whose states leave
// gaps; from a rollout FDDP takes iLQR's steps and BoxFDDP BoxDDP's, one for one). Two
// presets with equal variants are the same computation on that problem (`jetddp compare`
// says so and solves once).
struct SolverVariant {
  bool second_order = false;       // the dynamics' second-order terms (full DDP)
  bool box_subproblem = false;     // the box QP in the backward pass
  bool multiple_shooting = false;  // states kept and gaps closed (FDDP)
  // The same three parts.
  bool operator==(const SolverVariant& o) const {
    return second_order == o.second_order && box_subproblem == o.box_subproblem &&
           multiple_shooting == o.multiple_shooting;
  }
};

// What preset kind computes on a problem with or without finite bounds, from a guess with or
// without gaps.
inline SolverVariant effectiveVariant(SolverKind kind, bool finite_bounds, bool starts_with_gaps);

// Multiple shooting: keeps the states of a guess and closes the gaps (FDDP, BoxFDDP).
inline bool isMultipleShooting(SolverKind k) {
  return k == SolverKind::Fddp || k == SolverKind::BoxFddp;
}
// Solves a box QP in the backward pass and projects the rollout onto the bounds.
inline bool isBoxConstrained(SolverKind k) {
  return k == SolverKind::BoxDdp || k == SolverKind::BoxFddp;
}

// The parts a preset asks for (what it runs where the problem has bounds and the guess gaps).
inline SolverVariant presetVariant(SolverKind kind) { return effectiveVariant(kind, true, true); }

inline SolverVariant effectiveVariant(SolverKind kind, bool finite_bounds, bool starts_with_gaps) {
  SolverVariant v;
  v.second_order = kind == SolverKind::Ddp;
  v.box_subproblem = isBoxConstrained(kind) && finite_bounds;
  v.multiple_shooting = isMultipleShooting(kind) && starts_with_gaps;
  return v;
}

}  // namespace jetddp
