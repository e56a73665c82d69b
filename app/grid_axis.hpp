// One axis of a parameter grid, from the command line:
//   "1e-3,1e-2,0.1"   a list
//   "1e-3:1e2:12"     a log range: 12 values from 1e-3 to 1e2, equally spaced in log10
// Values must be finite and > 0 (beta and lambda are), counts >= 1 (1 gives the start).
//
//   std::vector<double> lambdas = jetddp::parseGridAxis("1e-3:1e2:6", "--lambda");
#pragma once

#include <string>
#include <vector>

namespace jetddp {

// UsageError naming `flag` on a malformed axis.
std::vector<double> parseGridAxis(const std::string& text, const std::string& flag);

}  // namespace jetddp
