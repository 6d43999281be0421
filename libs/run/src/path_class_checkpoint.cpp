#include "path_class_checkpoint.h"

#include <filesystem>

#include "lampyris/run/mpi_world.h"
#include "lampyris/run/run_pipeline.h"

namespace lampyris::app {

std::string pathClassCheckpointPath(const std::string& outDir, const std::string& stage) {
  return (std::filesystem::path(outDir) / ("checkpoint_paths_" + stage + ".lampyris")).string();
}

ImageCheckpointKey pathClassCheckpointKey(const std::string& stage, size_t detectors, uint64_t sceneHash, uint64_t seed,
                                          long photonsPerPass) {
  return {sceneHash, seed, photonsPerPass, detectors, "path classes of " + stage};
}

Status writePathClassCheckpoint(const std::string& path, const ImageCheckpointKey& key,
                                const std::vector<const PathClassAccumulator*>& detectors) {
  std::vector<double> v;
  for (const PathClassAccumulator* a : detectors) {
    const std::vector<double> s = a->state();
    v.push_back(double(s.size()));
    v.insert(v.end(), s.begin(), s.end());
  }
  return writeNumbersCheckpoint(path, key, v);
}

Status restorePathClasses(const std::string& path, const ImageCheckpointKey& key,
                          const std::vector<PathClassAccumulator*>& detectors, long passes) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string bytes, readBytesOnRoot(path, MpiWorld::instance()));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::vector<double> v, parseNumbersCheckpoint(bytes, path, key));
  size_t at = 0;
  for (PathClassAccumulator* a : detectors) {
    const double n = at < v.size() ? v[at++] : -1;
    if (!(n >= 0 && n <= double(v.size() - at)) ||
        !a->restore(std::vector<double>(v.begin() + long(at), v.begin() + long(at + size_t(n)))) ||
        a->passes() != passes)
      return Error{path, 0, 0,
                   "path-class checkpoint damaged or at another pass, expected the tallies of the stage's checkpoint"};
    at += size_t(n);
  }
  return {};
}

}  // namespace lampyris::app
