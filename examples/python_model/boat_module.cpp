// A user's own model as a Python module: a boat (heading and speed, with water drag) brought to
// rest at a mooring with sparse thrust and steering, exposed with one call
// (python/jetddp_python.hpp).
//
//   >>> import jetddp, jetddp_boat
//   >>> r = jetddp.solve(jetddp_boat.boat(loss="l1", lam=2))
//   >>> r.final_state_error, r.exact_zero_controls
//
// State [px, py, heading, speed], control [thrust, turn rate]:
//   px' = v cos(theta), py' = v sin(theta), theta' = omega, v' = thrust - drag v,
// explicit Euler; from the origin at rest heading +x to rest at (2, 2) heading +y in 4 s
// (81 knots, dt 0.05 s), |u| <= 3; control cost lambda * sum l(u; beta) (pseudo-Huber by
// default), terminal weight 100 on the state. Its scene (a hull moved by px, py, heading, the
// thrust as an arrow, the mooring) goes with every run, so jetddp.view(r) plays it. The
// problem is a plain factory of the run's settings, made an entry by problemFromFactory
// (app/problem_from_factory.hpp); docs/tutorial.md walks through the same steps.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "app/problem_from_factory.hpp"
#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "python/jetddp_python.hpp"
#include "view/scene.hpp"

namespace {

struct Boat {
  static constexpr int NX = 4, NU = 2;
  double drag = 0.5;  // 1/s
  template <class T>
  Eigen::Matrix<T, 4, 1> step(const Eigen::Matrix<T, 4, 1>& x, const Eigen::Matrix<T, 2, 1>& u,
                              double dt) const {
    using std::cos;
    using std::sin;
    Eigen::Matrix<T, 4, 1> next;
    next[0] = x[0] + dt * x[3] * cos(x[2]);
    next[1] = x[1] + dt * x[3] * sin(x[2]);
    next[2] = x[2] + dt * u[1];
    next[3] = x[3] + dt * (u[0] - drag * x[3]);
    return next;
  }
  std::vector<std::string> stateNames() const { return {"px", "py", "heading", "speed"}; }
  std::vector<std::string> controlNames() const { return {"thrust", "turn"}; }
};

Eigen::Vector4d mooring() { return {2.0, 2.0, M_PI / 2, 0.0}; }

// The problem from the run's horizon, step and control loss: a plain factory.
jetddp::ShootingProblem<Boat> makeBoatMooring(const jetddp::ProblemSettings& s) {
  jetddp::ShootingProblem<Boat> problem(Boat{}, s.knots, s.dt, Eigen::Vector4d::Zero());
  problem.running.push_back(std::make_shared<jetddp::ControlLossCost<4, 4, 2>>(
      Eigen::Vector2d::Zero(), s.control.makeLoss<2>()));
  problem.terminal.push_back(
      std::make_shared<jetddp::StateTrackingCost<jetddp::EuclideanSpace<4>, 2>>(
          mooring(), Eigen::Vector4d::Constant(100.0)));
  problem.setControlBounds(Eigen::Vector2d::Constant(-3.0), Eigen::Vector2d::Constant(3.0));
  return problem;
}

// What jetddp.view draws: the hull on the water, moved by (px, py, heading); the thrust as an
// arrow along the hull; the mooring.
jetddp::Scene boatScene() {
  jetddp::Scene s;
  s.title = "boat";
  const int hull = s.addFrame("hull", -1, jetddp::SceneJoint::planar(0, 1, 2));
  s.addBox(hull, {0.0, 0.0, 0.04}, {0.36, 0.14, 0.08}, "#4c72b0");
  s.addArrow(hull, {-0.18, 0.0, 0.04}, {1.0, 0.0, 0.0}, 0, 3.0, 0.4, 0.015);
  s.addMarker(-1, {mooring()[0], mooring()[1], 0.04}, 0.06, "#2ca02c", "mooring");
  s.traces.push_back(hull);
  s.grid_size = 6.0;
  s.view_direction = {0.3, -1.0, 1.2};
  return s;
}

jetddp::ProblemEntry boatEntry() {
  jetddp::FactoryProblem defaults;  // what the settings default to
  defaults.knots = 81;
  defaults.dt = 0.05;
  defaults.loss = jetddp::LossKind::PseudoHuber;
  defaults.beta = {1e-2};
  defaults.lambda = {0.5};
  defaults.options.max_iterations = 500;
  defaults.task_tolerance = 0.01;  // moored: within 1 cm (and 0.01 rad, 0.01 m/s)
  defaults.scene = boatScene();
  return jetddp::problemFromFactory<Boat>(
      "boat", "moor a boat at rest at (2, 2) heading +y, 81 knots, |u| <= 3", makeBoatMooring,
      mooring(), defaults);
}

}  // namespace

PYBIND11_MODULE(jetddp_boat, m) {
  m.doc() = "JetDDP example: a user's own model (a boat) as a Python module";
  jetddp::python::exposeProblem(m, boatEntry());
}
