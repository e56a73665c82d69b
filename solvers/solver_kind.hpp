// The DDP-family solvers by name: "ddp", "ilqr", "fddp".
//
//   ddp   full DDP (Mayne 1966): Q includes V'_x . f_xx, f_ux, f_uu; single shooting
//   ilqr  Gauss-Newton DDP: the same without the second-order dynamics terms
//   fddp  feasibility-driven DDP (Mastalli et al. 2020): multiple shooting, Gauss-Newton,
//         accepts infeasible state guesses and closes the gaps along its line search
//
//   jetddp::SolverKind k = jetddp::parseSolverKind("fddp");
#pragma once

#include <string>

#include "core/error.hpp"

namespace jetddp {

enum class SolverKind { Ddp, Ilqr, Fddp };

inline std::string to_string(SolverKind kind) {
  switch (kind) {
    case SolverKind::Ddp: return "ddp";
    case SolverKind::Ilqr: return "ilqr";
    case SolverKind::Fddp: return "fddp";
  }
  return "unknown";
}

inline SolverKind parseSolverKind(const std::string& name) {
  for (SolverKind k : {SolverKind::Ddp, SolverKind::Ilqr, SolverKind::Fddp})
    if (to_string(k) == name) return k;
  throw InvalidInput(concat("unknown solver '", name, "': expected one of ddp, ilqr, fddp"));
}

}  // namespace jetddp
