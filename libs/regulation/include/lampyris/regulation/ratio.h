#pragma once
// Ratios between two functions of one lamp (ratio_rule.h): the check of one rule on the two
// functions' grids, and which rules apply to a lamp's functions.
//
// Conventions:
// - The two grids come from the same photons, so they are correlated: the verdict at a
//   direction is on D = numerator − k·denominator ≥ 0 (k the required ratio there), whose value
//   and standard error σ_D the caller computes exactly (DifferenceGrid). z is the checker's
//   (checker.h): the Student t quantile at (1 + confidence) / 2 for the grids' noiseDof (the
//   smaller of the two). A direction passes when D − z·σ_D ≥ 0, fails when D + z·σ_D < 0, and is
//   undecided otherwise; σ_D = 0 decides exactly and D = 0 passes ("at least"); a σ_D that is
//   not finite is undecided. A denominator of exactly 0 with a numerator ≥ 0 passes.
// - Directions: a field rule takes every bin centre of the grid inside its field (the grid must
//   reach the field's corners); a point rule takes the bin centred on each point (within 1e-6°).
// - Margin: ratio / k − 1 at the worst direction (the smallest ratio / k), positive passes;
//   marginHalfWidth = z·σ_D / (k·denominator) there. Both are infinite (null in report.json)
//   when the worst denominator is 0.
// - Errors, not verdicts: a grid whose convention differs from the rule's, grids of different
//   shape or convention, a test point with no bin centred on it, a DifferenceGrid whose size is
//   not the grid's or with a value that is not finite or a σ < 0, an intensity that is not a
//   finite value ≥ 0.
#include <functional>
#include <string>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/ratio_rule.h"
#include "lampyris/regulation/regulation.h"

namespace lampyris::regulation {

// D = numerator − k·denominator at one bin, and its standard error.
struct BinEstimate {
  double value = 0, sigma = 0;
};
// D and σ_D for every bin of the grid, in the grid's bin order (IntensityGrid::index), for the
// ratio k. Called once per distinct k of the rule.
using DifferenceGrid = std::function<std::vector<BinEstimate>(double k)>;

struct RatioResult {
  std::string rule;         // RatioRule::name
  std::string description;  // what was required, with its citation
  std::string cite, status;
  std::string numeratorName, denominatorName;  // the lamp's names of the two functions (the caller's)
  int directions = 0;
  HV worst;               // the direction with the smallest ratio / required ratio
  std::string worstName;  // its test point name ("H-5L"), "" for a field rule
  double numeratorCd = 0, denominatorCd = 0, ratio = 0, requiredRatio = 0;
  double margin = 0, marginHalfWidth = 0;
  double z = 1.96;
  int failed = 0, undecided = 0;  // directions
  Verdict verdict = Verdict::Undecided;
  [[nodiscard]] std::string toString() const;  // one line
};

// Checks `rule` with the two functions' grids. Set numeratorName and denominatorName on the
// result (the lamp's function names); they default to the rule's numerator and the first
// denominator function.
Result<RatioResult> checkRatio(const RatioRule& rule, const IntensityGrid& numerator, const IntensityGrid& denominator,
                               const DifferenceGrid& difference, const CheckOptions& options = {});

// A function of a lamp: its name in the scene ("stop") and its loaded regulation.
struct LampFunction {
  std::string name;
  Regulation regulation;
};

// A rule that applies between two functions of a lamp (indices into the functions given).
struct RatioPairing {
  RatioRule rule;
  size_t numerator = 0, denominator = 0;
};

// Every (rule, numerator, denominator) of the lamp: for each function's ratio rules, each other
// function whose regulation's function and standard are among the rule's denominator functions
// and standards (case-insensitive). Two functions whose conditions are both set and differ
// (a day stop and a night tail) are not paired.
std::vector<RatioPairing> findRatioPairs(const std::vector<LampFunction>& functions);

}  // namespace lampyris::regulation
