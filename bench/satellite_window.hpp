// The satellite's receding-horizon window of bench_mpc and bench_thread_ratio: the 1400-knot
// tracking reference, a problem of `window` knots over its start (its tracking terms kept so
// that the window can move), and the window's offline solution, which warm-starts a controller.
// moveTo(k) points the window's references at knots k .. k + window - 1 of the full reference
// (the last one repeated past its end).
//
//   SatelliteWindow w(100);
//   jetddp::RecedingHorizon<jetddp::SatelliteModel> mpc(w.problem, options);
//   mpc.start(w.offline);
//   for (int k = 0; k < w.last(); ++k) { w.moveTo(k); u = mpc.control(x); ... }
#pragma once

#include <algorithm>
#include <vector>

#include "problems/satellite_tracking.hpp"
#include "solvers/ddp_solver.hpp"

struct SatelliteWindow {
  // A window of `window` knots; the offline solve with the satellite's default options.
  explicit SatelliteWindow(int window)
      : full(jetddp::satelliteReference(settings, settings.knots)),
        problem(makeWindow(window, settings, terms)),
        offline(solveOffline(problem)) {}

  // The window's references at knots k .. k + window - 1 of the full reference.
  void moveTo(int k) {
    const int knots = problem.knots;
    for (int j = 0; j < knots; ++j) terms.running->setReference(j, full[std::min(k + j, last())]);
    terms.terminal->setReference(0, full[std::min(k + knots - 1, last())]);
  }
  // The full reference's last knot.
  int last() const { return static_cast<int>(full.size()) - 1; }

  jetddp::SatelliteTrackingSettings settings;            // the full problem's
  std::vector<jetddp::RigidBodyState> full;              // its reference, every knot
  jetddp::SatelliteTrackingTerms terms;                  // the window's tracking terms
  jetddp::SatelliteProblem problem;                      // the window
  jetddp::TrajectoryOf<jetddp::SatelliteModel> offline;  // the window's solution from x0

 private:
  static jetddp::SatelliteProblem makeWindow(int window, jetddp::SatelliteTrackingSettings s,
                                             jetddp::SatelliteTrackingTerms& terms) {
    s.knots = window;
    return jetddp::makeSatelliteTracking(s, nullptr, &terms);
  }
  static jetddp::TrajectoryOf<jetddp::SatelliteModel> solveOffline(
      const jetddp::SatelliteProblem& problem) {
    jetddp::DdpSolver<jetddp::SatelliteModel> solver(problem,
                                                     jetddp::satelliteTrackingSolverOptions());
    solver.solve();
    return solver.solution();
  }
};
