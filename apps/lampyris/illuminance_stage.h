#pragma once
// The illuminance receivers' stage of `lampyris run`: forward photons pass after pass (their own
// random streams) until the receivers' noise target, the time share or an interrupt, shared out
// over MPI ranks as the far field is. After every round each receiver's tallies are checkpointed
// in checkpoint_illuminance_<name>.lampyris (the image checkpoint's format, keyed by the
// receiver's name and cell count); --resume continues from them.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lampyris/trace/embree_scene.h"
#include "lampyris/trace/illuminance.h"

namespace lampyris::app {

struct RunOptions;

struct IlluminanceStage {
  std::vector<IlluminanceMap> maps;  // in the scene's order
  DriverSummary summary;
  std::vector<long> segmentsPerRank;  // rank 0's copy
};

Result<IlluminanceStage> traceIlluminance(const Scene& scene, const RunOptions& options, const EmbreeScene& embree,
                                          uint64_t sceneHash, double maxSeconds,
                                          const std::function<void(const DriverProgress&)>& progress,
                                          const std::function<bool()>& interrupted);

}  // namespace lampyris::app
