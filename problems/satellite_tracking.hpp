// Experiment B of the paper: the satellite tracking a 4-stage reference (docs/problems.md, section
// 5).
//
//   T = 1400 knots, dt = 0.1 s, semi-implicit Euler on SE(3); 18 thrusters with limits
//   [0, 200] N (bot_0, top_0) and [0, 50] N (the 16 steering thrusters); running tracking cost
//   Q = 10 on the position and orientation tangent components (velocities 0), terminal
//   Qf = 1e4 I; control cost lambda * Huber(u; beta = 1) with lambda = 1e-3, R = 0.
//   Reference: 4 stages of 350 knots, each a 50-knot hold then a 300-knot ramp: rotate 90 deg
//   about y (back to upright), +5 m in z, +5 m in x, -5 m in z; or a CSV file.
//   x0 = the first reference state.
//
//   jetddp::SatelliteTrackingSettings s;
//   s.reference_csv = jetddp::findDataFile("satellite/com_tracking_reference.csv");
//   auto problem = jetddp::makeSatelliteTracking(s);
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "core/shooting_problem.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/satellite.hpp"
#include "models/satellite_urdf.hpp"
#include "problems/control_loss_settings.hpp"
#include "problems/tracking_reference.hpp"
#include "solvers/solver_options.hpp"

namespace jetddp {

// The paper's satellite tracking (docs/problems.md, section 5), its defaults.
struct SatelliteTrackingSettings {
  int knots = 1400;                     // N
  double dt = 0.1;                      // s
  double tracking_weight = 10.0;        // running weight on the pose error to the reference
  double terminal_weight = 1e4;         // ... and at the last knot
  double main_thrust_limit = 200.0;     // N: the two main thrusters, 0 <= u <= this
  double steering_thrust_limit = 50.0;  // N: the sixteen steering thrusters
  std::string urdf;                     // empty: the shipped model (defaultSatellite())
  std::string reference_csv;            // empty: the generated 4-stage reference
  // Huber (beta 1 N, lambda 1e-3) on every thruster.
  ControlLossSettings control = [] {
    ControlLossSettings c;
    c.loss = LossKind::Huber;
    c.beta = {1.0};
    c.lambda = {1e-3};
    return c;
  }();
};

using SatelliteProblem = ShootingProblem<SatelliteModel>;  // its problem (SE(3) state)

// The generated reference of `knots` knots: turn 90 degrees, then 5 m up, 5 m along x and 5 m
// down, each stage held 50 knots and ramped over 300.
inline std::vector<RigidBodyState> defaultSatelliteReference(int knots) {
  RigidBodyState start = RigidBodyState::Zero();
  start.segment<4>(3) << 0.0, std::sqrt(0.5), 0.0, std::sqrt(0.5);  // 90 deg about y
  const std::vector<StageMotion> stages = {{{0, 0, 0}, {0, -M_PI / 2, 0}},
                                           {{0, 0, 5}, {0, 0, 0}},
                                           {{5, 0, 0}, {0, 0, 0}},
                                           {{0, 0, -5}, {0, 0, 0}}};
  return stagedReference(start, stages, 50, 300, knots);
}

// The paper's solver settings (docs/problems.md, section 5): BoxFDDP, 200 iterations, initial
// regularisation 10, function and gradient tolerance 1e-5.
inline SolverOptions satelliteTrackingSolverOptions() {
  SolverOptions o;
  o.kind = SolverKind::BoxFddp;
  o.max_iterations = 200;
  o.gradient_tolerance = 1e-5;
  o.cost_tolerance = 1e-5;
  o.reg_init = 10.0;
  return o;
}

// The reference of `s`: its CSV, or the generated 4 stages, at least `knots` long.
inline std::vector<RigidBodyState> satelliteReference(const SatelliteTrackingSettings& s,
                                                      int knots) {
  std::vector<RigidBodyState> refs = s.reference_csv.empty()
                                         ? defaultSatelliteReference(knots)
                                         : loadRigidBodyReference(s.reference_csv);
  require(static_cast<int>(refs.size()) >= knots, "satellite: the reference has ", refs.size(),
          " knots, expected at least ", knots);
  return refs;
}

// The problem's tracking terms, to move their references (a receding horizon).
struct SatelliteTrackingTerms {
  // The running tracking term (its per-knot references).
  std::shared_ptr<StateTrackingCost<RigidBodyStateSpace, kSatelliteThrusters>> running;
  // The terminal one.
  std::shared_ptr<StateTrackingCost<RigidBodyStateSpace, kSatelliteThrusters>> terminal;
};

// `references` (optional) receives the per-knot reference, `terms` the tracking terms.
inline SatelliteProblem makeSatelliteTracking(const SatelliteTrackingSettings& s = {},
                                              std::vector<RigidBodyState>* references = nullptr,
                                              SatelliteTrackingTerms* terms = nullptr) {
  const SatelliteModel model = s.urdf.empty() ? defaultSatellite() : loadSatelliteUrdf(s.urdf);
  std::vector<RigidBodyState> refs = satelliteReference(s, s.knots);
  refs.resize(static_cast<std::size_t>(s.knots));
  if (references != nullptr) *references = refs;
  SatelliteProblem problem(model, s.knots, s.dt, refs.front());
  using Space = RigidBodyStateSpace;
  Eigen::Matrix<double, 12, 1> Q = Eigen::Matrix<double, 12, 1>::Zero();
  Q.head<6>().setConstant(s.tracking_weight);
  auto running = std::make_shared<StateTrackingCost<Space, kSatelliteThrusters>>(refs, Q);
  problem.running.push_back(running);
  problem.running.push_back(std::make_shared<ControlLossCost<13, 12, kSatelliteThrusters>>(
      Eigen::Matrix<double, kSatelliteThrusters, 1>::Zero(),
      s.control.makeLoss<kSatelliteThrusters>()));
  auto terminal = std::make_shared<StateTrackingCost<Space, kSatelliteThrusters>>(
      refs.back(), Eigen::Matrix<double, 12, 1>::Constant(s.terminal_weight));
  problem.terminal.push_back(terminal);
  if (terms != nullptr) *terms = {running, terminal};
  Eigen::Matrix<double, kSatelliteThrusters, 1> upper =
      Eigen::Matrix<double, kSatelliteThrusters, 1>::Constant(s.steering_thrust_limit);
  upper.head<2>().setConstant(s.main_thrust_limit);
  problem.setControlBounds(Eigen::Matrix<double, kSatelliteThrusters, 1>::Zero(), upper);
  return problem;
}

}  // namespace jetddp

// Inside JetDDP's own build the solvers of this model are compiled once
// (problems/instances/); elsewhere every translation unit instantiates what it uses.
#ifdef JETDDP_COMPILED_SOLVERS
#include "solvers/ddp_solver.hpp"
namespace jetddp {
extern template class DdpSolver<SatelliteModel>;
}  // namespace jetddp
#endif
