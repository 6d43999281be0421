#pragma once
// A regulation's requirements for one lamp function, as loaded from data/regulations/*.yaml:
// the test points with their minimum and maximum intensity, SAE groups with their totals, the
// field of geometric visibility, the maxima that hold in every direction, and the colour
// boundary. Everything is resolved for one request (standard, function, category, colour and
// lamp variant), so the checker only compares numbers.
//
// Angles are the project's (H, V) in degrees (lampyris/photometry/goniometer.h): V > 0 up,
// H > 0 toward the lamp frame's `right`. Intensities in cd.
#include <limits>
#include <string>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/photometry/goniometer.h"
#include "lampyris/regulation/color_region.h"
#include "lampyris/regulation/ratio_rule.h"

namespace lampyris::regulation {

constexpr double kNoMaximum = std::numeric_limits<double>::infinity();

// How the point minima combine with the SAE group totals.
enum class PointRule {
  Full,              // every point at least its minimum (UN R148 section 4.8.3.1)
  Floor60,           // every point at least 60 % of its minimum, and every group total met
                     // (FMVSS 108 Tables VI, VII, IX, XV)
  GroupAlternative,  // a point below its minimum passes when its group meets its total
                     // (FMVSS 108 Tables VIII, XII, XIV)
};
std::string toString(PointRule r);

struct TestPoint {
  std::string name;           // "H-V", "5U-20L" (vertical first; L = negative H)
  HV at;                      // where the point is measured (moved to 5 D for low mounting)
  double minCd = 0;           // the minimum checked at this point (after percentages, rounding
                              // and the 60 % floor); 0 when the point has no minimum
  double nominalMinCd = 0;    // the table's minimum before the 60 % floor (= minCd otherwise)
  double maxCd = kNoMaximum;  // the maximum checked at this point
  int group = -1;             // index into Regulation::groups, or -1
  std::string basis;          // how minCd was obtained: "35 % of 4 cd", "Table IX"
};

struct Group {
  std::string name;
  double minTotalCd = 0;
  std::vector<int> points;  // indices into Regulation::points
};

// A band of V (inclusive bounds) with the maximum that holds there.
struct MaxBand {
  double vMinDeg = -std::numeric_limits<double>::infinity();
  double vMaxDeg = std::numeric_limits<double>::infinity();
  double maxCd = kNoMaximum;
};

// The field of geometric visibility, sampled on a lattice of directions.
struct Field {
  std::string cite, status;
  double minCd = 0;
  std::vector<HV> points;   // every lattice direction inside the field
  std::string description;  // "H -45..80, V -15..15 every 5 deg"
};

// What a lamp's other checks can cover of a rule a single grid cannot check (`covered_by` in the
// data files; lamp.h drops the entry when the lamp checks it).
enum class CoveredBy {
  Nothing,     // no check of the lamp covers it
  Ratio,       // a ratio result involving this function (ratio.h)
  Night,       // a function of the same standard, function and category with condition night
  FailedLamp,  // this function checked with one lamp failed (minimaOnly)
};
std::string toString(CoveredBy c);  // "", "ratio", "night", "failed_lamp"

struct NotChecked {
  std::string rule, reason;
  CoveredBy coveredBy = CoveredBy::Nothing;
};

enum class Mounting { Normal, Low, High };  // Low: H plane below 750 mm; High: above 2100 mm

// Which lamp of which variant is being checked. The defaults are the plain type-approval case.
struct Request {
  std::string standard;   // "UN-R148", "SAE-J586", "FMVSS-108" (case-insensitive)
  std::string function;   // "stop", "rear_position", ... (a file's `functions` list)
  std::string category;   // "S1", "R2", "1" (lighted sections), "" when the function has one
  std::string color;      // "red", "amber", "white", "selective_yellow"; "" = the category's first
  int outboardSign = +1;  // +1: outboard is +H (the lamp frame's `right`); -1: outboard is -H
  Mounting mounting = Mounting::Normal;
  bool markedD = false;  // UN "D" lamp: the D maximum applies
  // The operating condition of a variable-intensity category (S2, S4, R2, RM2, 2b, F2; UN R148
  // section 4.8.3.4.2): "" or "day" as the category's table; "night" applies its steady
  // category's maxima (S2 → S1: the maximum everywhere, the D maximum, every point maximum) and
  // the night field minimum where the file gives one; the minima stay the category's own.
  // A condition on a category that is not variable is an error.
  std::string condition;
};

struct Regulation {
  Request request;             // as asked, with colour and category resolved
  std::string file;            // the data file it came from
  std::string source, status;  // citation of the file ("... Table 4 p. 20"), "S"
  std::string categoryCite, categoryStatus;
  std::string note;  // e.g. "The SAE J585 text itself was not at hand ..."
  AngleConvention convention = AngleConvention::VerticalPolar;
  PointRule pointRule = PointRule::Full;
  std::vector<TestPoint> points;
  std::vector<Group> groups;
  bool hasField = false;
  Field field;
  // Maxima that hold in every direction of the grid (UN section 4.8.3.1(b)); empty for the US
  // tables, whose maxima hold at the test points.
  std::vector<MaxBand> maxEverywhere;
  ColorRegion color;  // the boundary of request.color
  std::vector<NotChecked> notChecked;
  std::vector<RatioRule> ratios;  // the ratios this function (the numerator) must keep
  std::string steadyCategory;     // a variable category's steady one ("S1" for S2), else ""
  std::string variant;            // what the check is of, in the title: "with one lamp failed"
  // "UN-R148 stop S1 (red)", then ", night" for a condition and ", <variant>" when set.
  [[nodiscard]] std::string title() const;
};

// Loads the requirements for `request` from the data files in `regulationsDir`. The file is
// found by its `standard` (or `standard_aliases`) and `functions` keys, not by its name.
// Errors name the file and line ("un-r148_stop.yaml:12:5: unknown key 'maxcd' (did you mean
// 'max_cd'?)"; misspelt keys come before any error they cause) or
// list what exists ("found no category 'S9' for UN-R148 stop, expected one of S1, S2, ...").
Result<Regulation> loadRegulation(const Request& request, const std::string& regulationsDir);

// data/regulations: $LAMPYRIS_DATA_DIR/regulations when that variable is set, else the source
// tree's data/regulations compiled in at build time.
std::string defaultRegulationsDir();

// Every (standard, function, category, colour) the data files offer, for tests and `--help`.
Result<std::vector<Request>> listRequests(const std::string& regulationsDir);

// "5U-20L" → (H = -20, V = 5); "H-V" → (0, 0); "10D-5R" → (5, -10).
Result<HV> parsePointName(const std::string& name);
std::string pointName(const HV& at);  // the inverse; non-integer angles print as "2.5U-10L"

}  // namespace lampyris::regulation
