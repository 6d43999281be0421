// tolerances: {samples, seed, sources: {NAME: {flux_lm, chromaticity, position_mm, tilt_deg}},
// materials: {NAME: {reflectance, transmittance}}, parts: {GLOB: {translate_mm, rotate_deg}}}.
#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lampyris/core/text.h"
#include "lampyris/scene/tolerances.h"
#include "loader_detail.h"

namespace lampyris::detail {

namespace {

std::string number(double v) { return toShortString(v); }

// Shares of a list of bins: all given, positive and summing to 1, or none given (equal shares).
template <typename Bins>
Status checkShares(LoadState& s, const YAML::Node& list, Bins& bins, const std::vector<bool>& given) {
  size_t count = 0;
  double sum = 0;
  for (size_t i = 0; i < bins.size(); ++i) {
    count += given[i];
    sum += bins[i].share;
  }
  if (count == 0) {
    for (auto& b : bins) b.share = 1.0 / double(bins.size());
    return {};
  }
  if (count != bins.size())
    return s.ctx.error(list, "found a share on " + std::to_string(count) + " of " + std::to_string(bins.size()) +
                                 " bins, expected a share on every bin or on none (equal shares)");
  if (std::abs(sum - 1) > 1e-6) return s.ctx.error(list, "found bin shares summing to " + number(sum) + ", expected 1");
  return {};
}

// A bin's `share`: in (0, 1].
Result<double> loadShare(LoadState& s, YamlMap& m) {
  LAMPYRIS_ASSIGN_OR_RETURN(const double share, m.number("share"));
  if (!(share > 0 && share <= 1))
    return s.ctx.error(m.node("share"), "found share " + number(share) + ", expected a value in (0, 1]");
  return share;
}

Result<ScalarTolerance::Bin> loadFluxBin(LoadState& s, const YAML::Node& n, bool& shareGiven) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "a flux bin", {"lm", "share"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto lm, m.numbers("lm", 2));
  if (!(lm[0] >= 0 && lm[1] > lm[0]))
    return s.ctx.error(m.node("lm"),
                       "found lm [" + number(lm[0]) + ", " + number(lm[1]) + "], expected [lo, hi] with 0 ≤ lo < hi");
  ScalarTolerance::Bin b{lm[0], lm[1], 1};
  shareGiven = m.has("share");
  if (shareGiven) {
    LAMPYRIS_ASSIGN_OR_RETURN(b.share, loadShare(s, m));
  }
  m.finish();
  return b;
}

// {uniform: [lo, hi]} | {normal: [mean, sigma]} | {bins: [{lm: [lo, hi], share}, ...]}, in lm.
Result<ScalarTolerance> loadFluxTolerance(LoadState& s, const YAML::Node& n) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'flux_lm'", {"uniform", "normal", "bins"}));
  if (m.self().size() != 1)
    return s.ctx.error(
        n, "found " + std::to_string(m.self().size()) + " keys in 'flux_lm', expected one of uniform, normal, bins");
  ScalarTolerance t;
  if (m.has("uniform")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const auto v, m.numbers("uniform", 2));
    if (!(v[0] > 0 && v[1] > v[0]))
      return s.ctx.error(m.node("uniform"), "found uniform [" + number(v[0]) + ", " + number(v[1]) +
                                                "], expected [lo, hi] lm with 0 < lo < hi");
    t.kind = ScalarTolerance::Kind::Uniform;
    t.lo = v[0];
    t.hi = v[1];
  } else if (m.has("normal")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const auto v, m.numbers("normal", 2));
    if (!(v[0] > 0 && v[1] > 0 && v[1] < v[0] / 3))
      return s.ctx.error(m.node("normal"), "found normal [" + number(v[0]) + ", " + number(v[1]) +
                                               "], expected [mean, sigma] lm with 0 < 3·sigma < mean");
    t.kind = ScalarTolerance::Kind::Normal;
    t.mean = v[0];
    t.sigma = v[1];
  } else {
    const YAML::Node list = m.node("bins");
    if (!list.IsSequence() || list.size() == 0)
      return s.ctx.error(list, "found " + describeYaml(list) + " for 'bins', expected a list of {lm: [lo, hi], share}");
    t.kind = ScalarTolerance::Kind::Bins;
    std::vector<bool> given;
    for (const auto& item : list) {
      bool g = false;
      LAMPYRIS_ASSIGN_OR_RETURN(const auto b, loadFluxBin(s, item, g));
      t.bins.push_back(b);
      given.push_back(g);
    }
    LAMPYRIS_TRY(checkShares(s, list, t.bins, given));
  }
  return t;
}

// Four CIE 1931 (x, y) corners of a convex quadrilateral inside the chromaticity triangle.
Result<ChromaticityTolerance::Quad> loadQuad(LoadState& s, const YAML::Node& n) {
  const std::string expected = ", expected four corners [[x, y], [x, y], [x, y], [x, y]] of a convex quadrilateral";
  if (!n.IsSequence() || n.size() != 4) return s.ctx.error(n, "found " + describeYaml(n) + " for 'quad'" + expected);
  ChromaticityTolerance::Quad q{};
  for (size_t i = 0; i < 4; ++i) {
    if (!n[i].IsSequence() || n[i].size() != 2)
      return s.ctx.error(n[i], "found " + describeYaml(n[i]) + " as a corner of 'quad'" + expected);
    for (size_t c = 0; c < 2; ++c) {
      LAMPYRIS_ASSIGN_OR_RETURN(q[i][c], yamlNumber(n[i][c], s.ctx, "a quad corner"));
    }
    if (!(q[i][0] >= 0 && q[i][1] > 0 && q[i][0] + q[i][1] <= 1))
      return s.ctx.error(n[i], "found corner [" + number(q[i][0]) + ", " + number(q[i][1]) +
                                   "], expected a chromaticity with x ≥ 0, y > 0, x + y ≤ 1");
  }
  int sign = 0;
  for (size_t i = 0; i < 4; ++i) {  // every turn the same way: convex, corners in order
    const auto &a = q[i], &b = q[(i + 1) % 4], &c = q[(i + 2) % 4];
    const double cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
    const int turn = cross > 0 ? 1 : cross < 0 ? -1 : 0;
    if (turn == 0 || (sign != 0 && turn != sign))
      return s.ctx.error(n, "found a quad that is not convex or not in corner order" + expected);
    sign = turn;
  }
  return q;
}

// {quad: [...]} | {bins: [{quad: [...], share}, ...]}.
Result<ChromaticityTolerance> loadChromaticityTolerance(LoadState& s, const YAML::Node& n) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'chromaticity'", {"quad", "bins"}));
  ChromaticityTolerance t;
  if (m.has("quad")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const auto q, loadQuad(s, m.node("quad")));
    t.bins.push_back({q, 1});
    m.finish();
    return t;
  }
  if (!m.has("bins")) return s.ctx.error(n, "found 'chromaticity' without quad or bins, expected one of them");
  const YAML::Node list = m.node("bins");
  if (!list.IsSequence() || list.size() == 0)
    return s.ctx.error(list, "found " + describeYaml(list) + " for 'bins', expected a list of {quad: [...], share}");
  std::vector<bool> given;
  for (const auto& item : list) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto b, YamlMap::from(item, s.ctx, "a colour bin", {"quad", "share"}));
    LAMPYRIS_ASSIGN_OR_RETURN(const auto q, loadQuad(s, b.node("quad")));
    t.bins.push_back({q, 1});
    given.push_back(b.has("share"));
    if (given.back()) {
      LAMPYRIS_ASSIGN_OR_RETURN(t.bins.back().share, loadShare(s, b));
    }
    b.finish();
  }
  LAMPYRIS_TRY(checkShares(s, list, t.bins, given));
  m.finish();
  return t;
}

// `axes: [x, y, ...]`: which of the `allowed` axes move (each once, at least one).
Status loadAxes(LoadState& s, YamlMap& m, const std::string& allowed, std::array<bool, 3>& axes) {
  axes = {false, false, false};
  for (size_t i = 0; i < 3; ++i) axes[i] = i < allowed.size();
  if (!m.has("axes")) return {};
  LAMPYRIS_ASSIGN_OR_RETURN(const auto names, m.strings("axes"));
  axes = {false, false, false};
  const std::string expected = ", expected a list of distinct axes out of [" + allowed.substr(0, 1) +
                               (allowed.size() > 1 ? ", " + allowed.substr(1, 1) : "") +
                               (allowed.size() > 2 ? ", " + allowed.substr(2, 1) : "") + "]";
  for (const auto& n : names) {
    const size_t i = n.size() == 1 ? allowed.find(n[0]) : std::string::npos;
    if (i == std::string::npos || axes[i]) return s.ctx.error(m.node("axes"), "found axis '" + n + "'" + expected);
    axes[i] = true;
  }
  if (names.empty()) return s.ctx.error(m.node("axes"), "found no axis" + expected);
  return {};
}

// {normal_sigma: σ} | {uniform: [lo, hi]}, and optional `axes`: one distribution for each
// moving axis, in `unit`, every draw within ±limit (a small move, not a redesign).
Result<AxisTolerance> loadAxisTolerance(LoadState& s, const YAML::Node& n, const std::string& what,
                                        const std::string& unit, double limit, const std::string& allowed = "xyz") {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'" + what + "'", {"normal_sigma", "uniform", "axes"}));
  if (m.has("normal_sigma") == m.has("uniform"))
    return s.ctx.error(n, "found " + std::string(m.has("uniform") ? "both" : "neither") +
                              " of normal_sigma and uniform in '" + what + "', expected one of them");
  AxisTolerance t;
  LAMPYRIS_TRY(loadAxes(s, m, allowed, t.axes));
  ScalarTolerance& d = t.perAxis;
  if (m.has("normal_sigma")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const double sigma, m.number("normal_sigma"));
    if (!(sigma > 0 && 4 * sigma <= limit))
      return s.ctx.error(m.node("normal_sigma"), "found normal_sigma " + number(sigma) + ", expected a sigma in (0, " +
                                                     number(limit / 4) + "] " + unit + " (4 sigma within ±" +
                                                     number(limit) + ")");
    d.kind = ScalarTolerance::Kind::Normal;
    d.sigma = sigma;
    return t;
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const auto v, m.numbers("uniform", 2));
  if (!(v[1] > v[0] && v[0] >= -limit && v[1] <= limit))
    return s.ctx.error(m.node("uniform"), "found uniform [" + number(v[0]) + ", " + number(v[1]) +
                                              "], expected [lo, hi] " + unit + " with −" + number(limit) +
                                              " ≤ lo < hi ≤ " + number(limit));
  d.kind = ScalarTolerance::Kind::Uniform;
  d.lo = v[0];
  d.hi = v[1];
  return t;
}

// {uniform: [lo, hi]} | {normal: [mean, sigma]}: a reflectance or transmittance in [0, 1].
Result<ScalarTolerance> loadFactorTolerance(LoadState& s, const YAML::Node& n, const std::string& what) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'" + what + "'", {"uniform", "normal"}));
  if (m.self().size() != 1)
    return s.ctx.error(
        n, "found " + std::to_string(m.self().size()) + " keys in '" + what + "', expected one of uniform, normal");
  ScalarTolerance t;
  const char* key = m.has("uniform") ? "uniform" : "normal";
  LAMPYRIS_ASSIGN_OR_RETURN(const auto v, m.numbers(key, 2));
  if (m.has("uniform")) {
    if (!(v[0] >= 0 && v[1] > v[0] && v[1] <= 1))
      return s.ctx.error(m.node(key), "found uniform [" + number(v[0]) + ", " + number(v[1]) +
                                          "], expected [lo, hi] with 0 ≤ lo < hi ≤ 1");
    t.kind = ScalarTolerance::Kind::Uniform;
    t.lo = v[0];
    t.hi = v[1];
  } else {
    if (!(v[1] > 0 && v[0] - 3 * v[1] >= 0 && v[0] + 3 * v[1] <= 1))
      return s.ctx.error(m.node(key), "found normal [" + number(v[0]) + ", " + number(v[1]) +
                                          "], expected [mean, sigma] with 0 ≤ mean − 3·sigma and mean + 3·sigma ≤ 1");
    t.kind = ScalarTolerance::Kind::Normal;
    t.mean = v[0];
    t.sigma = v[1];
  }
  return t;
}

Result<MaterialTolerance> loadMaterialTolerance(LoadState& s, const YAML::Node& key, const YAML::Node& n) {
  MaterialTolerance t;
  t.material = key.Scalar();
  const auto it = s.materialIndex.find(t.material);
  if (it == s.materialIndex.end()) {
    std::string names;
    for (const auto& [name, i] : s.materialIndex) names += (names.empty() ? "" : ", ") + name;
    return s.ctx.error(
        key, "found tolerances for material '" + t.material + "', expected a material of the scene (" + names + ")");
  }
  t.materialIndex = it->second;
  const Material& mat = *s.scene.materials[t.materialIndex];
  const std::string what = "the tolerances of material '" + t.material + "'";
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, what, {"reflectance", "transmittance"}));
  if (m.has("reflectance")) {
    if (mat.type != "lambert" && mat.type != "mirror" && mat.type != "ggx")
      return s.ctx.error(m.node("reflectance"), "found a reflectance tolerance on material '" + t.material +
                                                    "' of type " + mat.type +
                                                    ", expected one of type lambert, mirror or ggx");
    LAMPYRIS_ASSIGN_OR_RETURN(t.reflectance, loadFactorTolerance(s, m.node("reflectance"), "reflectance"));
  }
  if (m.has("transmittance")) {
    if (mat.type != "lambert" || !mat.parameters.transmittance)
      return s.ctx.error(m.node("transmittance"), "found a transmittance tolerance on material '" + t.material +
                                                      "', expected a lambert diffuser (a lambert material with a "
                                                      "transmittance)");
    LAMPYRIS_ASSIGN_OR_RETURN(t.transmittance, loadFactorTolerance(s, m.node("transmittance"), "transmittance"));
  }
  if (!t.reflectance && !t.transmittance)
    return s.ctx.error(n, "found no tolerance in " + what + ", expected reflectance or transmittance");
  m.finish();
  return t;
}

Result<PartTolerance> loadPartTolerance(LoadState& s, const YAML::Node& key, const YAML::Node& n) {
  PartTolerance t;
  t.pattern = key.Scalar();
  for (size_t i = 0; i < s.scene.parts.size(); ++i)
    if (fnmatch(t.pattern.c_str(), s.scene.parts[i].name.c_str(), 0) == 0) t.parts.push_back(i);
  if (t.parts.empty()) {
    std::string names;
    for (size_t i = 0; i < s.scene.parts.size() && i < 12; ++i) names += (i ? ", " : "") + s.scene.parts[i].name;
    if (s.scene.parts.size() > 12) names += ", …";
    return s.ctx.error(key, "found tolerances for parts '" + t.pattern +
                                "', expected a name or glob matching a part (" +
                                (names.empty() ? "the scene has no parts" : names) + ")");
  }
  const std::string what = "the tolerances of parts '" + t.pattern + "'";
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, what, {"translate_mm", "rotate_deg"}));
  if (m.has("translate_mm")) {
    LAMPYRIS_ASSIGN_OR_RETURN(t.translateMm, loadAxisTolerance(s, m.node("translate_mm"), "translate_mm", "mm", 10));
  }
  if (m.has("rotate_deg")) {
    LAMPYRIS_ASSIGN_OR_RETURN(t.rotateDeg, loadAxisTolerance(s, m.node("rotate_deg"), "rotate_deg", "deg", 10));
  }
  if (!t.translateMm && !t.rotateDeg)
    return s.ctx.error(n, "found no tolerance in " + what + ", expected translate_mm or rotate_deg");
  m.finish();
  return t;
}

// A dictionary NAME: {...} under `tolerances`, each entry loaded by `load`.
template <typename T, typename Load>
Status loadNamed(LoadState& s, YamlMap& m, const char* key, std::vector<T>& out, Load load) {
  if (!m.has(key)) return {};
  const YAML::Node list = m.node(key);
  LAMPYRIS_TRY(yamlDictionary(list, s.ctx, std::string("'") + key + "' of 'tolerances'"));
  for (const auto& kv : list) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto t, load(s, kv.first, kv.second));
    out.push_back(std::move(t));
  }
  return {};
}

Result<SourceTolerance> loadSourceTolerance(LoadState& s, const YAML::Node& key, const YAML::Node& n) {
  SourceTolerance t;
  t.source = key.Scalar();
  const auto& sources = s.scene.sources;
  auto it = std::find_if(sources.begin(), sources.end(), [&](const Source& src) { return src.name == t.source; });
  if (it == sources.end()) {
    std::string names;
    for (const auto& src : sources) names += (names.empty() ? "" : ", ") + src.name;
    return s.ctx.error(
        key, "found tolerances for source '" + t.source + "', expected a source of the scene (" + names + ")");
  }
  t.sourceIndex = size_t(it - sources.begin());
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "the tolerances of source '" + t.source + "'",
                                                  {"flux_lm", "chromaticity", "position_mm", "tilt_deg"}));
  if (m.has("flux_lm")) {
    LAMPYRIS_ASSIGN_OR_RETURN(t.fluxLm, loadFluxTolerance(s, m.node("flux_lm")));
    t.hasFlux = true;
  }
  if (m.has("chromaticity")) {
    LAMPYRIS_ASSIGN_OR_RETURN(t.chromaticity, loadChromaticityTolerance(s, m.node("chromaticity")));
    t.hasChromaticity = true;
  }
  if (m.has("position_mm")) {
    LAMPYRIS_ASSIGN_OR_RETURN(t.positionMm, loadAxisTolerance(s, m.node("position_mm"), "position_mm", "mm", 10));
  }
  if (m.has("tilt_deg")) {
    LAMPYRIS_ASSIGN_OR_RETURN(t.tiltDeg, loadAxisTolerance(s, m.node("tilt_deg"), "tilt_deg", "deg", 10, "xy"));
  }
  m.finish();
  return t;
}

}  // namespace

Status loadTolerances(LoadState& s, const YAML::Node& node) {
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto m, YamlMap::from(node, s.ctx, "'tolerances'", {"samples", "seed", "sources", "materials", "parts"}));
  Tolerances t;
  LAMPYRIS_ASSIGN_OR_RETURN(t.samples, m.integer("samples", 1000));
  if (t.samples < 1 || t.samples > 100'000'000)
    return s.ctx.error(m.node("samples"),
                       "found samples " + std::to_string(t.samples) + ", expected a whole number 1 … 100000000");
  LAMPYRIS_ASSIGN_OR_RETURN(const long seed, m.integer("seed", 1));
  if (seed < 0) return s.ctx.error(m.node("seed"), "found seed " + std::to_string(seed) + ", expected ≥ 0");
  t.seed = uint64_t(seed);
  LAMPYRIS_TRY(loadNamed(s, m, "sources", t.sources, loadSourceTolerance));
  LAMPYRIS_TRY(loadNamed(s, m, "materials", t.materials, loadMaterialTolerance));
  LAMPYRIS_TRY(loadNamed(s, m, "parts", t.parts, loadPartTolerance));
  m.finish();
  s.scene.tolerances = std::move(t);
  return {};
}

}  // namespace lampyris::detail
