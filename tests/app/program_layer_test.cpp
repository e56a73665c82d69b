// The program layer's typed parts: solver and initial-guess choices parsed once, the command
// table behind main's dispatch and help, rows written in order whatever order they come in.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/command_table.hpp"
#include "app/init_choice.hpp"
#include "app/ordered_rows.hpp"
#include "app/solver_choice.hpp"
#include "core/error.hpp"

namespace jetddp {
namespace {

TEST(SolverChoice, ParsesTheDdpFamilyAndNloptOnce) {
  const SolverChoice fddp = SolverChoice::parse("fddp");
  EXPECT_FALSE(fddp.isNlopt());
  EXPECT_EQ(fddp.kind, SolverKind::Fddp);
  EXPECT_EQ(fddp.name, "fddp");
  const SolverChoice lbfgs = SolverChoice::parse("lbfgs");
  EXPECT_TRUE(lbfgs.isNlopt());
  EXPECT_EQ(lbfgs.nlopt_algorithm, "LD_LBFGS");
  EXPECT_EQ(lbfgs.name, "lbfgs");
  EXPECT_EQ(SolverChoice::parse("nlopt:LD_MMA").nlopt_algorithm, "LD_MMA");
  EXPECT_EQ(SolverChoice::of(SolverKind::BoxDdp).name, "boxddp");
  EXPECT_THROW(SolverChoice::parse("newton"), UsageError);
  EXPECT_THROW(SolverChoice::parse("nlopt:LN_COBYLA"), UsageError);  // no gradient
}

TEST(InitChoice, NamesItsKindAndRefusesAMissingFile) {
  EXPECT_EQ(InitChoice::parse("rollout").kind, InitChoice::Rollout);
  EXPECT_FALSE(InitChoice::parse("rollout").keepsStates());
  EXPECT_EQ(InitChoice::parse("hold").name(), "hold");
  EXPECT_TRUE(InitChoice::parse("interpolate").keepsStates());
  const auto path = std::filesystem::temp_directory_path() / "jetddp_init_choice.csv";
  std::ofstream(path) << "t\n";
  const InitChoice file = InitChoice::parse(path.string());
  EXPECT_EQ(file.kind, InitChoice::File);
  EXPECT_EQ(file.name(), path.string());
  std::filesystem::remove(path);
  EXPECT_THROW(InitChoice::parse(path.string()), UsageError);
}

TEST(CommandTable, EveryCommandIsFoundAndListedInTheHelp) {
  const std::string help = programUsage();
  for (const char* name : {"solve", "compare", "grid", "path", "mpc", "view", "data"}) {
    const CommandEntry* c = findCommand(name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_NE(help.find(std::string("  ") + name + " "), std::string::npos) << name;
  }
  EXPECT_EQ(findCommand("solv"), nullptr);
  EXPECT_EQ(commandTable().size(), 7u);
}

TEST(OrderedRows, WritesThePrefixInOrderWhateverOrderRowsArrive) {
  OrderedRows rows(4);
  std::ostringstream out;
  const auto all = [](std::size_t) { return true; };
  rows.deliver(2, "c\n");
  EXPECT_EQ(rows.writeReady(out, all), 0);  // row 0 is missing
  rows.deliver(0, "a\n");
  EXPECT_EQ(rows.writeReady(out, all), 1);
  EXPECT_EQ(out.str(), "a\n");
  rows.deliver(1, "b\n");
  rows.deliver(3, "");  // a skipped cell: passed over, not counted
  EXPECT_EQ(rows.writeReady(out, [](std::size_t i) { return i != 3; }), 2);
  EXPECT_EQ(out.str(), "a\nb\nc\n");
  EXPECT_TRUE(rows.complete());
}

TEST(OrderedRows, ThreadsDeliveringInAnyOrderGiveTheSameFile) {
  constexpr std::size_t kRows = 200;
  OrderedRows rows(kRows);
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([&rows, w] {
      for (std::size_t i = kRows - 1 - static_cast<std::size_t>(w); i < kRows; i -= 4)
        rows.deliver(i, std::to_string(i) + "\n");
    });
  std::ostringstream out;
  int written = 0;
  while (!rows.complete())
    written += rows.waitAndWrite(
        out, [](std::size_t) { return true; }, std::chrono::milliseconds(5));
  for (auto& t : workers) t.join();
  EXPECT_EQ(written, static_cast<int>(kRows));
  std::string expected;
  for (std::size_t i = 0; i < kRows; ++i) expected += std::to_string(i) + "\n";
  EXPECT_EQ(out.str(), expected);
}

}  // namespace
}  // namespace jetddp
