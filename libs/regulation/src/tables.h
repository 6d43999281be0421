#pragma once
// Shared between the readers of the regulation tables (not a public header): the requirement
// files of a folder, the colour file, and one reader per subject of a category entry (UN
// figures, US minima and groups, maxima, field of visibility). All read through lampyris::yaml.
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

Result<Field> fieldOf(YamlMap& cat, const Request& r);

}  // namespace lampyris::regulation::detail
