#pragma once
// The scene's `optimize:` block (DESIGN.md §8), read by `lampyris optimize`: which keys of the
// file vary and over what range, the goal, the NLopt method, the evaluations and the limits of
// each. The keys are checked against the file by the optimiser (libs/run/design_parameters.h),
// which edits the file's YAML; the loader checks the block's form.
#include <string>
#include <vector>

namespace lampyris {

struct OptimizeVary {
  // "sources.led1.flux_lm", "geometry.Cup.spread_deg": a section, an item's name, the key path
  // inside it. Several keys are tied: one value for all.
  std::vector<std::string> keys;
  std::vector<double> low, high;  // one per number of the value (a pair: two)
  int line = 0;                   // 1-based, of the entry
};

enum class OptimizeGoal { LeastFlux, MostMargin, MostUniform };
std::string toString(OptimizeGoal g);  // "least_flux", "most_margin", "most_uniform"

struct OptimizeSpec {
  std::vector<OptimizeVary> vary;
  OptimizeGoal goal = OptimizeGoal::MostMargin;
  std::string image;              // most_uniform: the image whose lit-pixel uniformity rises, or
  std::string receiver;           // the illuminance receiver whose cells' min / max rises
  std::string method = "bobyqa";  // bobyqa | cobyla | neldermead
  int evaluations = 40;
  double targetNoise = 0.02, maxSeconds = 10;  // of each evaluation
  int line = 0;                                // 1-based, of `optimize:`
};

}  // namespace lampyris
