#include <algorithm>
#include <cassert>

#include "lampyris/core/text.h"
#include "lampyris/yaml/yaml_reader.h"

namespace lampyris {

Result<YamlMap> YamlMap::from(const YAML::Node& node, YamlContext& ctx, const std::string& what, YamlKeys keys) {
  if (!node.IsDefined() || !node.IsMap())
    return ctx.error(node, "found " + describeYaml(node) + " for " + what + ", expected a mapping");
  for (const auto& kv : node) {
    const bool valid = kv.first.IsScalar() && std::find(keys.begin(), keys.end(), kv.first.Scalar()) != keys.end();
    if (!valid) ctx.addUnknown(kv.first, keys);
  }
  return YamlMap(node, ctx, std::move(keys));
}

void YamlMap::mark(std::string_view key) {
  // Reading a key the mapping does not declare is a bug of the reader, not of the file.
  assert(std::find(valid_.begin(), valid_.end(), key) != valid_.end());
  read_.emplace(key);
}

YAML::Node YamlMap::at(std::string_view key) const {
  const YAML::Node& n = node_;  // const: a lookup never inserts
  return n[std::string(key)];
}

bool YamlMap::has(std::string_view key) const { return bool(at(key)); }

YAML::Node YamlMap::node(std::string_view key) {
  mark(key);
  return at(key);
}

YAML::Mark YamlMap::keyMark(std::string_view key) const {
  for (const auto& kv : node_)
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.first.Mark();
  return node_.Mark();
}

Result<YAML::Node> YamlMap::required(std::string_view key) {
  YAML::Node n = node(key);
  if (!n) return ctx_->error(node_, "missing key '" + std::string(key) + "'");
  return n;
}

Result<YamlMap> YamlMap::map(std::string_view key, YamlKeys keys) {
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node n, required(key));
  return atKeyIfEmpty(key, from(n, *ctx_, "'" + std::string(key) + "'", std::move(keys)));
}

Result<double> YamlMap::number(std::string_view key) {
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node n, required(key));
  return atKeyIfEmpty(key, yamlNumber(n, *ctx_, "'" + std::string(key) + "'"));
}

Result<double> YamlMap::number(std::string_view key, double fallback) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  return number(key);
}

Result<double> YamlMap::positive(std::string_view key) {
  auto v = number(key);
  if (v && !(*v > 0))
    return ctx_->error(at(key),
                       "found '" + std::string(key) + "' = " + at(key).Scalar() + ", expected a positive number");
  return v;
}

Result<double> YamlMap::nonNegative(std::string_view key, std::optional<double> fallback) {
  if (!has(key) && fallback) {
    mark(key);
    return *fallback;
  }
  auto v = number(key);
  if (v && *v < 0)
    return ctx_->error(at(key),
                       "found negative '" + std::string(key) + "' = " + at(key).Scalar() + ", expected a number ≥ 0");
  return v;
}

Result<std::string> YamlMap::string(std::string_view key) {
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node n, required(key));
  return atKeyIfEmpty(key, yamlText(n, *ctx_, "'" + std::string(key) + "'"));
}

Result<std::string> YamlMap::string(std::string_view key, const std::string& fallback) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  return string(key);
}

Result<std::vector<std::string>> YamlMap::strings(std::string_view key) {
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node n, required(key));
  return atKeyIfEmpty(key, yamlTextList(n, *ctx_, "'" + std::string(key) + "'"));
}

Result<Vec3d> YamlMap::vec3(std::string_view key) {
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node n, required(key));
  return atKeyIfEmpty(key, yamlVec3(n, *ctx_, "'" + std::string(key) + "'"));
}

Result<Vec3d> YamlMap::vec3(std::string_view key, const Vec3d& fallback) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  return vec3(key);
}

Result<std::vector<double>> YamlMap::numbers(std::string_view key, size_t count) {
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node n, required(key));
  const std::string what = "'" + std::string(key) + "'";
  if (!n.IsSequence() || n.size() != count)
    return atKeyIfEmpty(key, Result<std::vector<double>>(ctx_->error(n, "found " + describeYaml(n) + " for " + what +
                                                                            ", expected a list of " +
                                                                            std::to_string(count) + " numbers")));
  std::vector<double> out;
  for (size_t i = 0; i < count; ++i) {
    LAMPYRIS_ASSIGN_OR_RETURN(const double v, yamlNumber(n[i], *ctx_, what));
    out.push_back(v);
  }
  return out;
}

Result<bool> YamlMap::boolean(std::string_view key, bool fallback) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  const YAML::Node n = node(key);
  const std::string s = n.IsScalar() ? toLower(n.Scalar()) : "";
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  return atKeyIfEmpty(key, Result<bool>(ctx_->error(n, "found " + describeYaml(n) + " for '" + std::string(key) +
                                                           "', expected true or false")));
}

Result<long> YamlMap::integer(std::string_view key, long fallback) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  const YAML::Node n = node(key);
  const auto v = n.IsScalar() ? parseInt(n.Scalar()) : std::nullopt;
  if (!v)
    return atKeyIfEmpty(key, Result<long>(ctx_->error(n, "found " + describeYaml(n) + " for '" + std::string(key) +
                                                             "', expected a whole number")));
  return *v;
}

void YamlMap::finish() {
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) continue;  // already unknown
    const std::string k = kv.first.Scalar();
    const bool valid = std::find(valid_.begin(), valid_.end(), k) != valid_.end();
    if (valid && !read_.count(k)) ctx_->addUnused(kv.first);
  }
}

}  // namespace lampyris
