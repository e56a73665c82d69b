// libFuzzer target: the JSON reader and the scene reader on top of it (a run folder's
// summary.json and scene.json, read by `jetddp view`), then the scene's checks for a 13-state,
// 18-control model. Bad input must give InvalidInput, nothing worse (deep nesting included).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/json_reader.hpp"
#include "view/scene_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  jetddp::JsonValue value;
  try {
    value = jetddp::parseJson(text, "fuzz.json");
  } catch (const jetddp::InvalidInput&) {
    return 0;
  }
  try {
    const jetddp::Scene scene = jetddp::sceneFromJson(value, "fuzz.json");
    scene.validate(13, 18);
    jetddp::sceneJson(scene);
  } catch (const jetddp::InvalidInput&) {
  }
  return 0;
}
