// The limits of a category: maxima (one value, V bands, or the D maximum), the UN rounding of
// percentages, and how points that share a direction combine.
#include <cmath>
#include <limits>

#include "tables.h"

namespace lampyris::regulation::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double floorThreeSignificant(double v) {
  if (!(v > 0)) return 0;
  const int e = int(std::floor(std::log10(v))) - 2;
  const double scaled = e < 0 ? v * std::pow(10.0, -e) : v / std::pow(10.0, e);
  const double digits = std::floor(scaled * (1 + 1e-12));  // 1e-12: 4 × 35 % is 1.4, not 1.39
  return e < 0 ? digits / std::pow(10.0, -e) : digits * std::pow(10.0, e);
}

Result<std::vector<MaxBand>> maxBands(YamlMap& cat, bool markedD) {
  YamlContext& ctx = cat.context();
  std::vector<MaxBand> bands;
  if (markedD) {
    if (!cat.has("max_d_cd"))
      return ctx.error(cat.self(), "found no max_d_cd for a lamp marked D, expected the category to have a D maximum");
    LAMPYRIS_ASSIGN_OR_RETURN(const double m, cat.number("max_d_cd"));
    bands.push_back({-kInf, kInf, m});
    return bands;
  }
  if (cat.has("max_cd") && cat.has("maxima"))
    return ctx.error(cat.self(), "found both max_cd and maxima, expected one");
  if (cat.has("max_cd")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const double m, cat.number("max_cd"));
    bands.push_back({-kInf, kInf, m});
  }
  if (const YAML::Node list = cat.node("maxima")) {
    // An ordered list of V bands: the first band whose v_min_deg ≤ V ≤ v_max_deg holds.
    for (const auto& b : list) {
      LAMPYRIS_ASSIGN_OR_RETURN(auto m,
                                YamlMap::from(b, ctx, "a band of maxima", {"v_min_deg", "v_max_deg", "max_cd"}));
      MaxBand band;
      LAMPYRIS_ASSIGN_OR_RETURN(band.vMinDeg, m.number("v_min_deg", band.vMinDeg));
      LAMPYRIS_ASSIGN_OR_RETURN(band.vMaxDeg, m.number("v_max_deg", band.vMaxDeg));
      LAMPYRIS_ASSIGN_OR_RETURN(band.maxCd, m.number("max_cd"));
      bands.push_back(band);
    }
  }
  return bands;
}

double maxAt(const std::vector<MaxBand>& bands, double vDeg) {
  for (const auto& b : bands)
    if (vDeg >= b.vMinDeg && vDeg <= b.vMaxDeg) return b.maxCd;
  return kNoMaximum;
}

void addPoint(std::vector<TestPoint>& points, TestPoint p) {
  for (auto& q : points)
    if (std::abs(q.at.hDeg - p.at.hDeg) < 1e-9 && std::abs(q.at.vDeg - p.at.vDeg) < 1e-9) {
      if (p.minCd > q.minCd) q = p;
      return;
    }
  points.push_back(std::move(p));
}

}  // namespace lampyris::regulation::detail
