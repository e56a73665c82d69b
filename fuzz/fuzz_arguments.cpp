// libFuzzer target: the argument parser and the value parsers behind the flags. The input is
// split at '\n' into argv; every declared flag is then read as a number, an integer, a list, a
// grid axis and each enumerated name (loss, solver, NLopt algorithm, integrator, curvature).
// Bad input must give UsageError or InvalidInput, never a crash or undefined behaviour (an
// out-of-range double cast to int is one).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/arg_parser.hpp"
#include "app/grid_axis.hpp"
#include "core/error.hpp"
#include "losses/elementwise_loss.hpp"
#include "models/integrators.hpp"
#include "solvers/nlopt_options.hpp"
#include "solvers/solver_kind.hpp"

namespace {

template <class F>
void expectingErrors(F&& f) {
  try {
    f();
  } catch (const jetddp::UsageError&) {
  } catch (const jetddp::InvalidInput&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> words = {"jetddp"};
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    words.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  std::vector<const char*> argv;
  for (const auto& w : words) argv.push_back(w.c_str());

  jetddp::ArgParser args;
  const char* flags[] = {"--beta", "--T", "--solver", "--loss", "--lambda"};
  for (const char* f : flags) args.declare({f, "V", "fuzzed", ""});
  args.declare({"--json", "", "a switch", ""});
  try {
    args.parse(static_cast<int>(argv.size()), argv.data(), 1);
  } catch (const jetddp::UsageError&) {
    return 0;
  }
  for (const char* f : flags) {
    const std::string value = args.value(f, "");
    expectingErrors([&] { args.number(f, 0.0, jetddp::positive()); });
    expectingErrors([&] { args.integer(f, 0, 2, 100000); });
    expectingErrors([&] { args.numbers(f, {}, jetddp::nonNegative()); });
    expectingErrors([&] { jetddp::parseGridAxis(value, f); });
    expectingErrors([&] { jetddp::parseLossKind(value); });
    expectingErrors([&] { jetddp::parseSolverKind(value); });
    expectingErrors([&] { jetddp::parseGradientAlgorithm(value); });
    expectingErrors([&] { jetddp::parseIntegrator(value); });
    expectingErrors([&] { jetddp::parseCurvatureModel(value); });
    jetddp::splitList(value);
  }
  return 0;
}
