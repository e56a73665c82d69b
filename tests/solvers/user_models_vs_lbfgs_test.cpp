// A user's models with the library's defaults: BoxFDDP with SolverOptions{} against NLopt's
// L-BFGS on single shooting given 50x the evaluations, Huber and L1 (issue 24: defaults that
// serve every model, not only the tuned built-in problems).
//
// The models: the acrobot swing-up (models/acrobot.hpp, elbow torque only, |u| <= 20 N m) and
// a planar two-link arm written here as a user would (torques at both joints, |tau| <= 10 N m,
// reach a joint pose at rest). No option is tuned for either: SolverOptions{} as it is.
// Measured (this machine): the acrobot 0.05206 (Huber 1, 458 iterations) and 0.05239 (L1 0.01,
// 124 exact zeros) against L-BFGS's 21.9 and 21.4 (stalled far from upright); the arm 0.19451
// (Huber 50) and 0.19487 (L1 0.05, 271 exact zeros) against 0.322 and 0.334. Without the
// smoothing continuation (the default until issue 24) the arm ended 16-20% above L-BFGS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "models/acrobot.hpp"
#include "models/integrators.hpp"
#include "solvers/ddp_solver.hpp"
#include "solvers/nlopt_shooting.hpp"

namespace jetddp {
namespace {

// A planar arm of two 1 m, 1 kg rods hanging from a pivot, torque at both joints, viscous
// joint damping 0.1 N m s; x = [q1, q2, q1dot, q2dot] (q1 from hanging down, q2 relative).
struct PlanarArm {
  static constexpr int NX = 4;
  static constexpr int NU = 2;
  double m = 1.0, l = 1.0, damping = 0.1, gravity = 9.81;

  template <class T>
  Eigen::Matrix<T, 4, 1> xdot(const Eigen::Matrix<T, 4, 1>& x,
                              const Eigen::Matrix<T, 2, 1>& u) const {
    using std::cos;
    using std::sin;
    const double lc = 0.5 * l, I = m * l * l / 12.0;
    const T c2 = cos(x[1]), s2 = sin(x[1]);
    const T m11 = 2.0 * I + m * (lc * lc + l * l + lc * lc + 2.0 * l * lc * c2);
    const T m12 = I + m * (lc * lc + l * lc * c2);
    const double m22 = I + m * lc * lc;
    const T h = m * l * lc * s2;
    const T g1 = -(m * lc + m * l) * gravity * sin(x[0]) - m * lc * gravity * sin(x[0] + x[1]);
    const T g2 = -m * lc * gravity * sin(x[0] + x[1]);
    const T r1 = u[0] + g1 + h * (2.0 * x[2] * x[3] + x[3] * x[3]) - damping * x[2];
    const T r2 = u[1] + g2 - h * x[2] * x[2] - damping * x[3];
    const T det = m11 * m22 - m12 * m12;
    Eigen::Matrix<T, 4, 1> f;
    f << x[2], x[3], (m22 * r1 - m12 * r2) / det, (m11 * r2 - m12 * r1) / det;
    return f;
  }
};

template <class Continuous>
ShootingProblem<Discretized<Continuous>> problemOf(int knots, double dt,
                                                   const Eigen::Vector4d& goal, double bound,
                                                   LossKind loss, double beta, double lambda) {
  using Model = Discretized<Continuous>;
  constexpr int NU = Continuous::NU;
  using Control = Eigen::Matrix<double, NU, 1>;
  ShootingProblem<Model> p(Model{Continuous{}, Integrator::RK4}, knots, dt,
                           Eigen::Vector4d::Zero());
  p.running.push_back(std::make_shared<ControlLossCost<4, 4, NU>>(
      Control::Zero(),
      ElementwiseLoss<NU>(loss, std::vector<double>(NU, beta), std::vector<double>(NU, lambda))));
  p.terminal.push_back(std::make_shared<StateTrackingCost<EuclideanSpace<4>, NU>>(
      goal, Eigen::Vector4d::Constant(100.0)));
  p.setControlBounds(Control::Constant(-bound), Control::Constant(bound));
  return p;
}

struct Outcome {
  SolverResult ddp, lbfgs;
  double ddp_error = 0.0, lbfgs_error = 0.0;
  int ddp_exact_zeros = 0;
};

template <class Model>
Outcome solveBoth(const ShootingProblem<Model>& problem, const Eigen::Vector4d& goal) {
  Outcome o;
  DdpSolver<Model> ddp(problem, SolverOptions{});
  o.ddp = ddp.solve();
  o.ddp_error = (ddp.solution().X.back() - goal).norm();
  for (const auto& u : ddp.solution().U)
    for (int i = 0; i < u.size(); ++i) o.ddp_exact_zeros += u[i] == 0.0 ? 1 : 0;
  NloptOptions n;
  n.max_evaluations = 50 * std::max(o.ddp.evaluations, 1);
  NloptShootingSolver<Model> lbfgs(problem, n);
  o.lbfgs = lbfgs.solve();
  o.lbfgs_error = (lbfgs.solution().X.back() - goal).norm();
  std::printf(
      "  boxfddp %-15s %5d its %6d evals cost %.8g error %.3g exact zeros %d\n"
      "  lbfgs   %-15s %5d its %6d evals cost %.8g error %.3g\n",
      to_string(o.ddp.status).c_str(), o.ddp.iterations, o.ddp.evaluations, o.ddp.cost, o.ddp_error,
      o.ddp_exact_zeros, to_string(o.lbfgs.status).c_str(), o.lbfgs.iterations, o.lbfgs.evaluations,
      o.lbfgs.cost, o.lbfgs_error);
  return o;
}

const Eigen::Vector4d kUpright(M_PI, 0.0, 0.0, 0.0);
const Eigen::Vector4d kArmPose(1.2, -0.8, 0.0, 0.0);

struct Setting {
  const char* name;
  LossKind loss;
  double beta, lambda;
};

TEST(UserModels, AcrobotBoxFddpDefaultsEndAtOrBelowLbfgs) {
  for (const Setting& s :
       {Setting{"huber", LossKind::Huber, 1e-2, 1.0}, Setting{"l1", LossKind::L1, 1e-2, 1e-2}}) {
    std::printf("acrobot %s lambda %g\n", s.name, s.lambda);
    const auto p = problemOf<Acrobot>(401, 0.01, kUpright, 20.0, s.loss, s.beta, s.lambda);
    const Outcome o = solveBoth(p, kUpright);
    EXPECT_TRUE(o.ddp.converged()) << s.name << ": " << o.ddp.message;
    EXPECT_LE(o.ddp.cost, o.lbfgs.cost) << s.name;
    EXPECT_LT(o.ddp_error, 0.01) << s.name;  // upright and at rest
    // L1's zeros are exact (the kinked model): measured 124 of 400.
    if (s.loss == LossKind::L1) {
      EXPECT_GE(o.ddp_exact_zeros, 100) << s.name;
    }
  }
}

TEST(UserModels, PlanarArmBoxFddpDefaultsEndAtOrBelowLbfgs) {
  for (const Setting& s :
       {Setting{"huber", LossKind::Huber, 1e-3, 50.0}, Setting{"l1", LossKind::L1, 1e-3, 0.05}}) {
    std::printf("planar arm %s lambda %g\n", s.name, s.lambda);
    const auto p = problemOf<PlanarArm>(201, 0.01, kArmPose, 10.0, s.loss, s.beta, s.lambda);
    const Outcome o = solveBoth(p, kArmPose);
    EXPECT_TRUE(o.ddp.converged()) << s.name << ": " << o.ddp.message;
    EXPECT_LE(o.ddp.cost, o.lbfgs.cost) << s.name;
    EXPECT_LT(o.ddp_error, 0.01) << s.name;  // at the pose, at rest
    if (s.loss == LossKind::L1) {
      EXPECT_GE(o.ddp_exact_zeros, 200) << s.name;  // 271 of 400
    }
  }
}

}  // namespace
}  // namespace jetddp
