// The jetddp program: exit codes, JSON fields, output files, one-line errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ProgramRun {
  int code;
  std::string out;
};

// Runs the program with `args` in the working directory `dir` (default: the test's); stdout
// and stderr captured together.
ProgramRun run(const std::string& args, const std::string& dir = "") {
  const std::string cmd = (dir.empty() ? std::string() : "cd " + dir + " && ") +
                          std::string(JETDDP_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

double jsonNumber(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return NAN;
  return std::stod(json.substr(at + key.size() + 4));
}

TEST(Cli, DefaultSolveIsTheSparseCartPoleAndConverges) {
  const ProgramRun r = run("solve --json");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* key : {"problem",
                          "solver",
                          "loss",
                          "beta",
                          "lambda",
                          "status",
                          "converged",
                          "iterations",
                          "cost",
                          "task_cost",
                          "control_cost",
                          "final_state_error",
                          "zero_controls",
                          "zero_controls_tol",
                          "num_controls",
                          "max_abs_control",
                          "solve_time_s",
                          "bounds_violation",
                          "stationarity",
                          "gradient_norm",
                          "exact_zero_controls"})
    EXPECT_NE(r.out.find("\"" + std::string(key) + "\": "), std::string::npos) << key;
  EXPECT_NE(r.out.find("\"problem\": \"cartpole\""), std::string::npos);
  EXPECT_NE(r.out.find("\"loss\": \"huber\""), std::string::npos);
  EXPECT_NE(r.out.find("\"status\": \"converged\""), std::string::npos);
  EXPECT_LT(jsonNumber(r.out, "final_state_error"), 1e-2);
  // Converged means the stationarity measure passed its test (SolverOptions).
  EXPECT_LE(jsonNumber(r.out, "stationarity"), 0.05);
  EXPECT_GT(jsonNumber(r.out, "gradient_norm"), 0.0);
  EXPECT_EQ(jsonNumber(r.out, "num_controls"), 199);
  EXPECT_NE(r.out.find("\"solver\": \"boxfddp\""), std::string::npos);
  EXPECT_EQ(jsonNumber(r.out, "bounds_violation"), 0.0);
  EXPECT_LE(jsonNumber(r.out, "max_abs_control"), 30.0);

  const ProgramRun l2 = run("solve --loss l2 --json");
  ASSERT_EQ(l2.code, 0) << l2.out;
  EXPECT_GT(jsonNumber(r.out, "zero_controls"), jsonNumber(l2.out, "zero_controls"));
}

// --threads changes who computes the knots, never the answer: the satellite (its knots split
// on 2 threads by default) and the cart-pole with every loop split give the same summary,
// but for the times and the thread count it records, on 1 and 2 threads.
TEST(Cli, ThreadsGiveTheSameSummaryBitwise) {
  const auto without_times = [](std::string json) {
    std::istringstream in(json);
    std::string line, kept;
    while (std::getline(in, line))
      if (line.find("time") == std::string::npos && line.find("\"threads\": ") == std::string::npos)
        kept += line + "\n";
    return kept;
  };
  for (const std::string problem : {"--problem satellite --T 300 --max-iter 15",
                                    "--max-iter 60 --solver-options thread_min_work_s=0",
                                    "--track-limit 0.8 --loss l1 --lambda 0.025 "
                                    "--solver-options thread_min_work_s=0"}) {
    const ProgramRun one = run("solve " + problem + " --threads 1 --json");
    const ProgramRun two = run("solve " + problem + " --threads 2 --json");
    ASSERT_NE(one.out.find("\"cost\""), std::string::npos) << one.out;
    EXPECT_EQ(without_times(one.out), without_times(two.out)) << problem;
  }
}

TEST(Cli, TextSummaryIsReadable) {
  const ProgramRun r = run("solve --problem double-integrator --solver ilqr");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("status         converged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("zero controls"), std::string::npos);
}

TEST(Cli, BadUsageExitsWithTwoAndOneLine) {
  for (const char* args :
       {"solve --bogus", "solve --beta 0", "solve --lambda -1", "solve --T 1", "solve --dt -0.1",
        "solve --dt abc", "solve --loss huberish", "solve --solver newton", "solve --problem moon",
        "solve --T", "solve --max-iter 2.5", "frobnicate", ""}) {
    const ProgramRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
  }
  EXPECT_NE(run("solve --beta 0").out.find("--beta: values must be finite and > 0, got '0'"),
            std::string::npos);
  EXPECT_NE(run("solve --bogus").out.find("unknown flag '--bogus'"), std::string::npos);
}

TEST(Cli, BoundsFromTheCommandLine) {
  const ProgramRun r = run("solve --solver boxfddp --umin -12 --umax 12 --loss l2 --json");
  EXPECT_LE(jsonNumber(r.out, "max_abs_control"), 12.0) << r.out;
  EXPECT_EQ(jsonNumber(r.out, "bounds_violation"), 0.0);
  const ProgramRun bad = run("solve --umin -1,2");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--umin needs 1 value, got 2"), std::string::npos) << bad.out;
  EXPECT_EQ(run("solve --umin 5 --umax 1").code, 2);
}

TEST(Cli, NotConvergedExitsWithThree) {
  const ProgramRun r = run("solve --max-iter 3 --json");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("\"status\": \"max_iterations\""), std::string::npos);
  EXPECT_NE(r.out.find("\"converged\": false"), std::string::npos);
}

TEST(Cli, WritesOutputFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_cli_test_out";
  std::filesystem::remove_all(dir);
  const ProgramRun r = run("solve --T 50 --dt 0.04 --loss pseudohuber --out " + dir.string());
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.out;
  std::ifstream traj(dir / "trajectory.csv");
  std::string header;
  std::getline(traj, header);
  EXPECT_EQ(header, "t,p,theta,pdot,thetadot,force");
  int rows = 0;
  std::string last;
  for (std::string line; std::getline(traj, line);) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 50);
  EXPECT_EQ(last.substr(last.size() - 4), ",nan") << last;
  std::ifstream iters(dir / "iterations.csv");
  std::getline(iters, header);
  EXPECT_EQ(header.rfind("iteration,cost,gap,regularization,step_length", 0), 0u);
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, UnwritableOutputIsAnErrorNamingThePath) {
  const ProgramRun r = run("solve --T 20 --out /proc/jetddp_cannot_write_here");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("/proc/jetddp_cannot_write_here"), std::string::npos) << r.out;
}

TEST(Cli, HelpAndVersion) {
  EXPECT_EQ(run("--help").code, 0);
  const ProgramRun help = run("solve --help");
  EXPECT_EQ(help.code, 0);
  // Defaults come from each problem's declaration: the satellite's regularisation is 10.
  for (const char* text :
       {"--reg-init R", "satellite=10", "pendulum=0.1", "--urdf PATH", "satellite: the model",
        "valkyrie: the robot", "quadrotor: hover", "(default cartpole)", "--max-iter N"})
    EXPECT_NE(help.out.find(text), std::string::npos) << text << "\n" << help.out;
  EXPECT_EQ(run("grid --help").code, 0);
  EXPECT_EQ(run("compare --help").code, 0);
  const ProgramRun v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("jetddp ", 0), 0u);
}

}  // namespace

namespace {

// Presets that are one computation on the problem are solved once and named: from a rollout
// FDDP takes iLQR's steps and BoxFDDP BoxDDP's; without finite bounds BoxFDDP is FDDP.
TEST(Cli, CompareSaysWhenTwoSolversAreTheSameComputation) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_cli_compare_same";
  std::filesystem::remove_all(dir);
  const ProgramRun r =
      run("compare --solvers fddp,ilqr,boxfddp,boxddp --loss l2 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("ilqr is the same computation as fddp on this problem (a feasible start "
                       "(--init rollout): no gaps to close): solved once"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("boxddp is the same computation as boxfddp"), std::string::npos) << r.out;
  std::ifstream csv(dir / "compare.csv");
  std::string header, fddp, ilqr, boxfddp, boxddp;
  std::getline(csv, header);
  std::getline(csv, fddp);
  std::getline(csv, ilqr);
  std::getline(csv, boxfddp);
  std::getline(csv, boxddp);
  EXPECT_EQ(header.substr(header.size() - 8), ",same_as");
  EXPECT_EQ(ilqr.substr(ilqr.size() - 5), ",fddp");
  EXPECT_EQ(boxddp.substr(boxddp.size() - 8), ",boxfddp");
  EXPECT_EQ(fddp.back(), ',');  // solved itself
  // The twin's row is its result under its own name.
  EXPECT_EQ(ilqr.substr(5), fddp.substr(5) + "fddp");
  std::filesystem::remove_all(dir);
  // From interpolated states the multiple-shooting solvers are their own computation; without
  // bounds the box solvers are not.
  const ProgramRun states =
      run("compare --solvers fddp,ilqr,boxfddp --loss l2 --umin -inf --umax inf --init interpolate "
          "--out " +
          dir.string());
  EXPECT_EQ(states.out.find("ilqr is the same"), std::string::npos) << states.out;
  EXPECT_NE(states.out.find("boxfddp is the same computation as fddp on this problem (no finite "
                            "control bound)"),
            std::string::npos)
      << states.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, CompareRunsEverySolverOnTheSameProblem) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_cli_compare";
  std::filesystem::remove_all(dir);
  const ProgramRun r =
      run("compare --problem cartpole --solvers boxfddp,lbfgs --loss l2 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("boxfddp"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lbfgs"), std::string::npos);
  std::ifstream csv(dir / "compare.csv");
  std::string header, row1, row2;
  std::getline(csv, header);
  std::getline(csv, row1);
  std::getline(csv, row2);
  EXPECT_EQ(header.rfind("solver,status,converged,iterations,evaluations,cost,task_cost", 0), 0u);
  EXPECT_EQ(row1.rfind("boxfddp,", 0), 0u);
  EXPECT_EQ(row2.rfind("lbfgs,", 0), 0u);
  EXPECT_TRUE(std::filesystem::exists(dir / "convergence_boxfddp.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "convergence_lbfgs.csv"));
  std::filesystem::remove_all(dir);

  // L-BFGS stops at its evaluation limit here: compare exits 3 (not every solver converged),
  // and 0 when all did.
  const ProgramRun json = run("compare --solvers boxfddp,lbfgs --json --out " + dir.string());
  ASSERT_EQ(json.code, 3) << json.out;
  EXPECT_NE(json.out.find("\"status\": \"max_iterations\""), std::string::npos) << json.out;
  EXPECT_EQ(run("compare --solvers boxfddp,fddp --out " + dir.string()).code, 0);
  EXPECT_EQ(json.out.front(), '[');
  EXPECT_NE(json.out.find("\"solver\": \"lbfgs\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

// The cart on a finite track (an augmented-Lagrangian solve around BoxFDDP): the limit holds
// and is active, the goal is reached, the L1 loss keeps exact zeros, and the files say so.
TEST(Cli, CartPoleOnAFiniteTrack) {
  const std::string dir = "cli_track_limit";
  std::filesystem::remove_all(dir);
  const ProgramRun r = run("solve --track-limit 0.8 --loss l1 --lambda 0.025 --json --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\"status\": \"converged\""), std::string::npos) << r.out;
  EXPECT_LE(jsonNumber(r.out, "constraint_violation"), 1e-6);
  EXPECT_EQ(jsonNumber(r.out, "constraint_tolerance"), 1e-6);
  EXPECT_GE(jsonNumber(r.out, "outer_iterations"), 2);
  EXPECT_GT(jsonNumber(r.out, "multiplier_norm"), 0.0);
  EXPECT_GE(jsonNumber(r.out, "exact_zero_controls"), 100);
  EXPECT_EQ(jsonNumber(r.out, "track_limit"), 0.8);
  EXPECT_NE(r.out.find("\"task_reached\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("track_limit (inequality, running)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"augmented_lagrangian\""), std::string::npos) << r.out;
  // The cart reaches the end of the track and stays on it.
  std::ifstream traj(dir + "/trajectory.csv");
  std::string line;
  std::getline(traj, line);
  double widest = 0.0;
  while (std::getline(traj, line)) {
    std::stringstream row(line);
    std::string t, p;
    std::getline(row, t, ',');
    std::getline(row, p, ',');
    widest = std::max(widest, std::abs(std::stod(p)));
  }
  EXPECT_LE(widest, 0.8 + 1e-6);
  EXPECT_GE(widest, 0.8 - 1e-3);  // active: the unconstrained swing-up goes to 0.98 m
  std::ifstream iterations(dir + "/iterations.csv");
  std::getline(iterations, line);
  EXPECT_NE(line.find("constraint_violation"), std::string::npos) << line;
  std::filesystem::remove_all(dir);

  // Without constraints the fields are there and say so.
  const ProgramRun plain = run("solve --json");
  EXPECT_EQ(jsonNumber(plain.out, "constraint_violation"), 0.0);
  EXPECT_EQ(jsonNumber(plain.out, "outer_iterations"), 0.0);
  EXPECT_EQ(plain.out.find("constraints    "), std::string::npos);
}

TEST(Cli, ConstraintsThatCannotHoldOrDoNotApply) {
  // 0.4 m of track does not leave room to swing up in 2 s: the goal as an equality is reported
  // infeasible with what is left of it.
  const ProgramRun r = run("solve --track-limit 0.4 --terminal-equality --loss l1 --lambda 0.025");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("infeasible: the constraints stay violated by"), std::string::npos) << r.out;
  const ProgramRun lbfgs = run("solve --track-limit 0.8 --solver lbfgs");
  EXPECT_EQ(lbfgs.code, 2);
  EXPECT_NE(lbfgs.out.find("use LD_SLSQP"), std::string::npos) << lbfgs.out;
  EXPECT_EQ(run("solve --track-limit -1").code, 2);
  EXPECT_EQ(run("solve --track-limit 0.5 --problem pendulum").code, 2);
  EXPECT_EQ(run("mpc --track-limit 0.5").code, 2);
  EXPECT_EQ(run("solve --track-limit 0.8 --constraint-tol 0").code, 2);
}

// The other problems' constraints: a quadrotor around two spheres on its straight path and
// above the ground, the satellite around a sphere on its path, Valkyrie within its hard limits.
TEST(Cli, ObstaclesKeepOutZonesAndHardJointLimits) {
  const ProgramRun quad =
      run("solve --problem quadrotor --obstacle 0.5,0.25,0.15,0.1 --obstacle 0.8,0.4,0.25,0.08 "
          "--min-altitude 0 --json");
  ASSERT_EQ(quad.code, 0) << quad.out;
  EXPECT_LE(jsonNumber(quad.out, "constraint_violation"), 1e-6);
  EXPECT_GT(jsonNumber(quad.out, "multiplier_norm"), 0.0);  // an obstacle is in the way
  EXPECT_NE(quad.out.find("obstacle_2 (inequality, running)"), std::string::npos) << quad.out;
  EXPECT_EQ(run("solve --problem quadrotor --obstacle 0.5,0.25,0.15").code, 2);
  EXPECT_EQ(run("solve --problem quadrotor --obstacle 0.5,0.25,0.15,0").code, 2);
  EXPECT_EQ(run("solve --problem quadrotor --min-altitude 0.5").code, 2);  // start is at 0

  const ProgramRun sat = run("solve --problem satellite --keep-out 2.5,0,5,0.3 --json");
  ASSERT_EQ(sat.code, 0) << sat.out;
  EXPECT_LE(jsonNumber(sat.out, "constraint_violation"), 1e-6);
  EXPECT_GT(jsonNumber(sat.out, "multiplier_norm"), 0.0);
  EXPECT_GE(jsonNumber(sat.out, "zero_controls") / jsonNumber(sat.out, "num_controls"), 0.95);
  EXPECT_NE(sat.out.find("\"task_reached\": true"), std::string::npos) << sat.out;

  const ProgramRun valkyrie = run("solve --problem valkyrie --hard-joint-limits --json");
  ASSERT_EQ(valkyrie.code, 0) << valkyrie.out;
  EXPECT_LE(jsonNumber(valkyrie.out, "constraint_violation"), 1e-6);
  EXPECT_EQ(jsonNumber(valkyrie.out, "joint_limit_violation"), 0.0);
  EXPECT_NE(valkyrie.out.find("joint_limits (inequality, terminal)"), std::string::npos);
}

TEST(Cli, SolveWithNloptAndBadAlgorithms) {
  const ProgramRun r = run("solve --solver lbfgs --loss l2 --json");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\"solver\": \"lbfgs\""), std::string::npos);
  EXPECT_EQ(run("solve --solver nlopt:LN_COBYLA").code, 2);
  EXPECT_EQ(run("solve --solver nlopt:LD_WHAT").code, 2);
  EXPECT_EQ(run("compare --solvers boxfddp,newton").code, 2);
}

}  // namespace

namespace {

TEST(Cli, SatelliteSolveMeetsTheSpec) {
  const ProgramRun r = run("solve --problem satellite --json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(jsonNumber(r.out, "bounds_violation"), 0.0);
  EXPECT_EQ(jsonNumber(r.out, "num_controls"), 1399 * 18);
  EXPECT_LT(jsonNumber(r.out, "final_position_error_m"), 0.1);
  EXPECT_LT(jsonNumber(r.out, "final_orientation_error_rad"), 0.05);
  EXPECT_NE(r.out.find("\"thruster_impulse_Ns\": ["), std::string::npos);
  EXPECT_NE(r.out.find("\"stage_end_position_error_m\": ["), std::string::npos);
  EXPECT_EQ(run("solve --problem satellite --urdf /nonexistent.urdf").code, 2);
  EXPECT_EQ(run("solve --problem satellite --integrator rk4").code, 2);
}

}  // namespace

const std::string kValkyrieUrdf = std::string(JETDDP_TEST_DATA_DIR) + "/valkyrie/valkyrie.urdf";

TEST(Cli, ValkyrieL2AndPseudoHuber) {
  const ProgramRun l2 = run("solve --problem valkyrie --urdf " + kValkyrieUrdf + " --json");
  ASSERT_EQ(l2.code, 0) << l2.out;
  const ProgramRun ph =
      run("solve --problem valkyrie --urdf " + kValkyrieUrdf + " --loss pseudohuber --json");
  ASSERT_EQ(ph.code, 0) << ph.out;
  for (const ProgramRun* r : {&l2, &ph}) {
    EXPECT_NE(r->out.find("\"problem\": \"valkyrie\""), std::string::npos);
    EXPECT_NE(r->out.find("\"active_joint_names\": ["), std::string::npos);
    EXPECT_NE(r->out.find("\"hold_links\": [\"leftFoot\", \"rightFoot\"]"), std::string::npos);
    EXPECT_LT(jsonNumber(r->out, "palm_error"), 0.01);
    EXPECT_EQ(jsonNumber(r->out, "num_controls"), 20 * 38);
    EXPECT_LT(jsonNumber(r->out, "solve_time_s"), 60.0);
    EXPECT_EQ(jsonNumber(r->out, "bounds_violation"), 0.0);
  }
  EXPECT_NE(l2.out.find("\"loss\": \"l2\""), std::string::npos);
  EXPECT_LE(jsonNumber(l2.out, "max_abs_control"), 50.0);
  EXPECT_LE(jsonNumber(ph.out, "max_abs_control"), 10.0);
  EXPECT_LE(2 * jsonNumber(ph.out, "active_joints"), jsonNumber(l2.out, "active_joints"));
}

TEST(Cli, ShippedDataFromAnyWorkingDirectory) {
  const ProgramRun valkyrie = run("solve --problem valkyrie --max-iter 2 --json", "/");
  EXPECT_EQ(valkyrie.code, 3) << valkyrie.out;
  EXPECT_NE(valkyrie.out.find("\"coordinate_names\": [\"world_joint_x\""), std::string::npos)
      << valkyrie.out;
  const ProgramRun data = run("data valkyrie/valkyrie.urdf", "/tmp");
  EXPECT_EQ(data.code, 0) << data.out;
  EXPECT_TRUE(std::filesystem::exists(data.out.substr(0, data.out.size() - 1))) << data.out;
  EXPECT_EQ(run("data no/such/file").code, 2);
}

TEST(Cli, FlagsOfAnotherProblemAreRejected) {
  for (const char* args : {"solve --urdf x.urdf", "solve --problem pendulum --target 1,2,3",
                           "solve --problem satellite --srdf a.srdf", "grid --reference r.csv"}) {
    const ProgramRun r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.out.find("does not apply to --problem"), std::string::npos)
        << args << ": " << r.out;
  }
}

TEST(Cli, QuadrotorFliesWithSparseRotorCommands) {
  const ProgramRun r = run("solve --problem quadrotor --json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_LT(jsonNumber(r.out, "final_state_error"), 1e-2);
  EXPECT_EQ(jsonNumber(r.out, "num_controls"), 400);
  // Zeros are deviations from hover thrust (the loss's reference).
  EXPECT_GT(jsonNumber(r.out, "zero_controls"), 340);
  EXPECT_NE(r.out.find("\"control_names\": [\"f1\", \"f2\", \"f3\", \"f4\"]"), std::string::npos);
  EXPECT_EQ(jsonNumber(r.out, "bounds_violation"), 0.0);
  const ProgramRun ddp = run("solve --problem quadrotor --solver ddp --clamp --json");
  EXPECT_EQ(ddp.code, 0) << ddp.out;
  EXPECT_LT(jsonNumber(ddp.out, "final_state_error"), 1e-2);
}

TEST(Cli, ValkyrieBadInput) {
  const ProgramRun missing = run("solve --problem valkyrie --urdf /no/such.urdf");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("URDF /no/such.urdf: no such file"), std::string::npos) << missing.out;
  const std::string robot = std::string(JETDDP_TEST_DATA_DIR) + "/robots/branch_robot.urdf";
  const ProgramRun small = run("solve --problem valkyrie --urdf " + robot);
  EXPECT_EQ(small.code, 2);
  EXPECT_NE(small.out.find("has 10 generalised coordinates, expected 38"), std::string::npos)
      << small.out;
  const ProgramRun target = run("solve --problem valkyrie --urdf " + robot + " --target 1,2");
  EXPECT_EQ(target.code, 2);
  EXPECT_NE(target.out.find("--target needs 3 values (x,y,z in m), got 2"), std::string::npos)
      << target.out;
}

// The grid's rows without solve_time_s (column 12), which varies between runs.
std::string withoutTimes(const std::string& path) {
  std::ifstream in(path);
  std::string out, line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string field;
    for (int column = 1; std::getline(ss, field, ','); ++column)
      if (column != 12) out += field + ",";
    out += "\n";
  }
  return out;
}

const std::string kGrid = "grid --loss huber,pseudohuber --beta 1e-3:1e-1:3 --lambda 1,10 --quiet";

TEST(Cli, GridRowsDoNotDependOnJobs) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_grid_jobs";
  std::filesystem::create_directories(dir);
  const ProgramRun one = run(kGrid + " --jobs 1 --out " + (dir / "one.csv").string());
  ASSERT_EQ(one.code, 0) << one.out;
  const ProgramRun two = run(kGrid + " --jobs 2 --out " + (dir / "two.csv").string());
  ASSERT_EQ(two.code, 0) << two.out;
  const std::string rows = withoutTimes((dir / "one.csv").string());
  EXPECT_EQ(rows, withoutTimes((dir / "two.csv").string()));
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 2 + 2 * 3 * 2);
  // The configuration line, then the header.
  EXPECT_EQ(rows.rfind("# jetddp grid configuration: version=", 0), 0u) << rows;
  EXPECT_NE(rows.find("; problem=cartpole; solver=boxfddp; T=200; dt=0.01;"), std::string::npos)
      << rows;
  EXPECT_NE(
      rows.find("\nloss,beta,lambda,status,iterations,cost,task_cost,control_cost,zero_controls,"
                "zero_controls_tol,final_state_error,"),
      std::string::npos);
  EXPECT_NE(rows.find("\npseudohuber,0.10000000000000001,10,converged,"), std::string::npos)
      << rows;
}

TEST(Cli, GridResumeAfterAnInterruptGivesTheSameFile) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_grid_resume";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string grid =
      "grid --loss huber,pseudohuber --beta 1e-3:1e-1:5 --lambda 1:100:6 --quiet";
  const std::string full = (dir / "full.csv").string(), part = (dir / "part.csv").string();
  ASSERT_EQ(run(grid + " --out " + full).code, 0);
  // Ctrl-C (SIGINT) part way: exit code 130, the rows written are a prefix of the full file.
  const std::string cmd = "timeout --preserve-status -s INT 0.4 " + std::string(JETDDP_CLI) + " " +
                          grid + " --out " + part + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string partial = withoutTimes(part), complete = withoutTimes(full);
  EXPECT_LT(partial.size(), complete.size());
  EXPECT_EQ(complete.rfind(partial, 0), 0u);
  const ProgramRun resumed = run(grid + " --out " + part + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(withoutTimes(part), complete);
  // Resuming a finished file solves nothing and changes nothing.
  ASSERT_EQ(run(grid + " --out " + part + " --resume").code, 0);
  EXPECT_EQ(withoutTimes(part), complete);
  // Interrupting a new grid over an earlier result keeps that result byte for byte; the rows
  // solved go beside it.
  const std::string earlier = withoutTimes(part);
  const int again = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(again));
  EXPECT_EQ(WEXITSTATUS(again), 130);
  EXPECT_EQ(withoutTimes(part), earlier);
  EXPECT_TRUE(std::filesystem::exists(part + ".interrupted"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, GridWarmStartAndBadAxes) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_grid_warm";
  std::filesystem::create_directories(dir);
  const ProgramRun warm =
      run(kGrid + " --warm-start --jobs 2 --out " + (dir / "warm.csv").string());
  ASSERT_EQ(warm.code, 0) << warm.out;
  const ProgramRun cold = run(kGrid + " --out " + (dir / "cold.csv").string());
  ASSERT_EQ(cold.code, 0) << cold.out;
  // A warm-started cell's status is judged like a cold one's: its stationarity measure is
  // relative to the cold start's gradient (warmStartOptions). Each run goes from its largest
  // lambda down, so a converged warm cell is at its cold cost (upwards, 23 of 25 cells of a
  // cart-pole path converged more than 0.5% above: docs/lambda_paths.md).
  std::ifstream warm_rows(dir / "warm.csv"), cold_rows(dir / "cold.csv");
  int rows = 0, warm_converged = 0;
  for (std::string w, c; std::getline(warm_rows, w) && std::getline(cold_rows, c);) {
    if (w[0] == '#' || w.rfind("loss,", 0) == 0) continue;
    std::vector<std::string> wf, cf;
    std::stringstream ws(w), cs(c);
    for (std::string f; std::getline(ws, f, ',');) wf.push_back(f);
    for (std::string f; std::getline(cs, f, ',');) cf.push_back(f);
    ASSERT_EQ(wf.size(), 16u) << w;
    EXPECT_EQ(wf[0] + wf[1] + wf[2], cf[0] + cf[1] + cf[2]);
    ++rows;
    if (wf[3] != "converged") continue;
    ++warm_converged;
    EXPECT_LE(std::stod(wf[5]), 1.005 * std::stod(cf[5])) << w << "\n" << c;
  }
  EXPECT_EQ(rows, 12);
  EXPECT_GE(warm_converged, 6);  // the first lambda of each run is a cold start
  const ProgramRun range = run("grid --lambda 1:10");
  EXPECT_EQ(range.code, 2);
  EXPECT_NE(range.out.find("--lambda: a range is FIRST:LAST:COUNT, got '1:10'"), std::string::npos)
      << range.out;
  const ProgramRun negative = run("grid --beta 0,1");
  EXPECT_EQ(negative.code, 2);
  EXPECT_NE(negative.out.find("--beta: values must be finite and > 0, got '0'"), std::string::npos);
  const ProgramRun jobs = run("grid --jobs 0");
  EXPECT_EQ(jobs.code, 2);
  EXPECT_NE(jobs.out.find("--jobs must be an integer in [1, 256], got '0'"), std::string::npos);
  const std::string other = (dir / "other.csv").string();
  { std::ofstream(other) << "a,b\n1,2\n"; }
  const ProgramRun resume = run("grid --resume --out " + other);
  EXPECT_EQ(resume.code, 2);
  EXPECT_NE(resume.out.find("has no configuration line (not a jetddp grid file"), std::string::npos)
      << resume.out;
}

std::vector<std::vector<std::string>> csvRows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

// jetddp path on the cart-pole, both directions: every lambda converged and within 0.5% of
// its cold solve (jetddp grid) or below it, in fewer iterations overall.
TEST(Cli, PathWritesItsRowsAndBeatsColdSolves) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_cli_path";
  std::filesystem::remove_all(dir);
  const std::string axis = " --loss huber --beta 1e-3 --lambda 0.5:50:5";
  const ProgramRun path = run("path" + axis + " --both-directions --out " + (dir / "p").string());
  ASSERT_EQ(path.code, 0) << path.out;
  EXPECT_NE(path.out.find("5 lambdas, 10 solves"), std::string::npos) << path.out;
  const ProgramRun grid = run("grid" + axis + " --quiet --out " + (dir / "cold.csv").string());
  ASSERT_EQ(grid.code, 0) << grid.out;
  const auto rows = csvRows(dir / "p" / "path.csv");
  const auto cold = csvRows(dir / "cold.csv");
  ASSERT_EQ(rows.size(), 6u);
  ASSERT_EQ(cold.size(), 6u);
  EXPECT_EQ(rows[0][0] + "," + rows[0][1] + "," + rows[0][2] + "," + rows[0][3] + "," + rows[0][6],
            "lambda,start,solves,status,cost");
  int path_iterations = 0, cold_iterations = 0;
  // The path runs from the largest lambda down; the grid's rows go up.
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const auto& c = cold[rows.size() - k];
    ASSERT_EQ(rows[k].size(), 17u);
    EXPECT_EQ(rows[k][14], "0");  // bounds_violation: the box solver keeps the bounds
    EXPECT_EQ(rows[k][15], std::stod(rows[k][12]) <= 0.05 ? "1" : "0");  // task_reached
    EXPECT_TRUE(rows[k][16] == "0" || rows[k][16] == "1");               // repriced
    EXPECT_DOUBLE_EQ(std::stod(rows[k][0]), std::stod(c[2]));
    EXPECT_EQ(rows[k][3], "converged") << rows[k][0];
    EXPECT_EQ(rows[k][2], "2");
    EXPECT_LE(std::stod(rows[k][6]), 1.005 * std::stod(c[5])) << rows[k][0];
    path_iterations += std::stoi(rows[k][5]);
    cold_iterations += std::stoi(c[4]);
  }
  EXPECT_LT(path_iterations, cold_iterations);
  const ProgramRun missing = run("path --loss huber");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("--lambda is required"), std::string::npos) << missing.out;
}

// solve --target-zeros: the smallest lambda with 60% of the controls within beta, reported
// with its search; --max-task-cost the largest lambda within a task cost.
TEST(Cli, TargetZerosAndMaxTaskCostFindTheirLambda) {
  const ProgramRun zeros = run("solve --target-zeros 0.6 --json");
  ASSERT_EQ(zeros.code, 0) << zeros.out;
  EXPECT_GE(jsonNumber(zeros.out, "target_measure"), 0.6);
  EXPECT_GE(jsonNumber(zeros.out, "zero_controls"), 0.6 * 199);
  EXPECT_LE(jsonNumber(zeros.out, "target_solves"), 40);
  EXPECT_NE(zeros.out.find("\"target_met\": true"), std::string::npos) << zeros.out;
  const ProgramRun exact = run("solve --loss l1 --target-zeros 0.6 --exact --json");
  ASSERT_EQ(exact.code, 0) << exact.out;
  EXPECT_GE(jsonNumber(exact.out, "exact_zero_controls"), 0.6 * 199);
  // The exact pattern moves in steps between neighbouring lambdas: the bracket closes on the
  // nearest count above the target. With the support polish every lambda of the search ends
  // on the bang-off-bang optimum's pattern, 153 of 199 exactly zero (0.769), so the search
  // reports it met at the smallest lambda it tries (measured 0.0025).
  EXPECT_LE(jsonNumber(exact.out, "exact_zero_controls"), 153);
  EXPECT_LE(jsonNumber(exact.out, "target_lambda"), 0.0026);
  const ProgramRun task = run("solve --max-task-cost 1e-3 --json");
  ASSERT_EQ(task.code, 0) << task.out;
  EXPECT_LE(jsonNumber(task.out, "task_cost"), 1e-3);
  EXPECT_GT(jsonNumber(task.out, "target_lambda"), 25.0);  // above the default's 3e-4
  // Issue 24: 80% of the cart-pole's controls zero only by giving the swing-up up (lambda
  // 25916: the pole 0.43 from upright). Not met, and said why; --ignore-task gives it anyway.
  const ProgramRun missed = run("solve --target-zeros 0.8 --json");
  EXPECT_EQ(missed.code, 3) << missed.out;
  EXPECT_NE(missed.out.find("\"target_met\": false"), std::string::npos) << missed.out;
  const ProgramRun missed_text = run("solve --target-zeros 0.8");
  EXPECT_NE(missed_text.out.find("misses its task (task not reached: final state error"),
            std::string::npos)
      << missed_text.out;
  const ProgramRun ignored = run("solve --target-zeros 0.8 --ignore-task --json");
  EXPECT_EQ(ignored.code, 0) << ignored.out;
  EXPECT_GT(jsonNumber(ignored.out, "final_state_error"), 0.05);
  // Both bounds: 50% zeros with a task cost of at most 1e-5 (the default's is 2.7e-4).
  const ProgramRun both = run("solve --target-zeros 0.5 --max-task-cost 1e-5 --json");
  EXPECT_EQ(both.code, 0) << both.out;
  EXPECT_LE(jsonNumber(both.out, "task_cost"), 1e-5);
  EXPECT_GE(jsonNumber(both.out, "target_measure"), 0.5);
}

// --select-joints on the Valkyrie reach: fewer moving coordinates than PseudoHuber's 6, the
// selected controls named, the refit converged near the target.
TEST(Cli, SelectJointsUsesFewerJointsOnValkyrie) {
  const ProgramRun r = run("solve --problem valkyrie --loss l1 --select-joints --json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_LE(jsonNumber(r.out, "active_joints"), 5);
  EXPECT_LT(jsonNumber(r.out, "palm_error"), 5e-3);
  EXPECT_NE(r.out.find("\"selected_controls\": [\"qdd_"), std::string::npos) << r.out;
  EXPECT_GE(jsonNumber(r.out, "selection_rounds"), 2);
  const ProgramRun huber = run("solve --problem valkyrie --loss huber --select-joints");
  EXPECT_EQ(huber.code, 2);
  EXPECT_NE(huber.out.find("--select-joints needs --loss l1"), std::string::npos) << huber.out;
}

// --groups: the double integrator's two accelerations as one group, kept exact: whole knots
// switch off (both controls exactly 0), at a lower cost than the Taylor model's.
TEST(Cli, GroupLassoSwitchesGroupsOffAsUnits) {
  const std::string base =
      "solve --problem double-integrator --loss l2 --lambda 0.05 --groups a0+a1 --group-lambda 0.5 "
      "--json";
  const ProgramRun exact = run(base);
  ASSERT_EQ(exact.code, 0) << exact.out;
  const double zeros = jsonNumber(exact.out, "exact_zero_controls");
  EXPECT_GE(zeros, 100);
  EXPECT_EQ(static_cast<int>(zeros) % 2, 0);  // whole groups
  const ProgramRun taylor = run(base + " --loss-model taylor");
  ASSERT_EQ(taylor.code, 0) << taylor.out;
  EXPECT_EQ(jsonNumber(taylor.out, "exact_zero_controls"), 0);
  EXPECT_LT(jsonNumber(exact.out, "cost"), jsonNumber(taylor.out, "cost"));
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Cli, FailedRunsLeaveEarlierResultsUntouched) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_cli_untouched";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string grid = (dir / "g.csv").string();
  ASSERT_EQ(run(kGrid + " --out " + grid).code, 0);
  const std::string before = fileBytes(grid);
  // Errors found only when the problem is built: a missing URDF, a bad horizon.
  for (const char* bad :
       {"grid --problem valkyrie --urdf /no/such.urdf --lambda 1 --out ", "grid --T -5 --out ",
        "grid --problem satellite --reference /x.csv --out "}) {
    const ProgramRun r = run(std::string(bad) + grid);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_EQ(fileBytes(grid), before) << bad;
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string(), "g.csv") << "left behind: " << entry.path();
  // solve --out and compare --out: the earlier files stay when a run fails.
  const std::string out = (dir / "run").string();
  ASSERT_EQ(run("solve --T 30 --out " + out).code % 3, 0);
  const std::string summary = fileBytes(out + "/summary.json");
  EXPECT_EQ(run("solve --problem satellite --urdf /no/such.urdf --out " + out).code, 2);
  EXPECT_EQ(fileBytes(out + "/summary.json"), summary);
  std::filesystem::remove_all(dir);
}

namespace {

TEST(Cli, InitialGuessesMakeFddpAndIlqrDiffer) {
  // From an interpolated state guess BoxFDDP keeps the states and closes the gaps; BoxDDP
  // (single shooting) rolls out the guess's controls, so it solves the same as from a rollout.
  const ProgramRun fddp = run("solve --solver boxfddp --init interpolate --json");
  const ProgramRun ddp = run("solve --solver boxddp --init interpolate --json");
  const ProgramRun ddp_rollout = run("solve --solver boxddp --json");
  ASSERT_EQ(fddp.code, 0) << fddp.out;
  ASSERT_EQ(ddp.code, 0) << ddp.out;
  EXPECT_NE(fddp.out.find("\"init\": \"interpolate\""), std::string::npos);
  EXPECT_NE(jsonNumber(fddp.out, "iterations"), jsonNumber(ddp.out, "iterations"));
  EXPECT_EQ(jsonNumber(ddp.out, "iterations"), jsonNumber(ddp_rollout.out, "iterations"));
  EXPECT_EQ(jsonNumber(ddp.out, "cost"), jsonNumber(ddp_rollout.out, "cost"));
  EXPECT_LT(jsonNumber(fddp.out, "final_state_error"), 1e-2);

  // compare: FDDP and iLQR are one computation from a feasible start, not from this one.
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_cli_init";
  std::filesystem::remove_all(dir);
  // Both converge from the interpolated states (after the smoothing continuation), by
  // different paths.
  const ProgramRun compare =
      run("compare --solvers fddp,ilqr --init interpolate --json --out " + dir.string());
  EXPECT_EQ(compare.code, 0) << compare.out;
  const auto second = compare.out.find("\"solver\": \"ilqr\"");
  ASSERT_NE(second, std::string::npos) << compare.out;
  EXPECT_NE(jsonNumber(compare.out.substr(0, second), "iterations"),
            jsonNumber(compare.out.substr(second), "iterations"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, InitFromAnEarlierRunStartsAtItsSolution) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_cli_init_file";
  std::filesystem::remove_all(dir);
  const ProgramRun first = run("solve --out " + dir.string() + " --json");
  ASSERT_EQ(first.code, 0) << first.out;
  const std::string file = (dir / "trajectory.csv").string();
  const ProgramRun again = run("solve --init " + file + " --json");
  // At a solution already the gradient cannot fall 20-fold below its start: stalled (exit 3,
  // README), unless the steps still find that much.
  ASSERT_TRUE(again.code == 0 || again.code == 3) << again.out;
  EXPECT_LT(jsonNumber(again.out, "iterations"), 0.2 * jsonNumber(first.out, "iterations"));
  EXPECT_LE(jsonNumber(again.out, "cost"), jsonNumber(first.out, "cost") * (1 + 1e-9));
  // A trajectory of another problem is refused, naming the file and the columns.
  const ProgramRun other = run("solve --problem pendulum --init " + file);
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.out.find("do not match this problem's t,theta,thetadot,torque"),
            std::string::npos)
      << other.out;
  EXPECT_EQ(run("solve --init /no/such/file.csv").code, 2);
  std::filesystem::remove_all(dir);
}

TEST(Cli, MpcSwingsUpAndBalancesWithModelErrorAndNoise) {
  const auto dir = std::filesystem::temp_directory_path() / "jetddp_cli_mpc";
  std::filesystem::remove_all(dir);
  const ProgramRun r = run(
      "mpc --problem cartpole --mass-error 0.1 --noise 0.5 --seed 7 --json --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_LT(jsonNumber(r.out, "final_error"), 0.1);
  EXPECT_EQ(jsonNumber(r.out, "cycles"), 400);
  EXPECT_EQ(jsonNumber(r.out, "bounds_violation"), 0.0);
  // Speed is bench_mpc's to measure (the sanitized build runs 7x slower); here only that the
  // factor is reported.
  EXPECT_GT(jsonNumber(r.out, "realtime_factor"), 0.0);
  std::ifstream csv(dir / "closed_loop.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,p,theta,pdot,thetadot,force,iterations,solve_time_s,status");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 401);
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  // The bounds (drawn by jetddp view) and the scene go with the closed loop's folder.
  EXPECT_NE(r.out.find("\"umin\": [-30]"), std::string::npos);
  EXPECT_NE(r.out.find("\"umax\": [30]"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "scene.json"));
  std::filesystem::remove_all(dir);
  // A push the controller cannot absorb within the horizon: an honest miss (exit 3).
  const ProgramRun pushed =
      run("mpc --problem pendulum --duration 2 --push 500 --push-time 1.9 --json");
  EXPECT_EQ(pushed.code, 3) << pushed.out;
  EXPECT_NE(pushed.out.find("\"goal_reached\": false"), std::string::npos);
}

TEST(Cli, MpcTracksTheSatelliteReference) {
  const ProgramRun r =
      run("mpc --problem satellite --duration 20 --mass-error 0.1 --noise 1 --json");
  EXPECT_TRUE(r.code == 0 || r.code == 3) << r.out;
  EXPECT_EQ(jsonNumber(r.out, "cycles"), 200);
  EXPECT_LT(jsonNumber(r.out, "final_error"), 0.1);
  EXPECT_GT(jsonNumber(r.out, "zero_controls"), 0.5 * jsonNumber(r.out, "num_controls"));
  // Speed is bench_mpc's to measure (the sanitized build runs 7x slower); here only that the
  // factor is reported.
  EXPECT_GT(jsonNumber(r.out, "realtime_factor"), 0.0);
}

// Inputs that once crashed the program, looped or gave a false "converged": now exit 2 with
// one line naming the culprit.
TEST(Cli, InputsThatMustNotCrashOrPretend) {
  const std::pair<const char*, const char*> cases[] = {
      {"solve --gradient-tol inf", "--gradient-tol must be finite and >= 0, got 'inf'"},
      {"solve --cost-tol inf", "--cost-tol must be finite and >= 0, got 'inf'"},
      {"solve --reg-init 1e300", "--reg-init must be in [0, 1e+09], got '1e300'"},
      {"solve --solver nlopt:LD_AUGLAG", "needs a subsidiary optimiser"},
      {"solve --solver nlopt:GD_MLSL_LDS", "needs a subsidiary optimiser"},
      {"compare --solvers boxfddp,nlopt:LD_AUGLAG_EQ", "needs a subsidiary optimiser"},
      {"grid --solver nlopt:GD_STOGO", "not in this NLopt build"},
      {"solve --solver lbfgs --lbfgs-memory 1000000000",
       "--lbfgs-memory must be an integer in [1, 1000], got '1000000000'"},
      {"solve --solver nlopt:LN_COBYLA", "derivative-free"},
  };
  for (const auto& [args, words] : cases) {
    const ProgramRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(words), std::string::npos) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
  }
  // The supported ones still solve.
  EXPECT_EQ(run("solve --solver nlopt:LD_MMA --loss l2 --T 40 --max-iter 50").code % 3, 0);
}

TEST(Cli, MpcBadUsage) {
  for (const char* args : {"mpc --problem quadrotor", "mpc --T 50", "mpc --init hold",
                           "mpc --horizon 1", "mpc --duration 0", "mpc --iterations 0",
                           "mpc --mass-error -1", "mpc --noise -0.1", "mpc --solver lbfgs",
                           "mpc --push 1,2", "mpc --regularization sometimes", "mpc --seed -3"}) {
    const ProgramRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
  }
  EXPECT_EQ(run("mpc --help").code, 0);
}

std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Cli, ViewWritesTheSamePageForTheSameRunFolder) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "jetddp_cli_view";
  fs::remove_all(dir);
  ASSERT_EQ(run("solve --max-iter 30 --out " + (dir / "run").string()).code, 3);
  ASSERT_TRUE(fs::is_regular_file(dir / "run" / "scene.json"));
  const ProgramRun first = run("view " + (dir / "run").string());
  ASSERT_EQ(first.code, 0) << first.out;
  EXPECT_NE(first.out.find("wrote " + (dir / "run" / "view.html").string()), std::string::npos);
  const std::string page = fileBytes(dir / "run" / "view.html");
  EXPECT_NE(page.find("var THREE="), std::string::npos);
  EXPECT_NE(page.find("\"title\": \"cart-pole\""), std::string::npos);
  // Same input, same bytes; -o anywhere, flags in any order.
  ASSERT_EQ(
      run("view --quiet -o " + (dir / "again.html").string() + " " + (dir / "run").string()).code,
      0);
  EXPECT_EQ(fileBytes(dir / "again.html"), page);
  fs::remove_all(dir);
}

TEST(Cli, PathCellsMatchPathCsvAndEachOnePlays) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "jetddp_cli_path_cells";
  fs::remove_all(dir);
  ASSERT_EQ(run("path --quiet --lambda 1:100:11 --max-iter 40 --out " + dir.string()).code, 0);
  EXPECT_TRUE(fs::is_regular_file(dir / "cells" / "00" / "summary.json"));
  EXPECT_TRUE(fs::is_regular_file(dir / "cells" / "10" / "scene.json"));
  // A shorter path replaces the cells: none of the longer one is left to disagree with path.csv.
  ASSERT_EQ(run("path --quiet --lambda 1,10 --max-iter 40 --out " + dir.string()).code, 0);
  std::vector<std::string> cells;
  for (const auto& e : fs::directory_iterator(dir / "cells")) cells.push_back(e.path().filename());
  std::sort(cells.begin(), cells.end());
  EXPECT_EQ(cells, (std::vector<std::string>{"0", "1"}));
  const ProgramRun no_cell = run("view " + dir.string());
  EXPECT_EQ(no_cell.code, 2);
  EXPECT_NE(no_cell.out.find("choose a cell with --cell 0..1"), std::string::npos) << no_cell.out;
  EXPECT_EQ(run("view --quiet " + dir.string() + " --cell 1").code, 0);
  EXPECT_TRUE(fs::is_regular_file(dir / "cells" / "1" / "view.html"));
  fs::remove_all(dir);
}

}  // namespace
