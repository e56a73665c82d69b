// Reading a scene description back from its JSON (a run folder's scene.json, as sceneJson
// writes it; view/scene.hpp), so that `jetddp view` checks a scene before it draws it.
//
// Every field sceneJson writes is read; absent optional fields keep Scene's defaults. Errors
// are InvalidInput naming the source and the field: "r/scene.json: frames[2].joint.type:
// unknown joint type 'ball' (expected fixed, revolute, prismatic, planar, floating_rpy or
// floating_quaternion)".
//
//   jetddp::Scene s = jetddp::sceneFromJson(jetddp::readJsonFile("r/scene.json"), "r/scene.json");
//   s.validate(nx, nu);
#pragma once

#include <string>

#include "io/json_reader.hpp"
#include "view/scene.hpp"

namespace jetddp {

// The scene of a scene.json value; InvalidInput naming source and the field at fault.
Scene sceneFromJson(const JsonValue& json, const std::string& source);

}  // namespace jetddp
