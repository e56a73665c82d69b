// Outputs for any model: model names in trajectory.csv, the summary of a user's problem
// (loss found among its terms, zeros counted from the loss's reference), the run folder, and
// atomic writes that never leave a partial or destroyed file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "costs/control_loss_cost.hpp"
#include "costs/state_tracking_cost.hpp"
#include "io/output_files.hpp"
#include "io/run_folder.hpp"
#include "io/summarize.hpp"
#include "models/double_integrator.hpp"
#include "models/integrators.hpp"
#include "solvers/ddp_solver.hpp"

namespace jetddp {
namespace {

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A user's model without names, and one with.
struct Plain {
  static constexpr int NX = 2, NU = 1;
  template <class T>
  Eigen::Matrix<T, 2, 1> step(const Eigen::Matrix<T, 2, 1>& x, const Eigen::Matrix<T, 1, 1>& u,
                              double dt) const {
    Eigen::Matrix<T, 2, 1> n;
    n[0] = x[0] + dt * x[1];
    n[1] = x[1] + dt * u[0];
    return n;
  }
};
struct Named : Plain {
  std::vector<std::string> stateNames() const { return {"position", "speed"}; }
  std::vector<std::string> controlNames() const { return {"push"}; }
};
struct WrongCount : Plain {
  std::vector<std::string> stateNames() const { return {"only_one"}; }
};

TEST(ModelNames, FromTheModelOrNumbered) {
  EXPECT_EQ(stateNamesOf(Plain{}), (std::vector<std::string>{"x0", "x1"}));
  EXPECT_EQ(controlNamesOf(Plain{}), (std::vector<std::string>{"u0"}));
  EXPECT_EQ(stateNamesOf(Named{}), (std::vector<std::string>{"position", "speed"}));
  EXPECT_EQ(controlNamesOf(Named{}), (std::vector<std::string>{"push"}));
  EXPECT_EQ(stateNamesOf(WrongCount{}), (std::vector<std::string>{"x0", "x1"}));
  const Discretized<DoubleIntegrator<2>> di{{}, Integrator::ExplicitEuler};
  EXPECT_EQ(stateNamesOf(di), (std::vector<std::string>{"q0", "q1", "v0", "v1"}));
  EXPECT_EQ(controlNamesOf(di), (std::vector<std::string>{"a0", "a1"}));
}

TEST(TrajectoryCsv, NamedColumnsAndNanForTheLastControl) {
  Trajectory<2, 1> traj(3);
  traj.X[1] << 0.5, 0.25;
  traj.U[0] << 1.0;
  traj.U[1] << -0.125;
  EXPECT_EQ(trajectoryCsv(traj, 0.1, stateNamesOf(Named{}), controlNamesOf(Named{})),
            "t,position,speed,push\n0,0,0,1\n0.1,0.5,0.25,-0.125\n0.2,0,0,nan\n");
}

ShootingProblem<Named> reachProblem() {
  ShootingProblem<Named> p(Named{}, 41, 0.05, Eigen::Vector2d::Zero());
  using Control = Eigen::Matrix<double, 1, 1>;
  p.running.push_back(std::make_shared<ControlLossCost<2, 2, 1>>(
      Control::Zero(), ElementwiseLoss<1>(LossKind::Huber, {1e-3}, {1.0}), Control(0.5)));
  p.terminal.push_back(std::make_shared<StateTrackingCost<EuclideanSpace<2>, 1>>(
      Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Constant(100.0)));
  p.setControlBounds(Control(-4.0), Control(4.0));
  return p;
}

TEST(Summarize, UserProblemGetsTheSummaryFields) {
  const ShootingProblem<Named> problem = reachProblem();
  SolverOptions o;
  o.kind = SolverKind::BoxFddp;
  DdpSolver<Named> solver(problem, o);
  const SolverResult r = solver.solve();
  RunLabels labels;
  labels.problem = "slider";
  labels.solver = "boxfddp";
  const SolveSummary s =
      summarize(problem, r, solver.solution(), Eigen::Vector2d(1.0, 0.0), labels);
  EXPECT_EQ(s.problem, "slider");
  EXPECT_EQ(s.loss, "huber");
  EXPECT_EQ(s.beta, std::vector<double>{1e-3});
  EXPECT_EQ(s.lambda, std::vector<double>{1.0});
  EXPECT_EQ(s.num_controls, 40u);
  EXPECT_EQ(s.cost, r.cost);
  EXPECT_NEAR(s.task_cost + s.control_cost, r.cost, 1e-12 * std::max(1.0, r.cost));
  EXPECT_EQ(s.state_names, (std::vector<std::string>{"position", "speed"}));
  EXPECT_EQ(s.umax, std::vector<double>{4.0});
  // Zeros count deviations from the loss's reference (0.5), not from 0, in the well
  // [0.5 - 1e-3, 0.5 + 1e-3] as the loss places its edges: the support polish sets controls
  // exactly on 0.5 + 1e-3, which is 0.501 while 0.501 - 0.5 exceeds 1e-3 by an ulp.
  std::size_t near_reference = 0, exactly = 0;
  for (const auto& u : solver.solution().U) {
    near_reference += u[0] >= 0.5 - 1e-3 && u[0] <= 0.5 + 1e-3;
    exactly += u[0] == 0.5;
  }
  EXPECT_EQ(s.zero_controls, near_reference);
  EXPECT_EQ(s.exact_zero_controls, exactly);
  EXPECT_LT(s.final_state_error, 0.05);
  const std::string json = summaryJson(s);
  for (const char* field :
       {"\"state_names\": [\"position\", \"speed\"]", "\"control_names\": [\"push\"]",
        "\"exact_zero_controls\": ", "\"problem\": \"slider\""})
    EXPECT_NE(json.find(field), std::string::npos) << field << "\n" << json;
}

TEST(RunFolder, WritesTheThreeFilesOfTheProgram) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_run_folder_test";
  std::filesystem::remove_all(dir);
  const ShootingProblem<Named> problem = reachProblem();
  DdpSolver<Named> solver(problem, SolverOptions{});
  const SolverResult r = solver.solve();
  const SolveSummary s = summarize(problem, r, solver.solution(), Eigen::Vector2d(1.0, 0.0), {});
  writeRunFolder(dir.string(), s, problem, solver.solution(), r.history);
  EXPECT_EQ(readAll(dir / "summary.json"), summaryJson(s));
  EXPECT_EQ(readAll(dir / "trajectory.csv").rfind("t,position,speed,push\n", 0), 0u);
  std::ifstream iterations(dir / "iterations.csv");
  int rows = -1;
  for (std::string line; std::getline(iterations, line);) ++rows;
  EXPECT_EQ(rows, r.iterations);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos);
    ++files;
  }
  EXPECT_EQ(files, 3u);
  std::filesystem::remove_all(dir);
}

TEST(OutputFiles, AtomicReplaceAndFailureKeepsTheOldFile) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_atomic_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto file = dir / "result.csv";
  writeFileAtomically(file, "first\n");
  writeFileAtomically(file, "second\n");
  EXPECT_EQ(readAll(file), "second\n");
  // A target that is a directory cannot be replaced: the error names it, nothing is left over.
  std::filesystem::create_directories(dir / "taken");
  std::ofstream(dir / "taken" / "inside") << "x";
  EXPECT_THROW(writeFileAtomically(dir / "taken", "third\n"), OutputError);
  EXPECT_EQ(readAll(dir / "taken" / "inside"), "x");
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  try {
    writeFileAtomically("/proc/jetddp_no/file.csv", "x");
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/jetddp_no/file.csv"), std::string::npos);
  }
  EXPECT_THROW(makeOutputDirectory("/proc/jetddp_cannot"), OutputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace jetddp
