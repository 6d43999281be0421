#pragma once
// The optimiser's parameters (the scene's `optimize: vary`, DESIGN.md §8) as numbers of the
// scene file: each key names a section, an item by its name and a key path inside it
// ("sources.led1.flux_lm", "geometry.Cup.spread_deg", "materials.al.reflectance",
// "geometry.Guide.prisms.depth_mm"). A value is a number or a list of numbers (nested lists are
// read in order): it gives as many parameters, each with its range; tied keys share them.
// Designs are the file's YAML with those numbers replaced.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/scene/optimize_spec.h"

namespace lampyris::app {

struct DesignParameter {
  std::string name;  // "sources.led1.flux_lm[1]" (the index for a list's numbers)
  double low = 0, high = 0, start = 0;
  bool isFlux = false;  // a source's flux_lm: least_flux scales these together
};

class DesignParameters {
 public:
  // Checks every key against `root` (the scene file's YAML, from `scenePath`); errors name the
  // `vary` entry's line.
  static Result<DesignParameters> resolve(const YAML::Node& root, const OptimizeSpec& spec,
                                          const std::string& scenePath);

  [[nodiscard]] const std::vector<DesignParameter>& parameters() const { return parameters_; }
  [[nodiscard]] size_t size() const { return parameters_.size(); }
  // The file's YAML (a copy) with the parameters set to x (one per parameter).
  [[nodiscard]] YAML::Node apply(const std::vector<double>& x) const;
  // The start values (the file's), each within its range.
  [[nodiscard]] std::vector<double> start() const;

 private:
  struct Target {                   // one number in the file: a key's node, its index among the value's numbers
    std::vector<std::string> path;  // section, item name, key path
    size_t index = 0;
  };
  YAML::Node root_;
  std::vector<DesignParameter> parameters_;
  std::vector<std::vector<Target>> targets_;  // per parameter: every number it sets (tied keys)
};

}  // namespace lampyris::app
