#pragma once
// The stray-light path classes of a stage in one checkpoint beside the stage's own
// (checkpoint_paths_<stage>.lampyris, the numbers checkpoint of checkpoint.h): per detector the
// length of its PathClassAccumulator state, then the state. Written after every round with the
// stage's tallies; --resume restores them, refusing a file at another pass than the stage.
#include <string>
#include <vector>

#include "lampyris/run/checkpoint.h"
#include "lampyris/trace/path/path_class.h"

namespace lampyris::app {

// checkpoint_paths_<stage>.lampyris in `outDir`, and its key (`pixels`: the detectors).
std::string pathClassCheckpointPath(const std::string& outDir, const std::string& stage);
ImageCheckpointKey pathClassCheckpointKey(const std::string& stage, size_t detectors, uint64_t sceneHash, uint64_t seed,
                                          long photonsPerPass);

Status writePathClassCheckpoint(const std::string& path, const ImageCheckpointKey& key,
                                const std::vector<const PathClassAccumulator*>& detectors);
// Rank 0 reads the file, every rank restores; each detector must then hold `passes` passes.
Status restorePathClasses(const std::string& path, const ImageCheckpointKey& key,
                          const std::vector<PathClassAccumulator*>& detectors, long passes);

}  // namespace lampyris::app
