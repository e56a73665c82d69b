// libFuzzer target: the SRDF group reader on arbitrary text, for a group the corpus uses and
// for one named by the input's first line. Bad input must give InvalidInput, nothing worse.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "models/srdf_group.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  for (const std::string& group : {std::string("whole_body"), xml.substr(0, xml.find('\n'))}) {
    try {
      jetddp::parseSrdfGroup(xml, "fuzz.srdf", group);
    } catch (const jetddp::InvalidInput&) {
    }
  }
  return 0;
}
