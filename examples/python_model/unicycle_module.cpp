// A user's own model as a Python module: the unicycle of examples/custom_model.cpp parked with
// sparse controls, exposed with one call (python/jetddp_python.hpp).
//
//   >>> import jetddp, jetddp_unicycle
//   >>> r = jetddp.solve(jetddp_unicycle.unicycle(lam=0.5))
//   >>> r.final_state_error, r.zero_controls
//
// State [px, py, heading], control [forward speed, turn rate]; from the origin heading +x to
// (2, 2) heading +y in 4 s (81 knots, dt 0.05 s), |u| <= 3; control cost
// lambda * sum l(u; beta) (pseudo-Huber by default), terminal weight 100 on the pose.
#include <cmath>
#include <memory>

#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "python/jetddp_python.hpp"

namespace {

struct Unicycle {
  static constexpr int NX = 3, NU = 2;
  template <class T>
  Eigen::Matrix<T, 3, 1> step(const Eigen::Matrix<T, 3, 1>& x, const Eigen::Matrix<T, 2, 1>& u,
                              double dt) const {
    using std::cos;
    using std::sin;
    Eigen::Matrix<T, 3, 1> next;
    next[0] = x[0] + dt * u[0] * cos(x[2]);
    next[1] = x[1] + dt * u[0] * sin(x[2]);
    next[2] = x[2] + dt * u[1];
    return next;
  }
};

// What the run settings set: the horizon, the step and the control loss.
struct UnicycleSettings {
  int knots = 81;
  double dt = 0.05;
  jetddp::ControlLossSettings control;
};

Eigen::Vector3d parkingPose() { return {2.0, 2.0, M_PI / 2}; }

jetddp::ShootingProblem<Unicycle> makeUnicycleParking(const UnicycleSettings& s) {
  jetddp::ShootingProblem<Unicycle> problem(Unicycle{}, s.knots, s.dt, Eigen::Vector3d::Zero());
  problem.running.push_back(std::make_shared<jetddp::ControlLossCost<3, 3, 2>>(
      Eigen::Vector2d::Zero(), s.control.makeLoss<2>()));
  problem.terminal.push_back(
      std::make_shared<jetddp::StateTrackingCost<jetddp::EuclideanSpace<3>, 2>>(
          parkingPose(), Eigen::Vector3d::Constant(100.0)));
  problem.setControlBounds(Eigen::Vector2d::Constant(-3.0), Eigen::Vector2d::Constant(3.0));
  return problem;
}

jetddp::ProblemEntry unicycleEntry() {
  jetddp::ProblemEntry e;
  e.name = "unicycle";
  e.description = "park a unicycle at (2, 2) heading +y, 81 knots, |u| <= 3";
  e.default_loss = jetddp::LossKind::PseudoHuber;
  e.integrator_choice = false;
  e.defaults = [](jetddp::LossKind loss) {
    UnicycleSettings s;
    s.control.loss = loss;
    s.control.beta = {1e-2};
    s.control.lambda = {0.5};
    jetddp::SolverOptions options;
    options.max_iterations = 500;
    return jetddp::defaultsOf(s, options, {-3.0}, {3.0}, "euler");
  };
  e.prepare = [](const jetddp::ArgParser&, const jetddp::RunSettings& run) {
    UnicycleSettings s;
    jetddp::takeRunSettings(s, run);
    return jetddp::preparedProblem(makeUnicycleParking(s), parkingPose(), run, jetddp::NoExtras{});
  };
  return e;
}

}  // namespace

PYBIND11_MODULE(jetddp_unicycle, m) {
  m.doc() = "JetDDP example: a user's own model (a unicycle) as a Python module";
  jetddp::python::exposeProblem(m, unicycleEntry());
}
