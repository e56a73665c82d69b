// The viewer's page: self-contained (three.js and the viewer inlined, no placeholder left, no
// address to fetch), its data decoding back to the run's numbers, text that cannot end its
// <script> elements; run folders read back as written (solve, mpc, path cell), bad ones refused.
#include "view/view_page.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/json_reader.hpp"
#include "io/summarize.hpp"
#include "problems/cart_pole_swingup.hpp"
#include "solvers/ddp_solver.hpp"
#include "view/model_scenes.hpp"
#include "view/scene_reader.hpp"

namespace jetddp {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::vector<unsigned char> fromBase64(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::vector<unsigned char> out;
  unsigned bits = 0;
  int have = 0;
  for (char c : text) {
    const int v = value(c);
    if (v < 0) break;
    bits = bits << 6 | static_cast<unsigned>(v);
    have += 6;
    if (have >= 8) {
      have -= 8;
      out.push_back(static_cast<unsigned char>(bits >> have & 0xff));
    }
  }
  return out;
}

// The page's data element, parsed.
JsonValue dataOf(const std::string& html) {
  const std::string open = "<script id=\"jetddp-data\" type=\"application/json\">";
  const std::size_t from = html.find(open);
  EXPECT_NE(from, std::string::npos);
  const std::size_t to = html.find("</script>", from);
  return parseJson(html.substr(from + open.size(), to - from - open.size()), "data");
}

struct SolvedCartPole {
  CartPoleProblem problem = makeCartPoleSwingUp(CartPoleSwingUpSettings{});
  Trajectory<4, 1> traj{problem.knots};
  SolveSummary summary;
  SolverResult result;
  SolvedCartPole() {
    SolverOptions o = cartPoleSwingUpSolverOptions();
    o.max_iterations = 30;
    DdpSolver<CartPoleModel> solver(problem, o);
    result = solver.solve();
    traj = solver.solution();
    RunLabels labels;
    labels.problem = "cartpole";
    summary = summarize(problem, result, traj, cartPoleGoal(), labels);
  }
};

const SolvedCartPole& solved() {
  static const SolvedCartPole s;
  return s;
}

TEST(ViewPage, IsSelfContainedAndItsDataDecodesToTheRun) {
  const SolvedCartPole& s = solved();
  const Scene scene = cartPoleScene(CartPole{}, 30.0);
  const ViewRun run = viewRunOf(s.summary, s.problem, s.traj, scene);
  const std::string html = viewPageHtml(run);
  for (const char* placeholder : {"JETDDP_TITLE", "JETDDP_DATA", "JETDDP_THREE", "JETDDP_VIEWER"})
    EXPECT_EQ(count(html, placeholder), 0u) << placeholder;
  // Nothing to fetch: no script or link with a source, no module import.
  EXPECT_EQ(count(html, "<script src"), 0u);
  EXPECT_EQ(count(html, "<link"), 0u);
  EXPECT_EQ(count(html, "import("), 0u);
  EXPECT_NE(html.find("var THREE="), std::string::npos);
  EXPECT_EQ(count(html, "</script>"), 3u);  // data, three.js, viewer: nothing closes one early

  const JsonValue data = dataOf(html);
  const JsonValue& r = data.at("run");
  EXPECT_EQ(r.at("knots").number(), s.problem.knots);
  EXPECT_EQ(r.at("nx").number(), 4);
  EXPECT_EQ(r.at("nu").number(), 1);
  const auto x = fromBase64(r.at("X").string());
  const auto u = fromBase64(r.at("U").string());
  const auto t = fromBase64(r.at("t").string());
  ASSERT_EQ(x.size(), static_cast<std::size_t>(s.problem.knots) * 4 * sizeof(float));
  ASSERT_EQ(u.size(), static_cast<std::size_t>(s.problem.knots) * sizeof(float));
  ASSERT_EQ(t.size(), static_cast<std::size_t>(s.problem.knots) * sizeof(double));
  for (int k : {0, 57, s.problem.knots - 1}) {
    float theta;
    std::memcpy(&theta, x.data() + (k * 4 + 1) * sizeof(float), sizeof theta);
    EXPECT_EQ(theta, static_cast<float>(s.traj.X[static_cast<std::size_t>(k)][1])) << k;
    double tk;
    std::memcpy(&tk, t.data() + k * sizeof(double), sizeof tk);
    EXPECT_EQ(tk, k * s.problem.dt);
  }
  float first;
  std::memcpy(&first, u.data(), sizeof first);
  EXPECT_EQ(first, static_cast<float>(s.traj.U[0][0]));
  float last;
  std::memcpy(&last, u.data() + (s.problem.knots - 1) * sizeof(float), sizeof last);
  EXPECT_TRUE(std::isnan(last));  // the last knot has no control
  EXPECT_EQ(sceneJson(sceneFromJson(data.at("scene"), "data")), sceneJson(scene));
  EXPECT_EQ(data.at("summary").at("status").string(), to_string(s.result.status));
}

TEST(ViewPage, TextFromTheRunCannotEndItsScriptElements) {
  const SolvedCartPole& s = solved();
  SolveSummary summary = s.summary;
  summary.problem = "</script><script>alert(1)</script><!--";
  summary.control_names = {"</SCRIPT>"};
  const ViewRun run = viewRunOf(summary, s.problem, s.traj, cartPoleScene(CartPole{}, 30.0));
  const std::string html = viewPageHtml(run);
  EXPECT_EQ(count(html, "</script>"), 3u);
  EXPECT_EQ(count(html, "alert(1)</script>"), 0u);
  EXPECT_EQ(dataOf(html).at("summary").at("problem").string(), summary.problem);
  EXPECT_NE(html.find("<title>jetddp view: &lt;/script&gt;"), std::string::npos);
}

TEST(ViewPage, RunFoldersReadBackAsWritten) {
  const SolvedCartPole& s = solved();
  const fs::path dir = fs::temp_directory_path() / "jetddp_view_page_test";
  fs::remove_all(dir);
  const Scene scene = cartPoleScene(CartPole{}, 30.0);
  writeRunFolder((dir / "solve").string(), s.summary, s.problem, s.traj, s.result.history, scene);
  for (const char* file :
       {"summary.json", "trajectory.csv", "iterations.csv", "scene.json", "view.html"})
    EXPECT_TRUE(fs::is_regular_file(dir / "solve" / file)) << file;
  const ViewRun run = loadRunFolder((dir / "solve").string());
  EXPECT_EQ(run.kind, "solve");
  EXPECT_EQ(run.knots(), s.problem.knots);
  EXPECT_EQ(run.nx, 4);
  EXPECT_EQ(run.scene_json, sceneJson(scene));
  // trajectory.csv holds %.17g: the states come back exactly.
  EXPECT_EQ(run.X[57 * 4 + 1], s.traj.X[57][1]);
  EXPECT_TRUE(std::isnan(run.U.back()));

  // An mpc folder: closed_loop.csv with its words column; a path folder needs its cell.
  fs::create_directories(dir / "mpc");
  fs::copy_file(dir / "solve" / "summary.json", dir / "mpc" / "summary.json");
  std::ofstream(dir / "mpc" / "closed_loop.csv")
      << "t,p,theta,pdot,thetadot,force,iterations,solve_time_s,status\n"
         "0,0,0,0,0,3,3,0.001,max_iterations\n0.01,0,0.1,0,0,nan,0,0,end\n";
  const ViewRun mpc = loadRunFolder((dir / "mpc").string());
  EXPECT_EQ(mpc.kind, "mpc");
  EXPECT_EQ(mpc.knots(), 2);
  EXPECT_EQ(mpc.U[0], 3.0);
  EXPECT_TRUE(mpc.scene_json.empty());  // no scene.json: plots only
  EXPECT_NO_THROW(viewPageHtml(mpc));

  fs::create_directories(dir / "path" / "cells");
  std::ofstream(dir / "path" / "path.csv") << "lambda\n1\n";
  fs::copy(dir / "solve", dir / "path" / "cells" / "0", fs::copy_options::recursive);
  EXPECT_THROW(loadRunFolder((dir / "path").string()), InvalidInput);
  EXPECT_THROW(loadRunFolder((dir / "path").string(), 1), InvalidInput);
  EXPECT_EQ(loadRunFolder((dir / "path").string(), 0).kind, "path-cell");
  fs::remove_all(dir);
}

TEST(ViewPage, SizesAndScenesAreCheckedBeforeThePageIsMade) {
  ViewRun run;
  run.label = "r";
  run.summary_json = "{}";
  run.nx = 2;
  run.nu = 1;
  run.t = {0.0, 0.1};
  run.X = {0, 0, 1, 1};
  run.U = {0.5, NAN};
  EXPECT_NO_THROW(viewPageHtml(run));
  run.X.pop_back();
  EXPECT_THROW(viewPageHtml(run), InvalidInput);
  run.X.push_back(1);
  Scene s;
  s.addFrame("far", -1, SceneJoint::revolute(5, Eigen::Vector3d::UnitY()));
  run.scene_json = sceneJson(s);
  EXPECT_THROW(viewPageHtml(run), InvalidInput);
  run.scene_json = "{broken";
  EXPECT_THROW(viewPageHtml(run), InvalidInput);
}

}  // namespace
}  // namespace jetddp
