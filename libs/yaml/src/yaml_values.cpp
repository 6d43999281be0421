// Scalars and lists read from single nodes, with "found X, expected Y" messages.
#include <cmath>

#include "lampyris/core/text.h"
#include "lampyris/yaml/yaml_reader.h"

namespace lampyris {

Result<double> yamlNumber(const YAML::Node& n, const YamlContext& ctx, const std::string& what) {
  if (!n.IsDefined() || !n.IsScalar())
    return ctx.error(n, "found " + describeYaml(n) + " for " + what + ", expected a number");
  const std::string s = n.Scalar();
  const std::optional<double> v = parseDouble(s);
  if (!v) {
    const std::string l = toLower(s);
    if (l == ".inf" || l == "+.inf" || l == "-.inf" || l == ".nan" || l == "nan" || l == "inf")
      return ctx.error(n, "found non-finite number '" + s + "' for " + what + ", expected a finite number");
    return ctx.error(n, "found '" + s + "' for " + what + ", expected a number");
  }
  if (!std::isfinite(*v))
    return ctx.error(n, "found non-finite number '" + s + "' for " + what + ", expected a finite number");
  return *v;
}

Result<Vec3d> yamlVec3(const YAML::Node& n, const YamlContext& ctx, const std::string& what) {
  if (!n.IsDefined() || !n.IsSequence() || n.size() != 3)
    return ctx.error(n, "found " + describeYaml(n) + " for " + what + ", expected a list of three numbers");
  Vec3d v;
  for (int i = 0; i < 3; ++i) {
    LAMPYRIS_ASSIGN_OR_RETURN(v[i], yamlNumber(n[size_t(i)], ctx, what));
  }
  return v;
}

Result<std::string> yamlText(const YAML::Node& n, const YamlContext& ctx, const std::string& what) {
  if (!n.IsDefined() || !n.IsScalar())
    return ctx.error(n, "found " + describeYaml(n) + " for " + what + ", expected text");
  return n.Scalar();
}

Result<std::vector<std::string>> yamlTextList(const YAML::Node& n, const YamlContext& ctx, const std::string& what) {
  if (!n.IsDefined() || !n.IsSequence())
    return ctx.error(n, "found " + describeYaml(n) + " for " + what + ", expected a list");
  std::vector<std::string> out;
  for (const auto& item : n) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto s, yamlText(item, ctx, what));
    out.push_back(std::move(s));
  }
  return out;
}

Status yamlDictionary(const YAML::Node& n, const YamlContext& ctx, const std::string& what) {
  if (!n.IsDefined() || !n.IsMap())
    return ctx.error(n, "found " + describeYaml(n) + " for " + what + ", expected a mapping");
  return {};
}

}  // namespace lampyris
