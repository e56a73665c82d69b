// Horizon-level control selection: which controls (joints, thrusters) a task needs at all,
// by iteratively reweighted L1 across warm-started solves.
//
// The problem's exact L1 loss sum_t sum_j lambda_j |u_tj - c_j| gets per-control weights
// from the last solution's horizon norms n_j = ||u_.j - c_j||_2 (over the knots):
//   lambda_j <- lambda * s / (n_j + epsilon * s),   s = median of the non-zero n_j,
// capped at cap_factor * lambda: a control used little pays more next round, one used a lot
// less, so the solves concentrate on few controls; those with n_j == 0 (exactly zero at every
// knot, which the exact L1 subproblem gives) are not selected. Groups (SelectionOptions::groups)
// are selected as units: n_g = ||(n_j)_{j in g}||, one weight for all members. This is the
// reweighted L1 of Candes, Wakin and Boyd (2008), "Enhancing sparsity by reweighted l1
// minimization", J. Fourier Anal. Appl. 14, applied to the horizon norms, i.e. a majorise-minimise
// scheme for the log penalty sum_j log(n_j + epsilon s) of group lasso over the horizon. Rounds
// stop when the selected set has not changed for two rounds, or after max_rounds. A refit then
// solves with lambda * refit_factor on the selected controls and the cap on the others (they stay
// at 0), warm-started: the selection's weights bias the kept controls towards 0, the refit lets
// them do the task.
//
//   jetddp::SelectionOptions o;  o.lambda = 1.0;
//   jetddp::ControlSelection s = jetddp::selectControls(cells, 38, o);   // 0: nu from a solve
//   for (int j = 0; j < 38; ++j) if (s.selected[j]) ...
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "solvers/lambda_path.hpp"

namespace jetddp {

// Solves the problem with one L1 weight per control from initial controls (empty: cold).
using WeightedCellSolver = std::function<PathCell(const std::vector<double>& lambda_per_control,
                                                  const std::vector<double>& initial_controls)>;

// The control selection's settings (file header).
struct SelectionOptions {
  double lambda = 1.0;        // the L1 weight the rounds start from
  double epsilon = 0.01;      // relative to the median horizon norm
  double cap_factor = 1e3;    // largest weight, relative to lambda
  int max_rounds = 8;         // reweighting rounds at most
  bool refit = true;          // solve once more on the selected controls
  double refit_factor = 0.3;  // the refit's weight on the selected controls, relative to lambda
  // Groups of controls selected as units (thrusters that fire together, the joints of a limb):
  // a group's horizon norm is that of all its controls, its members share one weight. Controls
  // in no group are their own groups; empty: every control alone.
  std::vector<std::vector<int>> groups;

  // Throws InvalidInput naming the first bad field.
  void validate() const {
    require(std::isfinite(lambda) && lambda > 0.0, "SelectionOptions: lambda must be > 0, got ",
            lambda);
    require(std::isfinite(epsilon) && epsilon > 0.0, "SelectionOptions: epsilon must be > 0, got ",
            epsilon);
    require(cap_factor >= 1.0, "SelectionOptions: cap_factor must be >= 1, got ", cap_factor);
    require(max_rounds >= 1, "SelectionOptions: max_rounds must be >= 1, got ", max_rounds);
    require(refit_factor > 0.0, "SelectionOptions: refit_factor must be > 0, got ", refit_factor);
    for (const auto& g : groups) require(!g.empty(), "SelectionOptions: a group is empty");
  }
};

// One reweighting round: its weights, norms and solve.
struct SelectionRound {
  std::vector<double> lambdas;  // the weights the round solved with
  std::vector<double> norms;    // n_j of its solution
  int selected = 0;             // controls in groups with a non-zero norm
  PathCell cell;                // its solve
};

// What the selection chose and how it got there.
struct ControlSelection {
  std::vector<bool> selected;          // per control
  std::vector<SelectionRound> rounds;  // every reweighting round, in order
  PathCell final;                      // the refit (or the last round without refit)
  int solves = 0;                      // solves made
  double time_s = 0.0;                 // wall time, seconds
  std::string message;                 // how the selection ended
};

namespace detail {
// n_j = ||u_.j - c_j||_2 over the knots of knot-major controls.
inline std::vector<double> horizonNorms(const std::vector<double>& controls, int nu,
                                        const std::vector<double>& reference) {
  std::vector<double> n(static_cast<std::size_t>(nu), 0.0);
  for (std::size_t k = 0; k < controls.size(); ++k) {
    const std::size_t j = k % static_cast<std::size_t>(nu);
    const double c = reference.empty() ? 0.0 : reference[std::min(j, reference.size() - 1)];
    n[j] += (controls[k] - c) * (controls[k] - c);
  }
  for (double& v : n) v = std::sqrt(v);
  return n;
}

// Each control's group (an index into the returned list of groups), singletons for the
// controls in none; throws on an index out of range or a control in two groups.
inline std::vector<std::vector<int>> selectionGroups(const std::vector<std::vector<int>>& given,
                                                     int nu) {
  std::vector<int> owner(static_cast<std::size_t>(nu), -1);
  std::vector<std::vector<int>> groups;
  for (const auto& g : given) {
    for (int j : g) {
      require(j >= 0 && j < nu, "selectControls: group member ", j, " is not a control (", nu,
              " controls)");
      require(owner[static_cast<std::size_t>(j)] < 0, "selectControls: control ", j,
              " is in two groups");
      owner[static_cast<std::size_t>(j)] = static_cast<int>(groups.size());
    }
    groups.push_back(g);
  }
  for (int j = 0; j < nu; ++j)
    if (owner[static_cast<std::size_t>(j)] < 0) groups.push_back({j});
  return groups;
}
}  // namespace detail

// The selection of the file header, each weighted solve made by solve.
inline ControlSelection selectControls(const WeightedCellSolver& solve, int nu,
                                       const SelectionOptions& options) {
  options.validate();
  const auto begin = std::chrono::steady_clock::now();
  ControlSelection out;
  // nu <= 0: taken from the first solve (its knots and controls); it then gets one weight
  // for every control.
  std::vector<double> lambdas(static_cast<std::size_t>(std::max(nu, 1)), options.lambda);
  std::vector<double> start;
  std::vector<bool> previous;
  std::vector<std::vector<int>> groups;  // once nu is known
  int unchanged = 0;
  for (int round = 0; round < options.max_rounds; ++round) {
    SelectionRound r;
    r.lambdas = lambdas;
    r.cell = solve(lambdas, start);
    ++out.solves;
    if (nu <= 0) {
      const int intervals = std::max(r.cell.summary.knots - 1, 1);
      nu = static_cast<int>(r.cell.controls.size()) / intervals;
      require(nu >= 1, "selectControls: the first solve returned no controls");
      r.lambdas.assign(static_cast<std::size_t>(nu), options.lambda);
      lambdas = r.lambdas;
    }
    require(r.cell.controls.size() % static_cast<std::size_t>(nu) == 0,
            "selectControls: a solve returned ", r.cell.controls.size(),
            " controls, not a multiple of ", nu);
    r.norms = detail::horizonNorms(r.cell.controls, nu, r.cell.summary.control_reference);
    if (groups.empty()) groups = detail::selectionGroups(options.groups, nu);
    // Group norms; a group is selected when any member moves.
    std::vector<double> norm_of_group(groups.size(), 0.0), used;
    std::vector<bool> selected(static_cast<std::size_t>(nu), false);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      for (int j : groups[g])
        norm_of_group[g] +=
            r.norms[static_cast<std::size_t>(j)] * r.norms[static_cast<std::size_t>(j)];
      norm_of_group[g] = std::sqrt(norm_of_group[g]);
      for (int j : groups[g]) selected[static_cast<std::size_t>(j)] = norm_of_group[g] > 0.0;
      if (norm_of_group[g] > 0.0) used.push_back(norm_of_group[g]);
    }
    r.selected = static_cast<int>(std::count(selected.begin(), selected.end(), true));
    unchanged = selected == previous ? unchanged + 1 : 0;
    previous = selected;
    start = r.cell.controls;
    out.rounds.push_back(r);
    if (unchanged >= 2 || used.empty()) break;  // the same set three rounds running, or none
    std::nth_element(used.begin(), used.begin() + static_cast<long>(used.size() / 2), used.end());
    const double scale = used[used.size() / 2];
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const double w = options.lambda * scale / (norm_of_group[g] + options.epsilon * scale);
      for (int j : groups[g])
        lambdas[static_cast<std::size_t>(j)] = std::min(w, options.cap_factor * options.lambda);
    }
  }
  out.selected = previous;
  const int kept = static_cast<int>(std::count(previous.begin(), previous.end(), true));
  out.message = concat(kept, " of ", nu, " controls selected after ", out.rounds.size(),
                       unchanged >= 2 ? " rounds (the set settled)"
                                      : " rounds (the round limit; the set may still change)");
  if (options.refit) {
    for (int j = 0; j < nu; ++j)
      lambdas[static_cast<std::size_t>(j)] = previous[static_cast<std::size_t>(j)]
                                                 ? options.refit_factor * options.lambda
                                                 : options.cap_factor * options.lambda;
    out.final = solve(lambdas, start);
    ++out.solves;
  } else {
    out.final = out.rounds.back().cell;
  }
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return out;
}

}  // namespace jetddp
