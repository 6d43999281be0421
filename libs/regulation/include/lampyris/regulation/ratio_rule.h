#pragma once
// A ratio a regulation requires between two functions of one lamp (UN R148 section 4.8.3.5
// stop / position >= 5:1; FMVSS 108 S7.3.12.1 and S7.1.2.12.1 stop or rear turn / taillamp
// 5 or 3 when optically combined), as read from the `ratios:` list of the numerator's data file.
//
// Convention: the numerator is the function of the file that holds the rule, its grid the lamp
// as it shines when that function is on (a stop lamp reciprocally incorporated with a position
// lamp includes the position light that stays lit: UN's "both lit"); the denominator is the
// other function alone. The rule holds at a direction when numerator >= ratio × denominator.
#include <optional>
#include <string>
#include <vector>

#include "lampyris/photometry/goniometer.h"

namespace lampyris::regulation {

// A test point at which a ratio is required (FMVSS: the table's points, each with its ratio).
struct RatioPoint {
  std::string name;  // "H-5L"
  HV at;
  double minRatio = 0;
};

// A field in which a ratio is required direction by direction (UN: ±10° H, ±5° V). The
// regulation does not know the grid: the check takes every bin centre of the grid inside it
// (bounds inclusive).
struct RatioField {
  double hMinDeg = 0, hMaxDeg = 0, vMinDeg = 0, vMaxDeg = 0;
  double minRatio = 0;
};

struct RatioRule {
  std::string name;         // "stop_to_position"
  std::string description;  // what is required, with its citation and status
  std::string cite, status;
  std::string when;               // "reciprocally incorporated", "optically combined"
  std::string note;               // how the check departs from the text (a stricter value used), "" when it does not
  std::string numeratorFunction;  // the file's function as requested: "stop"
  std::vector<std::string> denominatorFunctions;                // "rear_position", "end_outline" (case-insensitive)
  std::vector<std::string> denominatorStandards;                // "UN-R148"; "SAE-J585", "FMVSS-108"
  AngleConvention convention = AngleConvention::VerticalPolar;  // the file's, of points and field
  std::optional<RatioField> field;                              // either a field with one ratio ...
  std::vector<RatioPoint> points;                               // ... or test points, each with its ratio
};

}  // namespace lampyris::regulation
