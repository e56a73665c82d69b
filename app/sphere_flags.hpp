// Spheres from the command line: --keep-out / --obstacle X,Y,Z,R, repeatable, each four numbers
// (centre in m, radius in m > 0), as keep-out constraints on a position stored in the state
// (constraints/keep_out_sphere_constraint.hpp).
//
//   for (const auto& c : keepOutSpheresFrom<Space, 6>(args, "--keep-out", 0, "keep_out"))
//     problem.constraints.push_back(c);
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "app/arg_parser.hpp"
#include "constraints/keep_out_sphere_constraint.hpp"
#include "core/error.hpp"

namespace jetddp {

// One keep-out constraint per sphere given with `flag` (none when it is not given), named
// `name`, `name`_2, ...; UsageError naming the flag for a count that is not a multiple of 4 or a
// radius that is not > 0.
template <class Space, int NU>
std::vector<std::shared_ptr<const ConstraintTerm<Space::NX, Space::NDX, NU>>> keepOutSpheresFrom(
    const ArgParser& args, const std::string& flag, int position, const std::string& name) {
  std::vector<std::shared_ptr<const ConstraintTerm<Space::NX, Space::NDX, NU>>> out;
  if (!args.has(flag)) return out;
  const std::vector<double> v = args.numbers(flag, {});
  if (v.empty() || v.size() % 4 != 0)
    throw UsageError(concat(flag, " needs 4 numbers per sphere (X,Y,Z,R in m), got ", v.size()));
  for (std::size_t k = 0; k < v.size(); k += 4) {
    if (!(v[k + 3] > 0.0))
      throw UsageError(
          concat(flag, ": the radius of sphere ", k / 4 + 1, " must be > 0, got ", v[k + 3]));
    const std::string label = k == 0 ? name : name + "_" + std::to_string(k / 4 + 1);
    out.push_back(keepOutSphere<Space, NU>(position, Eigen::Vector3d(v[k], v[k + 1], v[k + 2]),
                                           v[k + 3], label));
  }
  return out;
}

}  // namespace jetddp
