#include "app/problem_registry.hpp"

#include <algorithm>

namespace jetddp {

namespace {
std::vector<ProblemEntry>& entries() {
  static std::vector<ProblemEntry> registry;
  return registry;
}
}  // namespace

void registerProblem(ProblemEntry entry) {
  auto& all = entries();
  const auto at =
      std::lower_bound(all.begin(), all.end(), entry.name,
                       [](const ProblemEntry& e, const std::string& n) { return e.name < n; });
  all.insert(at, std::move(entry));
}

const std::vector<ProblemEntry>& problemRegistry() { return entries(); }

const ProblemEntry& findProblem(const std::string& name) {
  std::string names;
  for (const ProblemEntry& e : entries()) {
    if (e.name == name) return e;
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw UsageError("unknown problem '" + name + "': expected one of " + names);
}

}  // namespace jetddp
