// trajectory.csv: one row per knot, t then the state, then the control applied from it.
//
//   t,<state names>,<control names>          e.g. t,p,theta,pdot,thetadot,force
//   0,0,0,0,0,30
//   ...
//   1.99,...,nan                              the last knot has no control: nan
// Names come from the model (core/model_names.hpp). Values are written with 17 significant
// digits (round-trip exact); `nan` reads as NaN in numpy (genfromtxt, loadtxt) and pandas.
//
//   std::string csv = jetddp::trajectoryCsv(traj, dt, stateNamesOf(m), controlNamesOf(m));
//   auto guess = jetddp::readTrajectoryCsv<NX, NU>(path, knots, stateNamesOf(m),
//   controlNamesOf(m));
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/trajectory.hpp"
#include "io/csv_table.hpp"

namespace jetddp {

// trajectory.csv of traj: t, the states and the controls by name, one row per knot.
template <int NX, int NU>
std::string trajectoryCsv(const Trajectory<NX, NU>& traj, double dt,
                          const std::vector<std::string>& state_names,
                          const std::vector<std::string>& control_names) {
  require(static_cast<int>(state_names.size()) == NX, "trajectoryCsv: ", state_names.size(),
          " state names, expected ", NX);
  require(static_cast<int>(control_names.size()) == NU, "trajectoryCsv: ", control_names.size(),
          " control names, expected ", NU);
  std::string out = "t";
  for (const auto& name : state_names) out += "," + name;
  for (const auto& name : control_names) out += "," + name;
  out += "\n";
  char buf[32];
  for (int t = 0; t < traj.knots(); ++t) {
    std::snprintf(buf, sizeof buf, "%.9g", t * dt);
    out += buf;
    for (int i = 0; i < NX; ++i) {
      std::snprintf(buf, sizeof buf, ",%.17g", traj.X[t][i]);
      out += buf;
    }
    for (int i = 0; i < NU; ++i) {
      if (t + 1 < traj.knots()) {
        std::snprintf(buf, sizeof buf, ",%.17g", traj.U[t][i]);
        out += buf;
      } else {
        out += ",nan";
      }
    }
    out += "\n";
  }
  return out;
}

// The trajectory of a trajectory.csv written for this model: the header must be t and the
// given state and control names, one row per knot (`knots` of them), every value finite but
// the last knot's controls. InvalidInput naming the file and the mismatch otherwise.
template <int NX, int NU>
Trajectory<NX, NU> trajectoryFromCsvTable(const CsvTable& table, int knots,
                                          const std::vector<std::string>& state_names,
                                          const std::vector<std::string>& control_names) {
  const std::string& path = table.source;
  std::vector<std::string> expected = {"t"};
  expected.insert(expected.end(), state_names.begin(), state_names.end());
  expected.insert(expected.end(), control_names.begin(), control_names.end());
  if (table.header != expected) {
    std::string want, got;
    for (const auto& n : expected) want += (want.empty() ? "" : ",") + n;
    for (const auto& n : table.header) got += (got.empty() ? "" : ",") + n;
    throw InvalidInput(concat(path, ": columns ", got, " do not match this problem's ", want));
  }
  require(static_cast<int>(table.rows.size()) == knots, path, ": ", table.rows.size(),
          " knots, expected ", knots);
  Trajectory<NX, NU> traj(knots);
  for (int t = 0; t < knots; ++t) {
    const std::vector<double>& row = table.rows[static_cast<std::size_t>(t)];
    const int line = table.lines[static_cast<std::size_t>(t)];
    for (int i = 0; i < NX; ++i) {
      require(std::isfinite(row[1 + i]), path, " line ", line, ": state ", state_names[i],
              " is not finite");
      traj.X[t][i] = row[1 + i];
    }
    if (t + 1 == knots) break;
    for (int i = 0; i < NU; ++i) {
      require(std::isfinite(row[1 + NX + i]), path, " line ", line, ": control ", control_names[i],
              " is not finite");
      traj.U[t][i] = row[1 + NX + i];
    }
  }
  return traj;
}

// A trajectory.csv read back (file header); InvalidInput naming the file, line or column.
template <int NX, int NU>
Trajectory<NX, NU> readTrajectoryCsv(const std::string& path, int knots,
                                     const std::vector<std::string>& state_names,
                                     const std::vector<std::string>& control_names) {
  return trajectoryFromCsvTable<NX, NU>(readCsvTable(path), knots, state_names, control_names);
}

}  // namespace jetddp
