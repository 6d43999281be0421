#pragma once
// A lamp of several functions traced once (DESIGN.md section 9): each function's verdicts, its
// checks with one lamp failed ("D" lamps, UN R148 section 4.8.3.2), the ratios between
// functions (ratio.h), the lamp's verdict, and the rules not checked that remain once the
// lamp's own checks are counted.
//
// The lamp passes only when every function, every failed-lamp check and every ratio passes; it
// fails when any of them fails; otherwise it is undecided (checker.h's rule, one level up).
#include <string>
#include <utility>
#include <vector>

#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/ratio.h"
#include "lampyris/regulation/regulation.h"

namespace lampyris::regulation {

// For a "D" lamp (two lamps counted as one) checked with one of them failed: a copy of
// `regulation` with every maximum removed (point maxima and the maximum everywhere) and the
// colour not judged, so only the minima are checked (section 4.8.3.2: the minimum with either
// lamp failed; the maximum with all lit is the normal check with markedD). Its title ends in
// ", with one lamp failed".
Regulation minimaOnly(const Regulation& regulation);

struct FunctionVerdicts {
  std::string name;  // the scene's name of the function ("stop")
  Verdicts verdicts;
  // Checks of the function with one lamp failed (minimaOnly): the failed lamp's name and the
  // verdicts of the grid without it.
  std::vector<std::pair<std::string, Verdicts>> failedLamps;
  // The regulation's not-checked entries that remain (set by combineLamp).
  std::vector<NotChecked> notChecked;
  Verdict verdict = Verdict::Undecided;  // the function's checks and its failed-lamp checks
};

struct LampVerdicts {
  std::vector<FunctionVerdicts> functions;
  std::vector<RatioResult> ratios;  // numeratorName, denominatorName: names of `functions`
  Verdict verdict = Verdict::Undecided;
};

// The lamp from its functions' and ratios' results: each function's verdict and remaining
// not-checked entries (remainingNotChecked), and the lamp's verdict.
LampVerdicts combineLamp(std::vector<FunctionVerdicts> functions, std::vector<RatioResult> ratios);

// Function `index`'s not-checked entries without those the lamp covers: a `ratio` entry when a
// ratio result names the function (numerator or denominator); a `night` entry when the function
// has condition night, or another function of the lamp has the same standard, function and
// category with condition night; a `failed_lamp` entry when the function has failed-lamp checks.
std::vector<NotChecked> remainingNotChecked(const LampVerdicts& lamp, size_t index);

// True when no verdict of any function, failed-lamp check or ratio is undecided.
bool allDecided(const LampVerdicts& lamp);

}  // namespace lampyris::regulation
