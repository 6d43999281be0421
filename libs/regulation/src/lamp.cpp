// A lamp's verdicts from its functions, failed-lamp checks and ratios, and the not-checked
// entries the lamp covers (lamp.h).
#include "lampyris/regulation/lamp.h"

#include <algorithm>

#include "lampyris/core/text.h"

namespace lampyris::regulation {

namespace {

// Both must pass; any sure failure fails (checker.h).
Verdict both(Verdict a, Verdict b) {
  if (a == Verdict::Fail || b == Verdict::Fail) return Verdict::Fail;
  if (a == Verdict::Undecided || b == Verdict::Undecided) return Verdict::Undecided;
  return Verdict::Pass;
}

bool sameRequest(const Request& a, const Request& b) {
  return toLower(a.standard) == toLower(b.standard) && toLower(a.function) == toLower(b.function) &&
         toLower(a.category) == toLower(b.category);
}

bool nightCovered(const LampVerdicts& lamp, const Request& r) {
  if (r.condition == "night") return true;
  return std::any_of(lamp.functions.begin(), lamp.functions.end(), [&](const FunctionVerdicts& f) {
    const Request& other = f.verdicts.regulation.request;
    return other.condition == "night" && sameRequest(other, r);
  });
}

}  // namespace

Regulation minimaOnly(const Regulation& regulation) {
  Regulation r = regulation;
  for (auto& p : r.points) p.maxCd = kNoMaximum;
  r.maxEverywhere.clear();
  r.color = ColorRegion{};  // an empty region: the checker leaves the colour not checked
  r.variant = "with one lamp failed";
  return r;
}

std::vector<NotChecked> remainingNotChecked(const LampVerdicts& lamp, size_t index) {
  const FunctionVerdicts& f = lamp.functions[index];
  const bool ratio = std::any_of(lamp.ratios.begin(), lamp.ratios.end(), [&](const RatioResult& r) {
    return r.numeratorName == f.name || r.denominatorName == f.name;
  });
  const bool night = nightCovered(lamp, f.verdicts.regulation.request);
  std::vector<NotChecked> out;
  for (const auto& n : f.verdicts.regulation.notChecked) {
    const bool covered = (n.coveredBy == CoveredBy::Ratio && ratio) || (n.coveredBy == CoveredBy::Night && night) ||
                         (n.coveredBy == CoveredBy::FailedLamp && !f.failedLamps.empty());
    if (!covered) out.push_back(n);
  }
  return out;
}

LampVerdicts combineLamp(std::vector<FunctionVerdicts> functions, std::vector<RatioResult> ratios) {
  LampVerdicts lamp{std::move(functions), std::move(ratios), Verdict::Pass};
  for (size_t i = 0; i < lamp.functions.size(); ++i) {
    FunctionVerdicts& f = lamp.functions[i];
    f.verdict = f.verdicts.verdict;
    for (const auto& [name, v] : f.failedLamps) f.verdict = both(f.verdict, v.verdict);
    f.notChecked = remainingNotChecked(lamp, i);
    lamp.verdict = both(lamp.verdict, f.verdict);
  }
  for (const auto& r : lamp.ratios) lamp.verdict = both(lamp.verdict, r.verdict);
  if (lamp.functions.empty() && lamp.ratios.empty()) lamp.verdict = Verdict::Undecided;  // nothing judged
  return lamp;
}

bool allDecided(const LampVerdicts& lamp) {
  for (const auto& f : lamp.functions) {
    if (!allDecided(f.verdicts)) return false;
    for (const auto& [name, v] : f.failedLamps)
      if (!allDecided(v)) return false;
  }
  return std::none_of(lamp.ratios.begin(), lamp.ratios.end(),
                      [](const RatioResult& r) { return r.verdict == Verdict::Undecided; });
}

}  // namespace lampyris::regulation
