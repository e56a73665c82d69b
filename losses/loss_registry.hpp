// The control losses JetDDP knows by name: the program's --loss, grids, lambda paths, the
// Python module and the NLopt comparison all take them from this list (through LossKind,
// losses/loss_kind.hpp). Adding a loss: one file (a struct deriving from LossTraits,
// losses/loss_traits.hpp) and one entry below; docs/extending.md walks through it.
//
//   jetddp::LossKind k = jetddp::parseLossKind("logcosh");
#pragma once

#include "losses/elastic_net.hpp"
#include "losses/huber.hpp"
#include "losses/l1.hpp"
#include "losses/l2.hpp"
#include "losses/log_cosh.hpp"
#include "losses/pseudo_huber.hpp"
#include "losses/smooth_l1.hpp"

namespace jetddp {

// A list of loss types (RegisteredLosses below is the one that counts).
template <class... Losses>
struct LossList {
  static constexpr int size = sizeof...(Losses);  // how many
};

// The registration line of every loss, in the order help texts list them.
using RegisteredLosses =
    LossList<L2Loss, L1Loss, SmoothL1Loss, HuberLoss, PseudoHuberLoss, ElasticNetLoss, LogCoshLoss>;

}  // namespace jetddp
