// The grid file's configuration line and --resume's reading of it: another configuration, a
// malformed row or a repeated cell is refused naming the line; a row cut short is dropped.
#include "app/grid_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/arg_parser.hpp"
#include "core/error.hpp"

namespace jetddp {
namespace {

GridConfiguration configuration(const std::string& solver = "boxfddp") {
  GridConfiguration c;
  c.add("problem", "cartpole");
  c.add("solver", solver);
  c.add("urdf", "/odd;path%/with\nline");
  return c;
}

const std::string kRow =
    "huber,0.001,25,converged,412,0.33,0.001,0.329,150,160,1e-05,0.02,1,30,0,1";

std::string written(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("jetddp_gridfile_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

std::string file(const std::string& rows, const GridConfiguration& c = configuration()) {
  return c.line() + "\n" + kGridHeader + "\n" + rows;
}

std::string errorOf(const std::string& path) {
  try {
    readGridForResume(path, configuration());
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(GridFile, ConfigurationLineRoundTripsAnyValue) {
  const GridConfiguration c = configuration();
  EXPECT_EQ(c.line().find('\n'), std::string::npos);
  const GridConfiguration back = GridConfiguration::parse(c.line());
  EXPECT_EQ(back.fields(), c.fields());
  EXPECT_EQ(back.differences(c), "");
  EXPECT_EQ(configuration("fddp").differences(c), "solver: file fddp, this run boxfddp");
  // Only names we write parse (a fuzzed line once round-tripped to another configuration).
  EXPECT_THROW(GridConfiguration::parse("# jetddp grid configuration:   so43=1"), InvalidInput);
  EXPECT_THROW(GridConfiguration::parse("# jetddp grid configuration: a b=1"), InvalidInput);
  EXPECT_THROW(GridConfiguration::parse("# jetddp grid configuration: a=%4"), InvalidInput);
}

TEST(GridFile, ResumeReadsRowsAndKeys) {
  const ResumedGrid g = readGridForResume(written("ok.csv", file(kRow + "\n")), configuration());
  EXPECT_EQ(g.rows, kRow + "\n");
  EXPECT_EQ(g.keys.count(gridCellKey(LossKind::Huber, 1e-3, 25)), 1u);
  EXPECT_EQ(g.note, "");
  EXPECT_TRUE(readGridForResume("/no/such/grid.csv", configuration()).keys.empty());
  // CRLF line ends (a file that went through another editor) read the same.
  std::string crlf;
  for (char ch : file(kRow + "\n")) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  EXPECT_EQ(readGridForResume(written("crlf.csv", crlf), configuration()).rows, kRow + "\n");
}

TEST(GridFile, ResumeDropsARowCutShort) {
  const std::string path = written("cut.csv", file(kRow + "\n" + kRow.substr(0, 20)));
  const ResumedGrid g = readGridForResume(path, configuration());
  EXPECT_EQ(g.rows, kRow + "\n");
  EXPECT_EQ(g.note, "--resume: " + path +
                        " line 4 was cut short (no line end); its cell is "
                        "solved again");
  // Even a cut row that parses may have lost digits of its last number: dropped as well.
  const std::string parses = written("cut2.csv", file(kRow.substr(0, kRow.size() - 1)));
  EXPECT_EQ(readGridForResume(parses, configuration()).rows, "");
}

TEST(GridFile, ResumeRefusesOtherConfigurationsAndMalformedRows) {
  const std::string other = written("other.csv", file(kRow + "\n", configuration("fddp")));
  EXPECT_NE(errorOf(other).find("was made with another configuration (solver: file fddp, this "
                                "run boxfddp)"),
            std::string::npos)
      << errorOf(other);
  const std::string old = written("old.csv", std::string(kGridHeader) + "\n" + kRow + "\n");
  EXPECT_NE(errorOf(old).find("has no configuration line"), std::string::npos);
  const std::string header = written("header.csv", configuration().line() + "\na,b\n");
  EXPECT_NE(errorOf(header).find(header + " line 2: expected the grid header"), std::string::npos);
  const struct {
    std::string row, message;
  } bad[] = {
      {"huber,0.001,25", "line 3: expected 16 fields, got 3"},
      {"hubert" + kRow.substr(5), "line 3: 'hubert' is not a loss"},
      {"huber,x" + kRow.substr(11), "line 3: field 2 'x' is not a number"},
      {"huber,0.001,25,fine" + kRow.substr(24), "line 3: 'fine' is not a solver status"},
      {"huber,0.001,25,converged,-4" + kRow.substr(28), "line 3: field 5 '-4' is not a count"},
      {kRow.substr(0, kRow.size() - 8) + "2,30,0,1", "line 3: converged must be 0 or 1, got '2'"},
      {kRow.substr(0, kRow.size() - 3) + "x,1", "line 3: field 15 'x' is not a number"},
      {kRow.substr(0, kRow.size() - 1) + "yes",
       "line 3: task_reached must be 0, 1 or empty, got 'yes'"},
      {"", "line 3: an empty line"},
  };
  for (const auto& b : bad) {
    const std::string path = written("bad.csv", file(b.row + "\n" + kRow + "\n"));
    EXPECT_EQ(errorOf(path), "--resume: " + path + " " + b.message) << b.row;
  }
  // A problem that judges no task leaves task_reached empty: a well-formed row.
  const std::string unjudged = kRow.substr(0, kRow.size() - 1) + "\n";
  EXPECT_EQ(readGridForResume(written("unjudged.csv", file(unjudged)), configuration()).rows,
            unjudged);
  const std::string twice = written("twice.csv", file(kRow + "\n" + kRow + "\n"));
  EXPECT_EQ(errorOf(twice), "--resume: " + twice + " line 4: cell huber,0.001,25 appears twice");
}

}  // namespace
}  // namespace jetddp
