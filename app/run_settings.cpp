#include "app/run_settings.hpp"

#include <iostream>

namespace jetddp {

void declareRunFlags(ArgParser& args) {
  for (const char* flag : {"--problem", "--solver", "--loss", "--beta", "--lambda", "--T", "--dt",
                           "--integrator", "--max-iter", "--gradient-tol", "--cost-tol",
                           "--reg-init", "--hessian-floor", "--curvature", "--zero-tol", "--out",
                           "--umin", "--umax", "--lbfgs-memory", "--nlopt-ftol", "--urdf",
                           "--reference", "--srdf", "--group", "--target"})
    args.declareValue(flag);
  for (const char* flag : {"--clamp", "--json", "--verbose", "--help"}) args.declareSwitch(flag);
}

const char* runFlagsHelp() {
  return R"(  --problem P        cartpole | pendulum | double-integrator | satellite | valkyrie
                     (default cartpole)
  --urdf PATH        satellite: the model (default: the shipped one); valkyrie: the robot
                     (default ../shared/reference/valkyrie/valkyrie_sim.urdf)
  --reference PATH   satellite: per-knot tracking reference CSV (default: generated stages)
  --srdf PATH        valkyrie: SRDF with the joint group (default: the URDF's path, .srdf)
  --group G          valkyrie: SRDF group giving floating base and joint order (whole_body)
  --target X,Y,Z     valkyrie: right palm target in m (default 0.5,0.2,0.9)
  --loss L           l2 | l1 | smoothl1 | huber | pseudohuber     (default huber;
                     valkyrie l2, with lambda 1 and |u| <= 50; pseudohuber lambda 1000,
                     |u| <= 10)
  --beta B[,B..]     loss shape, one value or one per control     (default 1e-3)
  --lambda L[,L..]   loss weight; default per loss: huber 25, pseudohuber 25,
                     smoothl1 0.023, l1 0.025, l2 1e-3
  --hessian-floor H  smallest loss curvature in Q_uu              (default 1e-6)
  --curvature C      loss curvature in Q_uu: exact (the paper) or secant (l'(u)/u
                     outside beta: fewer backtracking steps)     (default exact)
  --T N              number of knots                              (default per problem)
  --dt DT            time step in s                               (default per problem)
  --integrator I     euler | semi-implicit-euler | rk4            (default per problem)
  --umin U[,U..]     lower control bounds, one or one per control (default per problem)
  --umax U[,U..]     upper control bounds (cart-pole +-30 N, pendulum +-5, double
                     integrator +-2); the box solvers and lbfgs enforce them, fddp
                     with --clamp
  --max-iter N       iteration limit (NLopt: evaluations x 5)     (default 1000)
  --gradient-tol G   stop when the expected improvement < G; NLopt: projected gradient
                     needed to call a stop converged              (default 1e-5)
  --cost-tol C       stop when an accepted step changes J by < C*max(1,|J|) (default 1e-6)
  --nlopt-ftol F     NLopt's relative function tolerance          (default 1e-10)
  --reg-init R       initial regularisation                       (default 0.1)
  --lbfgs-memory M   L-BFGS correction pairs (NLopt)              (default 20)
  --clamp            clamp controls to their limits in the forward pass
  --zero-tol TOL     tolerance of zero_controls_tol               (default 1e-2)
  --out DIR          output directory
  --json             JSON on stdout
  --verbose          one line per iteration on stderr (DDP family)
  --help             this text
)";
}

std::string nloptAlgorithmOf(const std::string& solver) {
  if (solver == "lbfgs") return "LD_LBFGS";
  if (solver.rfind("nlopt:", 0) == 0) return solver.substr(6);
  return "";
}

void checkSolverName(const std::string& solver) {
  const std::string algorithm = nloptAlgorithmOf(solver);
  try {
    if (algorithm.empty()) {
      parseSolverKind(solver);
    } else {
      parseGradientAlgorithm(algorithm);
    }
  } catch (const InvalidInput& e) {
    if (algorithm.empty())
      throw UsageError(std::string(e.what()) + ", lbfgs or nlopt:<ALGORITHM>");
    throw UsageError(e.what());
  }
}

std::vector<double> problemDefaultLambda(const std::string& problem, LossKind loss) {
  if (problem == "satellite") return {1e-3};
  if (problem == "valkyrie") return {valkyrieDefaultLambda(loss)};
  return {};  // ControlLossSettings::lambdaOrDefault: the cart-pole's per-loss defaults
}

RunSettings readRunSettings(const ArgParser& args, bool loss_from_caller) {
  RunSettings s;
  s.problem = args.value("--problem", s.problem);
  s.solver = args.value("--solver", s.solver);
  // The satellite's (section 5) and Valkyrie's (section 6) settings of the spec differ from
  // the cart-pole's.
  const bool satellite = s.problem == "satellite";
  const bool valkyrie = s.problem == "valkyrie";
  const int max_iter = args.integer("--max-iter", satellite ? 200 : valkyrie ? 500 : 1000);
  s.options.max_iterations = max_iter;
  s.options.gradient_tolerance = args.number("--gradient-tol", valkyrie ? 1e-4 : 1e-5);
  s.options.cost_tolerance = args.number("--cost-tol", satellite ? 1e-5 : 1e-6);
  s.options.reg_init = args.number("--reg-init", satellite ? 10.0 : valkyrie ? 1e-3 : 0.1);
  s.urdf = args.value("--urdf", "");
  s.srdf = args.value("--srdf", "");
  s.group = args.value("--group", s.group);
  s.target = args.numbers("--target", {});
  s.reference = args.value("--reference", "");
  s.options.clamp_controls = args.has("--clamp");
  if (args.has("--verbose")) s.options.log = &std::cerr;
  // NLopt counts objective evaluations, several per quasi-Newton iteration.
  s.nlopt.max_evaluations = 5 * max_iter;
  s.nlopt.gradient_tolerance = s.options.gradient_tolerance;
  s.nlopt.ftol_rel = args.number("--nlopt-ftol", s.nlopt.ftol_rel);
  s.nlopt.lbfgs_memory = args.integer("--lbfgs-memory", s.nlopt.lbfgs_memory);
  s.control.loss = parseLossKind(loss_from_caller ? "huber" : args.value("--loss", valkyrie ? "l2" : "huber"));
  s.control.beta = {satellite ? 1.0 : 1e-3};
  s.control.lambda = problemDefaultLambda(s.problem, s.control.loss);
  if (!loss_from_caller) {
    s.control.beta = args.numbers("--beta", s.control.beta);
    s.control.lambda = args.numbers("--lambda", s.control.lambda);
  }
  s.control.hessian_floor = args.number("--hessian-floor", kDefaultHessianFloor);
  s.control.curvature = parseCurvatureModel(args.value("--curvature", "exact"));
  s.zero_tol = args.number("--zero-tol", 1e-2);
  s.json = args.has("--json");
  s.out = args.value("--out", "");
  s.umin = args.numbers("--umin", {});
  s.umax = args.numbers("--umax", {});
  require(s.zero_tol >= 0.0, "--zero-tol must be >= 0, got ", s.zero_tol);
  s.options.validate();
  s.nlopt.validate();
  return s;
}

}  // namespace jetddp
