#pragma once
// The checker: compares a far-field IntensityGrid with a Regulation, point by point, with the
// Monte Carlo noise of each bin.
//
// Conventions (stated once, used by the reports):
// - The intensity at a test point is the grid bin centred on that point (within 1e-6 deg); it is
//   never interpolated. A point with no bin centred on it is an error naming point and grid.
// - Noise: a bin's standard error is σ = rel_noise × value, estimated with the grid's noiseDof
//   degrees of freedom; z is the Student t quantile at (1 + confidence) / 2 for those degrees
//   of freedom (core intervalFactor; the normal 1.96 at 95 % for infinite ones). A bin's
//   interval [low, high] is IntensityGrid::interval, the one intensity.csv states: value ± z·σ
//   with many photons, the photon-tally score interval (core photonTallyInterval) with few. A
//   group total's interval is total ± z·√(Σ half widths² / z²) (bins taken as independent).
// - Verdict of a limit L: a minimum passes when low ≥ L, fails when high < L, and is undecided
//   otherwise; a maximum passes when high ≤ L, fails when low > L. A value exactly on the limit
//   with no noise passes ("at least", "not more").
// - Margin: relative and signed so that positive passes: value / min − 1 for a minimum,
//   1 − value / max for a maximum; a point's margin is that of its governing (smaller) limit.
//   marginHalfWidth is the interval's half width expressed the same way (/ min, or / max).
// - A bin whose rel_noise is not finite is undecided for every limit.
// - Values are luminous intensities: a grid with a NaN, infinite or negative X, Y or Z in any
//   bin (the colour reads them all) is refused with an error naming the bin and, when it is
//   one, the test point, never judged (a negative value would pass every maximum).
// - The lamp passes only when every point, group, rule and the colour pass for sure; it fails
//   when any of them surely fails; otherwise it is undecided.
#include <functional>
#include <string>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/regulation/regulation.h"

namespace lampyris::regulation {

enum class Verdict { Pass, Fail, Undecided, NotChecked };
std::string toString(Verdict v);  // "pass", "fail", "undecided", "not_checked"

struct CheckOptions {
  double confidence = 0.95;  // two-sided, of each interval
  // Standard error of the lamp's chromaticity x and y (same for both), when the caller has one;
  // 0 = take the grid's own (IntensityGrid::chromaticitySigma); when that is 0 too the colour is
  // judged without uncertainty (a measured file).
  double colorSigma = 0;
};

struct PointResult {
  TestPoint point;
  double valueCd = 0, relNoise = 0;
  double halfWidthCd = 0;        // (high − low) / 2: z·σ where the interval is symmetric
  double lowCd = 0, highCd = 0;  // the interval at the check's confidence
  double margin = 0, marginHalfWidth = 0;
  bool governedByMax = false;   // the margin is that of the maximum
  bool passedViaGroup = false;  // below its minimum, excused by its group total (PointRule::GroupAlternative)
  Verdict verdict = Verdict::Undecided;
};

struct GroupResult {
  std::string name;
  double totalCd = 0, minTotalCd = 0, halfWidthCd = 0;
  double margin = 0, marginHalfWidth = 0;
  Verdict verdict = Verdict::Undecided;
};

// A rule checked over many directions: the field of visibility, the maximum in every direction.
// It reports its worst direction.
struct RuleResult {
  std::string name;         // "field_of_visibility", "maximum_everywhere"
  std::string description;  // what was checked, with its citation
  int directions = 0;       // how many directions were checked
  HV worst;                 // the direction with the smallest margin
  double worstValueCd = 0, limitCd = 0, margin = 0, marginHalfWidth = 0;
  int failed = 0, undecided = 0;  // directions
  Verdict verdict = Verdict::Undecided;
};

struct ColorResult {
  bool known = false;  // false when the grid carries no X, Z (e.g. an IES file)
  double x = 0, y = 0, sigma = 0;
  std::string region;  // "red"
  struct Line {
    std::string name, line;
    double distance = 0;
    Verdict verdict = Verdict::Undecided;
  };
  std::vector<Line> lines;  // signed distance from each boundary, positive inside
  Verdict verdict = Verdict::NotChecked;
};

struct Verdicts {
  Regulation regulation;
  CheckOptions options;
  double z = 1.96;  // the interval factor: Student t at (1 + confidence) / 2 with noiseDof
  double noiseDof = INFINITY;
  NoiseMethod noiseMethod = NoiseMethod::None;
  std::vector<PointResult> points;
  std::vector<GroupResult> groups;
  std::vector<RuleResult> rules;
  ColorResult color;
  Verdict verdict = Verdict::Undecided;
  [[nodiscard]] std::string toString() const;  // one line per failing or undecided item
};

// Checks `grid` against `regulation`. Errors: the grid's convention differs from the
// regulation's; a test or field point has no bin centred on it; a value is not a finite
// intensity ≥ 0.
Result<Verdicts> check(const Regulation& regulation, const IntensityGrid& grid, const CheckOptions& options = {});

// True when no verdict is undecided (pass or fail is settled at the stated confidence).
bool allDecided(const Verdicts& verdicts);
// The same from a grid: check() then allDecided(); false when the grid cannot be checked.
bool allDecided(const Regulation& regulation, const IntensityGrid& grid, const CheckOptions& options = {});

// The stop rule for the tracer: after each pass it asks whether every verdict is decided. The
// tracer need not know regulations; an error from check() (grid not covering a point) counts
// as "not decided", so a bad grid never stops a run early.
// Usage: RunOptions::stopRule = regulation::makeStopRule(reg, {.confidence = 0.95});
std::function<bool(const IntensityGrid&)> makeStopRule(Regulation regulation, CheckOptions options = {});

// The directions the regulation needs and the coarsest regular grid whose bins are centred on
// all of them (step: the largest of 5, 2.5, 1, 0.5, 0.25, 0.1, 0.05 deg that divides every
// coordinate). A run plan may use any grid that contains these bin centres.
struct RequiredGrid {
  std::vector<HV> directions;
  GridAxis h, v;
};
RequiredGrid requiredGrid(const Regulation& regulation);

// Does `grid` have a bin centred on `at` (within 1e-6 deg)? Sets ih, iv when it does.
bool binCentredOn(const IntensityGrid& grid, const HV& at, int& ih, int& iv);

}  // namespace lampyris::regulation
