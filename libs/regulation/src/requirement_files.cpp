// Finding the requirement file of a (standard, function): every *.yaml of the folder whose
// `kind` is requirements, with its standard, aliases and functions.
#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>

#include "lampyris/core/text.h"
#include "tables.h"

namespace lampyris::regulation::detail {

namespace fs = std::filesystem;

bool sameName(const std::string& a, const std::string& b) { return toLower(a) == toLower(b); }

// The callers only read the nodes, so one parse serves every load.
Result<YAML::Node> loadTableFile(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string content, readWholeFile(path));
  static std::mutex mutex;
  static std::map<std::string, std::pair<std::string, YAML::Node>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(path);
  if (it != cache.end() && it->second.first == content) return it->second.second;
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node root, parseYaml(content, path));
  cache[path] = {content, root};
  return root;
}

const YamlKeys& requirementKeys() {
  static const YamlKeys keys{"kind",        "standard",        "standard_aliases", "functions",
                             "source",      "reference",       "sae_text",         "status",
                             "convention",  "figures",         "colour_file",      "point_rule",
                             "rounding",    "maximum_applies", "low_mount_rule",   "field_of_visibility",
                             "not_checked", "categories",      "point_classes",    "groups",
                             "ratios"};
  return keys;
}

const YamlKeys& categoryKeys() {
  static const YamlKeys keys{
      "category",        "colours", "cite",         "status",           "hv_min_cd",           "max_cd",
      "max_d_cd",        "maxima",  "distribution", "low_mount_points", "field_of_visibility", "minima_cd",
      "group_totals_cd", "night"};
  return keys;
}

namespace {

// What finding the file needs: standard, aliases, functions.
Status readIdentity(RequirementFile& f) {
  const YamlContext ctx(f.path);
  const YAML::Node& root = f.root;
  if (!root["standard"]) return ctx.error(root, "found no key 'standard', expected one");
  LAMPYRIS_ASSIGN_OR_RETURN(f.standard, yamlText(root["standard"], ctx, "standard"));
  f.standards.push_back(f.standard);
  if (const YAML::Node a = root["standard_aliases"]) {
    LAMPYRIS_ASSIGN_OR_RETURN(const auto aliases, yamlTextList(a, ctx, "standard_aliases"));
    f.standards.insert(f.standards.end(), aliases.begin(), aliases.end());
  }
  if (!root["functions"]) return ctx.error(root, "found no key 'functions', expected one");
  LAMPYRIS_ASSIGN_OR_RETURN(f.functions, yamlTextList(root["functions"], ctx, "functions"));
  return {};
}

}  // namespace

Result<std::vector<RequirementFile>> requirementFiles(const std::string& dir, const std::string& mustContain) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return makeError(dir, 0, "found no regulations directory, expected data/regulations (set LAMPYRIS_DATA_DIR)");
  std::vector<std::string> paths;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<RequirementFile> out;
  for (const auto& p : paths) {
    if (!mustContain.empty()) {
      LAMPYRIS_ASSIGN_OR_RETURN(const std::string text, readWholeFile(p));
      if (toLower(text).find(mustContain) == std::string::npos) continue;
    }
    LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node root, loadTableFile(p));
    if (!root.IsMap() || !root["kind"] || root["kind"].Scalar() != "requirements") continue;
    RequirementFile f{p, root, "", {}, {}};
    LAMPYRIS_TRY(readIdentity(f));
    out.push_back(std::move(f));
  }
  return out;
}

bool offers(const RequirementFile& f, const Request& r) {
  const bool st =
      std::any_of(f.standards.begin(), f.standards.end(), [&](const auto& s) { return sameName(s, r.standard); });
  const bool fn =
      std::any_of(f.functions.begin(), f.functions.end(), [&](const auto& s) { return sameName(s, r.function); });
  return st && fn;
}

}  // namespace lampyris::regulation::detail
