// Settings and outcome of `jetddp mpc` (a closed-loop simulation of a built-in problem).
//
//   horizon      knots of the receding-horizon problem (0: the problem's default)
//   duration     simulated time in s (0: the problem's default); one control cycle per dt
//   iterations   solver iterations per cycle (the budget; the first solve runs to convergence)
//   max_time     wall-time budget per cycle in s (infinity: none)
//   mass_error   the plant's masses (and inertias) are (1 + mass_error) times the model's
//   noise        standard deviation of Gaussian noise added to every applied control (N, N m)
//   seed         of the noise
//   push         an extra input (one value or one per control) during the cycle at push_time
//   carry_regularization  each cycle starts from the last cycle's regularisation
//                (solvers/receding_horizon.hpp); default per problem
//
//   jetddp::MpcSettings m;  m.mass_error = 0.1;  m.noise = 0.5;
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace jetddp {

// The closed loop of jetddp mpc, from its flags.
struct MpcSettings {
  int horizon = 0;                    // --horizon: knots of the receding horizon
  double duration = 0.0;              // --duration: simulated time, s
  int iterations = 3;                 // --iterations per control cycle
  double max_time = INFINITY;         // --max-time: wall-time budget per cycle, s
  double mass_error = 0.0;            // --mass-error: the plant's masses are (1 + F) times
  double noise = 0.0;                 // --noise: std. deviation on every applied input
  unsigned long long seed = 1;        // --seed of the noise
  std::vector<double> push;           // --push: an extra input for one cycle (empty: none)
  double push_time = -1.0;            // --push-time, s (< 0: none)
  bool carry_regularization = false;  // --regularization carry
};

// What a closed-loop run produced: its files' texts and its verdict.
struct MpcRun {
  std::string summary_json;     // the fields of summary.json
  std::string summary_text;     // the readable summary
  std::string closed_loop_csv;  // t, states, controls, iterations, solve_time_s, status
  bool goal_reached = false;    // the problem's closed-loop goal (final error within tolerance)
  std::string scene_json;       // the model's scene for scene.json (view/scene.hpp); empty: none
};

}  // namespace jetddp
