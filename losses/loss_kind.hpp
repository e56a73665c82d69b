// A control loss by name (losses/loss_registry.hpp lists them): a small value that says which
// registered loss it is and answers for it (name, traits) or calls code with its type (visit),
// so the hot loops of ElementwiseLoss dispatch statically with no virtual call.
//
//   jetddp::LossKind k = jetddp::parseLossKind("huber");   // throws InvalidInput if unknown
//   std::string s = jetddp::to_string(k);                 // "huber"
//   double v = k.visit([&](auto loss) { return decltype(loss)::value(x, beta); });
//   for (jetddp::LossKind k : jetddp::LossKind::all()) ...
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"
#include "losses/loss_registry.hpp"

namespace jetddp {

// Which registered control loss (a small value; the file header shows its use).
class LossKind {
 public:
  constexpr LossKind() = default;  // the first registered loss (l2)

  // The kind of a registered loss type.
  template <class Loss>
  static constexpr LossKind of() {
    return LossKind(indexOf<Loss>(RegisteredLosses{}));
  }
  // The paper's losses, by their C++ names.
  static const LossKind L2;           // e^2 (no sparsity)
  static const LossKind L1;           // |e|, kinked at 0: exact zeros
  static const LossKind SmoothL1;     // |e| with a quadratic well of width beta
  static const LossKind Huber;        // beta SmoothL1: the well e^2 / 2, slope beta far out
  static const LossKind PseudoHuber;  // beta^2 (sqrt(1 + (e / beta)^2) - 1): smooth everywhere
  static const LossKind L1L2;         // the elastic net: L1 plus lambda2 e^2

  // Every registered loss, in registration order.
  static std::vector<LossKind> all() {
    std::vector<LossKind> kinds;
    for (int i = 0; i < RegisteredLosses::size; ++i) kinds.push_back(LossKind(i));
    return kinds;
  }

  // f(Loss{}) for this kind's loss type; returns what f returns.
  // (Every loss's f must return the same type.)
  template <class F>
  std::invoke_result_t<F&, L2Loss> visit(F&& f) const {
    return dispatch<0, std::invoke_result_t<F&, L2Loss>>(RegisteredLosses{}, f);
  }

  // The loss's registered name ("huber").
  const char* name() const {
    return visit([](auto loss) { return decltype(loss)::kName; });
  }
  // How lambda scales it (LossScale: unit slope or unit well).
  LossScale scale() const {
    return visit([](auto loss) { return decltype(loss)::kScale; });
  }
  // Whether it induces sparsity (every loss but L2).
  bool sparse() const {
    return visit([](auto loss) { return decltype(loss)::kSparse; });
  }
  // Whether it has the elastic net's second weight lambda2.
  bool takesLambda2() const {
    return visit([](auto loss) { return decltype(loss)::kTakesLambda2; });
  }

  // Its position in RegisteredLosses (losses/loss_registry.hpp).
  constexpr int index() const { return index_; }
  // The same registered loss.
  friend constexpr bool operator==(LossKind a, LossKind b) { return a.index_ == b.index_; }
  // Another registered loss.
  friend constexpr bool operator!=(LossKind a, LossKind b) { return a.index_ != b.index_; }
  // Registration order (for sorted containers).
  friend constexpr bool operator<(LossKind a, LossKind b) { return a.index_ < b.index_; }

 private:
  constexpr explicit LossKind(int index) : index_(index) {}

  template <class Loss, class First, class... Rest>
  static constexpr int indexOf(LossList<First, Rest...>) {
    if constexpr (std::is_same_v<Loss, First>) {
      return 0;
    } else {
      static_assert(sizeof...(Rest) > 0, "LossKind::of: the loss is not in RegisteredLosses");
      return 1 + indexOf<Loss>(LossList<Rest...>{});
    }
  }

  template <int I, class Result, class First, class... Rest, class F>
  Result dispatch(LossList<First, Rest...>, F& f) const {
    if constexpr (sizeof...(Rest) == 0) {
      return f(First{});  // the last one: every index is in range by construction
    } else {
      if (index_ == I) return f(First{});
      return dispatch<I + 1, Result>(LossList<Rest...>{}, f);
    }
  }

  int index_ = 0;
};

inline constexpr LossKind LossKind::L2 = LossKind::of<L2Loss>();
inline constexpr LossKind LossKind::L1 = LossKind::of<L1Loss>();
inline constexpr LossKind LossKind::SmoothL1 = LossKind::of<SmoothL1Loss>();
inline constexpr LossKind LossKind::Huber = LossKind::of<HuberLoss>();
inline constexpr LossKind LossKind::PseudoHuber = LossKind::of<PseudoHuberLoss>();
inline constexpr LossKind LossKind::L1L2 = LossKind::of<ElasticNetLoss>();

// The loss's name, as the flags and files spell it.
inline std::string to_string(LossKind kind) { return kind.name(); }

// "l2, l1, smoothl1, ...": the registered names, for help texts and messages.
inline std::string lossNames(const char* separator = ", ") {
  std::string out;
  for (LossKind k : LossKind::all()) out += (out.empty() ? "" : separator) + to_string(k);
  return out;
}

// The loss named `name`; InvalidInput listing the names otherwise.
inline LossKind parseLossKind(const std::string& name) {
  for (LossKind k : LossKind::all())
    if (to_string(k) == name) return k;
  throw InvalidInput(concat("unknown loss '", name, "': expected one of ", lossNames()));
}

}  // namespace jetddp
