// functions: [{name, regulation: {...}, sources: {GLOB: factor}, d_lamps: [GLOB, GLOB]}]
// (shared DESIGN.md section 9): a lamp's functions from one trace.
#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "lampyris/core/text.h"
#include "loader_detail.h"

namespace lampyris::detail {

namespace {

bool validFunctionName(const std::string& n) {
  return !n.empty() && std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::string sourceNames(const std::vector<Source>& sources) {
  std::string names;
  for (size_t i = 0; i < sources.size() && i < 12; ++i) names += (i ? ", " : "") + sources[i].name;
  if (sources.size() > 12) names += ", …";
  return names;
}

// The scene sources a glob names, or an error at `key` listing the sources there are.
Result<std::vector<uint32_t>> sourcesMatching(LoadState& s, const YAML::Node& key, const std::string& what) {
  const std::string pattern = key.Scalar();
  std::vector<uint32_t> found;
  for (size_t i = 0; i < s.scene.sources.size(); ++i)
    if (fnmatch(pattern.c_str(), s.scene.sources[i].name.c_str(), 0) == 0) found.push_back(uint32_t(i));
  if (found.empty())
    return s.ctx.error(key, "found " + what + " '" + pattern + "', expected a name or glob matching a source (" +
                                sourceNames(s.scene.sources) + ")");
  return found;
}

// `sources: {GLOB: factor}`: each source's flux factor; a source two patterns name is an error
// (which factor was meant cannot be guessed), an unnamed one is off.
Result<std::vector<double>> loadFluxFactors(LoadState& s, const YAML::Node& n, const std::string& function) {
  const std::string what = "the sources of function '" + function + "'";
  LAMPYRIS_TRY(yamlDictionary(n, s.ctx, what));
  if (n.size() == 0) return s.ctx.error(n, "found no source in " + what + ", expected {GLOB: flux factor}");
  std::vector<double> factors(s.scene.sources.size(), 0.0);
  std::vector<std::string> by(s.scene.sources.size());
  for (const auto& kv : n) {
    LAMPYRIS_ASSIGN_OR_RETURN(const auto matched, sourcesMatching(s, kv.first, "a flux factor for sources"));
    LAMPYRIS_ASSIGN_OR_RETURN(const double f, yamlNumber(kv.second, s.ctx, "a flux factor"));
    if (!(f >= 0)) return s.ctx.error(kv.second, "found flux factor " + kv.second.Scalar() + ", expected a number ≥ 0");
    for (const uint32_t i : matched) {
      if (!by[i].empty())
        return s.ctx.error(kv.first, "found source '" + s.scene.sources[i].name + "' named by both '" + by[i] +
                                         "' and '" + kv.first.Scalar() + "' in " + what +
                                         ", expected each source in one pattern");
      by[i] = kv.first.Scalar();
      factors[i] = f;
    }
  }
  return factors;
}

// `d_lamps: [GLOB, GLOB]`: the two lamps of a "D" assembly, each among the function's sources.
Result<std::vector<LampFunction::DLamp>> loadDLamps(LoadState& s, const YAML::Node& n, const LampFunction& f) {
  if (!f.regulation.markedD)
    return s.ctx.error(n, "found 'd_lamps' in function '" + f.name +
                              "', expected it only with a regulation marked_d: true (a \"D\" lamp)");
  if (!n.IsSequence() || n.size() != 2)
    return s.ctx.error(n,
                       "found 'd_lamps' that is not a list of two globs, expected the sources of each of the "
                       "two lamps, e.g. [\"upper*\", \"lower*\"]");
  std::vector<LampFunction::DLamp> lamps;
  for (const auto& item : n) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto matched, sourcesMatching(s, item, "a \"D\" lamp of sources"));
    for (const uint32_t i : matched)
      if (f.fluxFactors[i] == 0)
        return s.ctx.error(item, "found source '" + s.scene.sources[i].name + "' in a \"D\" lamp of function '" +
                                     f.name + "', expected only sources the function lights");
    lamps.push_back({item.Scalar(), std::move(matched)});
  }
  for (const uint32_t i : lamps[0].sources)
    if (std::find(lamps[1].sources.begin(), lamps[1].sources.end(), i) != lamps[1].sources.end())
      return s.ctx.error(n, "found source '" + s.scene.sources[i].name +
                                "' in both \"D\" lamps, expected two lamps of their own sources");
  return lamps;
}

Result<LampFunction> loadFunction(LoadState& s, const YAML::Node& n) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m,
                            YamlMap::from(n, s.ctx, "a function", {"name", "regulation", "sources", "d_lamps"}));
  LampFunction f;
  f.line = n.Mark().line + 1;
  LAMPYRIS_ASSIGN_OR_RETURN(f.name, m.string("name"));
  if (!validFunctionName(f.name))
    return s.ctx.error(m.node("name"), "found function name '" + f.name +
                                           "', expected letters, digits, '_' or '-' (it names intensity_<name>.csv)");
  if (!m.has("regulation")) return s.ctx.error(n, "missing key 'regulation' in function '" + f.name + "'");
  LAMPYRIS_ASSIGN_OR_RETURN(f.regulation, loadRegulationRequest(s, m.node("regulation")));
  if (!m.has("sources")) return s.ctx.error(n, "missing key 'sources' in function '" + f.name + "'");
  LAMPYRIS_ASSIGN_OR_RETURN(f.fluxFactors, loadFluxFactors(s, m.node("sources"), f.name));
  if (std::all_of(f.fluxFactors.begin(), f.fluxFactors.end(), [](double v) { return v == 0; }))
    return s.ctx.error(m.node("sources"),
                       "found every source of function '" + f.name + "' at factor 0, expected at least one source lit");
  if (m.has("d_lamps")) {
    LAMPYRIS_ASSIGN_OR_RETURN(f.dLamps, loadDLamps(s, m.node("d_lamps"), f));
  }
  m.finish();
  return f;
}

}  // namespace

Status loadFunctions(LoadState& s, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0)
    return s.ctx.error(node, "found 'functions' that is not a list, expected a list of {name, regulation, sources}");
  if (!s.scene.intensity)
    return s.ctx.error(node,
                       "found 'functions' without detectors.intensity, expected an intensity grid to judge "
                       "each function on");
  std::set<std::string> names;
  for (const auto& item : node) {
    LAMPYRIS_ASSIGN_OR_RETURN(LampFunction f, loadFunction(s, item));
    if (!names.insert(f.name).second)
      return s.ctx.error(item, "found function '" + f.name + "' twice, expected each name once");
    s.scene.functions.push_back(std::move(f));
  }
  return {};
}

}  // namespace lampyris::detail
