#pragma once
// What `lampyris optimize` writes (DESIGN.md §8) into DIR, each file whole or not at all:
// optimize.json (every evaluation and the best), best.yaml (the scene with the best parameters,
// its files pointed at from DIR), the best design's generated parts as <name>.step, its usual
// result files in DIR/best/ (intensity.csv/.ies/.ldt, run.json, report.json/.html), and
// report.html: the objective against the evaluation. optimize.json is written after every
// evaluation too, so an interrupted run resumes from it.
#include <string>
#include <vector>

#include "lampyris/run/optimizer.h"

namespace lampyris::app {

// optimize.json's text.
std::string optimizeJson(const OptimizeOutcome& outcome, const OptimizeSpec& spec, const std::string& scenePath);

// optimize.json alone (after each evaluation).
Status writeOptimizeProgress(const std::string& outDir, const OptimizeOutcome& outcome, const OptimizeSpec& spec,
                             const std::string& scenePath);

// Every file of a finished optimisation.
Status writeOptimizeFiles(const std::string& outDir, const OptimizeOutcome& outcome, const OptimizeSpec& spec,
                          const RunOptions& run);

// The evaluations of an interrupted run's optimize.json, to replay (OptimizeOptions::resumed):
// an error when the file's parameters are not those of `parameters`.
Result<std::vector<OptimizeEvaluation>> readOptimizeProgress(const std::string& outDir,
                                                             const std::vector<DesignParameter>& parameters);

}  // namespace lampyris::app
