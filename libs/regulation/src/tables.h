#pragma once
// Shared between the readers of the regulation tables (not a public header): the requirement
// files of a folder, the colour file, and one reader per subject of a category entry (UN
// figures, US minima and groups, maxima, field of visibility). All read through lampyris::yaml.
#include <optional>
#include <string>
#include <vector>

#include "lampyris/regulation/regulation.h"
#include "lampyris/yaml/yaml_reader.h"

namespace lampyris::regulation::detail {

bool sameName(const std::string& a, const std::string& b);  // ignoring case

// Parsed once per process per path and content: tests load hundreds of tables.
Result<YAML::Node> loadTableFile(const std::string& path);

// ---- requirement files (requirement_files.cpp) -------------------------------------------------

// A requirement file of the folder, as far as finding it needs.
struct RequirementFile {
  std::string path;
  YAML::Node root;
  std::string standard;
  std::vector<std::string> standards;  // standard and its aliases
  std::vector<std::string> functions;
};
// The requirement files of `dir`. With a non-empty `mustContain` (lower case), files whose text
// lacks it are skipped before parsing.
Result<std::vector<RequirementFile>> requirementFiles(const std::string& dir, const std::string& mustContain = "");
bool offers(const RequirementFile& f, const Request& r);
// The keys of a requirement file and of one of its categories.
const YamlKeys& requirementKeys();
const YamlKeys& categoryKeys();

// ---- colours (colour_table.cpp) -------------------------------------------------------------

struct Colours {
  YamlContext ctx;
  YAML::Node colours;  // name → region
};
Result<Colours> loadColours(const std::string& dir, const std::string& name);
// The canonical name of a colour ("yellow" → "amber"), or "" when the file has no such colour.
std::string canonicalColour(const Colours& c, const std::string& name);
Result<ColorRegion> colourRegion(Colours& c, const std::string& name);

// ---- limits (limits.cpp) --------------------------------------------------------------------

// Annex 3 section 1.1 (Supplement 6): min × percentage rounded down to three significant digits.
double floorThreeSignificant(double v);
// max_cd, maxima (V bands) or, for a lamp marked D, max_d_cd.
Result<std::vector<MaxBand>> maxBands(YamlMap& cat, bool markedD);
double maxAt(const std::vector<MaxBand>& bands, double vDeg);
// Adds a point, or tightens the one already at that direction (figure lines cross at H-V).
void addPoint(std::vector<TestPoint>& points, TestPoint p);

// ---- test points (points_figure.cpp, points_minima.cpp) -----------------------------------------

// UN: the category's `distribution` figure, in percent of hv_min_cd or in cd.
Status pointsFromFigure(const std::string& dir, YamlMap& root, YamlMap& cat, Regulation& reg);
// US: minima_cd per point or point class, and the groups with their totals.
Status pointsFromMinima(YamlMap& root, YamlMap& cat, Regulation& reg);

// ---- field of visibility (field_of_visibility.cpp) -------------------------------------------

// `minCd`, when given, replaces the field's own minimum (the night minimum of a variable category).
Result<Field> fieldOf(YamlMap& cat, const Request& r, std::optional<double> minCd = std::nullopt);

// ---- operating condition (night_condition.cpp) ---------------------------------------------

// A variable category's `night:` key: its steady category with that category's maxima, and the
// night field minimum when the file gives one. `applies` when the request's condition is night.
struct Night {
  bool applies = false;
  std::string steadyCategory, cite, status;
  std::optional<double> fieldMinCd;
  std::vector<MaxBand> steadyBands;
};
// Errors: a condition other than "", day, night; a condition on a category without `night`.
Result<Night> readNight(YamlMap& root, YamlMap& cat, const Colours& colours, const Regulation& reg);

// ---- ratios between functions (ratio_rules.cpp) ------------------------------------------------

// The file's `ratios:` that apply to reg's category, resolved against its test points.
Result<std::vector<RatioRule>> ratioRules(YamlMap& root, const Regulation& reg);

}  // namespace lampyris::regulation::detail
