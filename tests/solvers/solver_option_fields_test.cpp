// Every SolverOptions field by name (--solver-options, Python's solver_options=): each name
// sets its own field and no other, values are checked, unknown names are refused by name.
#include "solvers/solver_option_fields.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <type_traits>

#include "core/error.hpp"
#include "io/solver_options_json.hpp"

namespace jetddp {
namespace {

TEST(SolverOptionFields, EachNameSetsItsOwnFieldOnly) {
  int fields = 0;
  forEachSolverOption([&](const char* name, auto member) {
    ++fields;
    SolverOptions o;
    const SolverOptions before = o;
    using Value = std::decay_t<decltype(o.*member)>;
    if constexpr (std::is_same_v<Value, bool>) {
      setSolverOption(o, name, o.*member ? "0" : "1");
      EXPECT_NE(o.*member, before.*member) << name;
    } else {
      setSolverOption(o, name, "7");
      EXPECT_EQ(o.*member, Value(7)) << name;
    }
    // Every other field is as it was.
    forEachSolverOption([&](const char* other, auto other_member) {
      if (std::strcmp(other, name) != 0) {
        EXPECT_EQ(o.*other_member, before.*other_member) << other;
      }
    });
  });
  EXPECT_EQ(fields, 34);
}

// summary.json's "solver_options": every field by the name --solver-options takes, each value
// as set; and the library's defaults that docs/library.md quotes.
TEST(SolverOptionFields, SummaryJsonRecordsEveryFieldAndTheQuotedDefaults) {
  SolverOptions o;
  o.max_iterations = 321;
  o.settle_support = false;
  o.armijo_fraction = 0.25;
  const std::string json = solverOptionsJson(o);
  int fields = 0;
  forEachSolverOption([&](const char* name, auto) {
    ++fields;
    EXPECT_NE(json.find(std::string("\"") + name + "\": "), std::string::npos) << name;
  });
  EXPECT_EQ(fields, 34);
  EXPECT_NE(json.find("\"max_iterations\": 321"), std::string::npos) << json;
  EXPECT_NE(json.find("\"settle_support\": false"), std::string::npos) << json;
  EXPECT_NE(json.find("\"armijo_fraction\": 0.25"), std::string::npos) << json;
  EXPECT_NE(solverOptionsJson(NloptOptions{}).find("\"algorithm\": \"LD_LBFGS\""),
            std::string::npos);
  // docs/library.md: "BoxFDDP, 1000 iterations, gradient tolerance 1e-5, cost tolerance 1e-6,
  // regularisation 0.1, the smoothing continuation of 5 stages (stage tolerance 1e-6, 200
  // iterations each) except on tracking problems".
  const SolverOptions d;
  EXPECT_EQ(d.kind, SolverKind::BoxFddp);
  EXPECT_EQ(d.max_iterations, 1000);
  EXPECT_EQ(d.gradient_tolerance, 1e-5);
  EXPECT_EQ(d.cost_tolerance, 1e-6);
  EXPECT_EQ(d.reg_init, 0.1);
  EXPECT_EQ(d.smoothing_stages, 5);
  EXPECT_EQ(d.smoothing_tolerance, 1e-6);
  EXPECT_EQ(d.smoothing_stage_iterations, 200);
  EXPECT_FALSE(d.smoothing_always);
}

TEST(SolverOptionFields, ListsParseAndBadValuesAreRefused) {
  SolverOptions o;
  setSolverOptions(o, "line_search_steps=20,armijo_fraction=0.2,settle_support=false");
  EXPECT_EQ(o.line_search_steps, 20);
  EXPECT_EQ(o.armijo_fraction, 0.2);
  EXPECT_FALSE(o.settle_support);
  setSolverOption(o, "max_time_s", "inf");
  EXPECT_EQ(o.max_time_s, INFINITY);
  EXPECT_THROW(setSolverOption(o, "line_search_steps", "2.5"), InvalidInput);
  EXPECT_THROW(setSolverOption(o, "line_search_steps", ""), InvalidInput);
  EXPECT_THROW(setSolverOption(o, "reg_init", "1e999"), InvalidInput);
  EXPECT_THROW(setSolverOption(o, "reg_init", "nan"), InvalidInput);
  EXPECT_THROW(setSolverOption(o, "clamp_controls", "yes"), InvalidInput);
  EXPECT_THROW(setSolverOptions(o, "line_search_steps"), InvalidInput);
  try {
    setSolverOption(o, "armijo", "0.1");
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("unknown solver option 'armijo': expected one of "
                                         "max_iterations, gradient_tolerance"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace jetddp
