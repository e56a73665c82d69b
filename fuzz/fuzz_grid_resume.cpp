// libFuzzer target: `jetddp grid --resume`'s reader of an earlier grid file (configuration line,
// header, rows). The configuration it is checked against is the input's own first line when
// that parses (so the row checks are reached) and a fixed one otherwise. Bad input must give
// UsageError, nothing worse.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/arg_parser.hpp"
#include "app/grid_file.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  jetddp::GridConfiguration configuration;
  configuration.add("problem", "pendulum");
  try {
    const jetddp::GridConfiguration own =
        jetddp::GridConfiguration::parse(text.substr(0, text.find('\n')));
    if (jetddp::GridConfiguration::parse(own.line()).fields() != own.fields()) __builtin_trap();
    configuration = own;
  } catch (const jetddp::InvalidInput&) {
  }
  try {
    jetddp::parseGridForResume(text, "fuzz.csv", configuration);
  } catch (const jetddp::UsageError&) {
  }
  return 0;
}
