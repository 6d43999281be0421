// Resolving `vary` keys in the scene's YAML and writing designs into a copy of it.
#include "lampyris/run/design_parameters.h"

#include <algorithm>
#include <sstream>

#include <cstdio>

namespace lampyris::app {

namespace {

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  return parts;
}

// The item named `name` of a section: a list item with that `name:` (sources, geometry) or a
// map entry (materials). A null node when there is none.
YAML::Node itemOf(const YAML::Node& section, const std::string& name) {
  if (section.IsMap()) return section[name];
  if (section.IsSequence())
    for (size_t i = 0; i < section.size(); ++i)
      if (section[i].IsMap() && section[i]["name"] && section[i]["name"].Scalar() == name) return section[i];
  return YAML::Node(YAML::NodeType::Undefined);
}

// The node a path names, Undefined when absent. Never inserts into `root`.
YAML::Node nodeAt(const YAML::Node& root, const std::vector<std::string>& path) {
  const YAML::Node section = root[path[0]];
  if (!section) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node n = itemOf(section, path[1]);
  for (size_t i = 2; n && i < path.size(); ++i) {
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& here = n;
    const YAML::Node next = here[path[i]];
    if (!next) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(next);
  }
  return n;
}

// The value's numbers in order (nested lists flattened); false when something is not a number.
bool numbersIn(const YAML::Node& n, std::vector<YAML::Node>& out) {
  if (n.IsScalar()) {
    double v = 0;
    if (!YAML::convert<double>::decode(n, v)) return false;
    out.push_back(n);
    return true;
  }
  if (!n.IsSequence() || n.size() == 0) return false;
  for (size_t i = 0; i < n.size(); ++i)
    if (!numbersIn(n[i], out)) return false;
  return true;
}

Error varyError(const std::string& scenePath, const OptimizeVary& v, const std::string& message) {
  return makeError(scenePath, v.line, message);
}

}  // namespace

Result<DesignParameters> DesignParameters::resolve(const YAML::Node& root, const OptimizeSpec& spec,
                                                   const std::string& scenePath) {
  DesignParameters d;
  d.root_ = YAML::Clone(root);
  for (const OptimizeVary& v : spec.vary) {
    size_t count = 0;
    std::vector<std::vector<Target>> perNumber;
    for (const std::string& key : v.keys) {
      const std::vector<std::string> path = splitKey(key);
      if (path.size() < 3 || (path[0] != "sources" && path[0] != "geometry" && path[0] != "materials"))
        return varyError(
            scenePath, v,
            "found key '" + key + "', expected sources|geometry|materials.NAME.KEY (a key of a named item)");
      std::vector<YAML::Node> numbers;
      const YAML::Node value = nodeAt(d.root_, path);
      if (!value)
        return varyError(scenePath, v, "found no '" + key + "' in the scene, expected it written with its start value");
      if (!numbersIn(value, numbers))
        return varyError(scenePath, v, "found '" + key + "' that is not a number or a list of numbers");
      if (count != 0 && numbers.size() != count)
        return varyError(scenePath, v, "found tied keys with different sizes, expected the same number of values");
      count = numbers.size();
      perNumber.resize(count);
      for (size_t i = 0; i < count; ++i) perNumber[i].push_back({path, i});
    }
    const bool oneRange = v.low.size() == 1;
    if (!oneRange && v.low.size() != count)
      return varyError(scenePath, v,
                       "found a range of " + std::to_string(v.low.size()) + " bounds for a value of " +
                           std::to_string(count) + " numbers, expected one range or one per number");
    for (size_t i = 0; i < count; ++i) {
      DesignParameter p;
      p.name = v.keys[0] + (count > 1 ? "[" + std::to_string(i) + "]" : "");
      p.low = v.low[oneRange ? 0 : i];
      p.high = v.high[oneRange ? 0 : i];
      std::vector<YAML::Node> numbers;
      numbersIn(nodeAt(d.root_, perNumber[i][0].path), numbers);
      p.start = std::clamp(numbers[i].as<double>(), p.low, p.high);
      const std::string& last = perNumber[i][0].path.back();
      p.isFlux = perNumber[i][0].path[0] == "sources" && last == "flux_lm";
      d.parameters_.push_back(p);
      d.targets_.push_back(perNumber[i]);
    }
  }
  return d;
}

YAML::Node DesignParameters::apply(const std::vector<double>& x) const {
  YAML::Node copy = YAML::Clone(root_);
  for (size_t p = 0; p < parameters_.size(); ++p)
    for (const Target& t : targets_[p]) {
      std::vector<YAML::Node> numbers;
      numbersIn(nodeAt(copy, t.path), numbers);
      char text[40];
      std::snprintf(text, sizeof text, "%.12g", x[p]);
      numbers[t.index] = std::string(text);
    }
  return copy;
}

std::vector<double> DesignParameters::start() const {
  std::vector<double> x;
  for (const DesignParameter& p : parameters_) x.push_back(p.start);
  return x;
}

}  // namespace lampyris::app
