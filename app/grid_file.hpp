// The file `jetddp grid` writes and `--resume` reads back:
//
//   # jetddp grid configuration: version=0.2.0; problem=cartpole; solver=boxfddp; T=200; ...
//   loss,beta,lambda,status,iterations,cost,...,converged,max_abs_control,bounds_violation,task_reached
//   huber,0.001,25,converged,412,0.3281,...,1,30,0,1                           (kGridHeader)
//
// bounds_violation: the largest amount by which a control leaves its box (0 within it);
// task_reached: 1 or 0 by the problem's own task check, empty where the problem judges none.
//
// The configuration line records every setting that changes a cell's result (problem and
// its flags, solver, horizon, bounds, tolerances, curvature, initial guess, warm start, the
// program's version); cells are keyed by (loss, beta, lambda) only, so `--resume` must refuse a
// file made with another configuration, or it would mix results of two problems.
//
// Resuming checks every line: a malformed row (wrong field count, a number that is not one,
// an unknown loss or status, a repeated cell) is refused with the file and line; a last row
// cut short by an interrupted write (no line end) is dropped and its cell solved again.
//
//   GridConfiguration c;  c.add("problem", "cartpole");  c.add("T", "200");
//   ResumedGrid earlier = readGridForResume("grid.csv", c);   // UsageError on a mismatch
//   if (earlier.keys.count(gridCellKey(LossKind::Huber, 1e-3, 25))) ...
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "io/run_summary.hpp"
#include "losses/loss_kind.hpp"

namespace jetddp {

// The grid file's header line (the columns of the file header).
extern const char* const kGridHeader;

// Settings as ordered (name, value) pairs; values may hold any character.
class GridConfiguration {
 public:
  // Records one setting.
  void add(const std::string& name, const std::string& value);
  // The settings in the order added.
  const std::vector<std::pair<std::string, std::string>>& fields() const { return fields_; }
  // "# jetddp grid configuration: name=value; ..." (';', '%' and line ends percent-escaped).
  std::string line() const;
  // The inverse of line(); InvalidInput when `text` is not such a line.
  static GridConfiguration parse(const std::string& text);
  // "solver: file boxfddp, this run fddp; T: file 100, this run 200" ("" when equal).
  std::string differences(const GridConfiguration& run) const;

 private:
  std::vector<std::pair<std::string, std::string>> fields_;
};

// "huber,0.001,25": the cell's key as its row starts (%.17g numbers).
std::string gridCellKey(LossKind loss, double beta, double lambda);
// One row of the file (kGridHeader's columns, numbers to 17 digits, newline-terminated): the
// cell's key and its solve's summary.
std::string gridRow(LossKind loss, double beta, double lambda, const SolveSummary& s);

// What --resume keeps of an earlier grid file.
struct ResumedGrid {
  std::string rows;            // the valid data rows, each ending in '\n'
  std::set<std::string> keys;  // their cells
  std::string note;            // a repair made (a dropped partial row), "" if none
};

// The rows of an earlier grid file made with `configuration`. A missing or empty file gives
// no rows. UsageError naming the file (and line) on another configuration, another header
// or a malformed row.
ResumedGrid readGridForResume(const std::string& path, const GridConfiguration& configuration);
// The same from the file's text; `path` names it in messages.
ResumedGrid parseGridForResume(const std::string& text, const std::string& path,
                               const GridConfiguration& configuration);

}  // namespace jetddp
