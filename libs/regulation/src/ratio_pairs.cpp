// findRatioPairs(): which ratio rules of a lamp's functions apply between which two of them
// (ratio.h).
#include <algorithm>

#include "lampyris/core/text.h"
#include "lampyris/regulation/ratio.h"

namespace lampyris::regulation {

namespace {

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::any_of(names.begin(), names.end(), [&](const auto& n) { return toLower(n) == toLower(name); });
}

// A day function and a night function are not the same moment of the lamp.
bool sameCondition(const Request& a, const Request& b) {
  return a.condition.empty() || b.condition.empty() || toLower(a.condition) == toLower(b.condition);
}

}  // namespace

std::vector<RatioPairing> findRatioPairs(const std::vector<LampFunction>& functions) {
  std::vector<RatioPairing> out;
  for (size_t i = 0; i < functions.size(); ++i)
    for (const auto& rule : functions[i].regulation.ratios)
      for (size_t j = 0; j < functions.size(); ++j) {
        if (j == i) continue;
        const Request& den = functions[j].regulation.request;
        if (!listed(rule.denominatorFunctions, den.function) || !listed(rule.denominatorStandards, den.standard))
          continue;
        if (!sameCondition(functions[i].regulation.request, den)) continue;
        out.push_back({rule, i, j});
      }
  return out;
}

}  // namespace lampyris::regulation
