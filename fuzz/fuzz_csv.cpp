// libFuzzer target: the CSV reader and the two tables built on it, the rigid-body tracking
// reference (--reference) and a trajectory.csv for --init (here the cart-pole's columns, with
// as many knots as the table has rows). Bad input must give InvalidInput, nothing worse.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/csv_table.hpp"
#include "io/trajectory_csv.hpp"
#include "problems/tracking_reference.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  jetddp::CsvTable table;
  try {
    table = jetddp::parseCsvTable(text, "fuzz.csv");
  } catch (const jetddp::InvalidInput&) {
    return 0;
  }
  try {
    jetddp::rigidBodyReference(table);
  } catch (const jetddp::InvalidInput&) {
  }
  try {
    const int knots = static_cast<int>(table.rows.size());
    if (knots >= 2)
      jetddp::trajectoryFromCsvTable<4, 1>(table, knots, {"p", "theta", "pdot", "thetadot"},
                                           {"force"});
  } catch (const jetddp::InvalidInput&) {
  }
  return 0;
}
