// Reading a thruster satellite from URDF (urdfdom).
//
// The base link's <inertial> gives mass and inertia; each thruster is the child link of a
// fixed joint "base_to_thruster_<name>" whose origin (xyz, rpy) places its frame in the base
// frame; it pushes along that frame's -z axis. `thrusters` chooses which frames and in what
// order (default: satelliteThrusterOrder(), the paper's). Errors (InvalidInput) name the file
// and the culprit: a missing file, malformed XML, a missing thruster joint, a joint that is not
// fixed, a zero or negative mass, a non-positive-definite inertia.
//
//   jetddp::SatelliteModel sat =
//   jetddp::loadSatelliteUrdf(jetddp::findDataFile("satellite/satellite.urdf"));
#pragma once

#include <string>
#include <vector>

#include "models/satellite.hpp"

namespace jetddp {

// The satellite of the URDF at `path`: mass, inertia and the named thrusters in that order.
SatelliteModel loadSatelliteUrdf(
    const std::string& path, const std::vector<std::string>& thrusters = satelliteThrusterOrder());

// The same from a URDF text (`source` names it in messages).
SatelliteModel parseSatelliteUrdf(
    const std::string& xml, const std::string& source,
    const std::vector<std::string>& thrusters = satelliteThrusterOrder());

}  // namespace jetddp
