// libFuzzer target: the URDF loaders (kinematic tree, with and without a floating base, and the
// satellite) on arbitrary text. Bad input must give InvalidInput, never a crash, a hang or
// undefined behaviour (built with AddressSanitizer and UBSan; fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "models/kinematic_tree_urdf.hpp"
#include "models/satellite_urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    jetddp::parseKinematicTree(xml, "fuzz.urdf");
  } catch (const jetddp::InvalidInput&) {
  }
  try {
    jetddp::KinematicTreeOptions floating;
    floating.floating_base_link = "base_link";
    jetddp::parseKinematicTree(xml, "fuzz.urdf", floating);
  } catch (const jetddp::InvalidInput&) {
  }
  try {
    jetddp::parseSatelliteUrdf(xml, "fuzz.urdf");
  } catch (const jetddp::InvalidInput&) {
  }
  return 0;
}
