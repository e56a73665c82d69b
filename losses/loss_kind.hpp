// The control losses by name: "l2", "l1", "smoothl1", "huber", "pseudohuber", "l1l2"
// (the elastic net: lambda |u| + lambda2 u^2).
//
//   jetddp::LossKind k = jetddp::parseLossKind("huber");   // throws InvalidInput if unknown
//   std::string s = jetddp::to_string(k);                 // "huber"
#pragma once

#include <string>

#include "core/error.hpp"

namespace jetddp {

enum class LossKind { L2, L1, SmoothL1, Huber, PseudoHuber, L1L2 };

inline std::string to_string(LossKind kind) {
  switch (kind) {
    case LossKind::L2: return "l2";
    case LossKind::L1: return "l1";
    case LossKind::SmoothL1: return "smoothl1";
    case LossKind::Huber: return "huber";
    case LossKind::PseudoHuber: return "pseudohuber";
    case LossKind::L1L2: return "l1l2";
  }
  return "unknown";
}

inline LossKind parseLossKind(const std::string& name) {
  for (LossKind k : {LossKind::L2, LossKind::L1, LossKind::SmoothL1, LossKind::Huber,
                     LossKind::PseudoHuber, LossKind::L1L2})
    if (to_string(k) == name) return k;
  throw InvalidInput(concat("unknown loss '", name,
                            "': expected one of l2, l1, smoothl1, huber, pseudohuber, l1l2"));
}

// True for the losses whose curvature vanishes somewhere (need the Hessian floor).
inline bool hasFlatRegions(LossKind kind) {
  return kind == LossKind::L1 || kind == LossKind::SmoothL1 || kind == LossKind::Huber ||
         kind == LossKind::L1L2;
}

}  // namespace jetddp
