// A numeric CSV file with one header row: what trajectory.csv and the tracking references are.
//
//   # comment lines (before the header) are skipped; CRLF line ends are accepted
//   t,p,theta,...          header: the column names
//   0,0.1,nan,...          rows of numbers ("nan" allowed), as many as the header has columns
// Errors (InvalidInput) name the file and the line: "x.csv line 7: expected 6 columns, got 5",
// "x.csv line 3: 'abc' is not a number", "x.csv: no such file", "x.csv: no header",
// "x.csv line 1: expected a header naming the columns, got a row of numbers".
//
//   jetddp::CsvTable table = jetddp::readCsvTable("run/trajectory.csv");
//   double theta0 = table.rows[0][table.column("theta")];
#pragma once

#include <string>
#include <vector>

namespace jetddp {

// A numeric CSV table read by readCsvTable (file header).
struct CsvTable {
  std::string source;                     // the file's path, for messages
  std::vector<std::string> header;        // the column names
  std::vector<std::vector<double>> rows;  // one vector of numbers per row
  std::vector<int> lines;                 // file line of each row, for messages

  // Index of a named column; InvalidInput naming the file when absent.
  int column(const std::string& name) const;
};

// `text_columns`: columns whose cells are words, not numbers (closed_loop.csv's status); their
// cells read as NaN.
CsvTable readCsvTable(const std::string& path, const std::vector<std::string>& text_columns = {});
// The same from the file's text; `path` names it in messages.
CsvTable parseCsvTable(const std::string& text, const std::string& path,
                       const std::vector<std::string>& text_columns = {});

}  // namespace jetddp
