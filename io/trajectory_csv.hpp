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
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/trajectory.hpp"

namespace jetddp {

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

}  // namespace jetddp
