#pragma once
// Checkpoints of a progressive run: the accumulated tallies after each finished pass, written
// atomically in the output folder. A resumed run continues at the next pass index, and since
// every photon's random numbers are keyed by its pass and index, it ends bit-identical to an
// uninterrupted run. The key refuses a checkpoint from another scene or other settings.
#include <string>
#include <string_view>

#include "lampyris/trace/far_field/far_field.h"
#include "lampyris/trace/images/image_render.h"

namespace lampyris::app {

struct CheckpointKey {
  uint64_t sceneHash = 0;
  uint64_t seed = 0;
  long photonsPerPass = 0;
  size_t bins = 0;
};

struct Checkpoint {
  FarFieldAccumulator::State far;
  EnergyBalance energy;
};

uint64_t fingerprint(std::string_view text);  // FNV-1a 64
Status writeCheckpoint(const std::string& path, const CheckpointKey& key, const FarFieldAccumulator::State& far,
                       const EnergyBalance& energy);
Result<Checkpoint> readCheckpoint(const std::string& path, const CheckpointKey& key);
// The same from the file's bytes (under MPI rank 0 reads the file and sends the bytes to all).
Result<Checkpoint> parseCheckpoint(const std::string& bytes, const std::string& path, const CheckpointKey& key);

// One image's checkpoint (checkpoint_image_<name>.lampyris): its key names the image and its
// pixel count besides the scene and settings.
struct ImageCheckpointKey {
  uint64_t sceneHash = 0, seed = 0;
  long photonsPerPass = 0;
  size_t pixels = 0;
  std::string image;
};
Status writeImageCheckpoint(const std::string& path, const ImageCheckpointKey& key, const ImageTallies& t);
Result<ImageTallies> parseImageCheckpoint(const std::string& bytes, const std::string& path,
                                          const ImageCheckpointKey& key);

// A stage's stray-light path classes (checkpoint_paths_<stage>.lampyris): numbers of any length
// (PathClassAccumulator::state of each detector), keyed as an image checkpoint (`pixels` the
// number of detectors, `image` the stage).
Status writeNumbersCheckpoint(const std::string& path, const ImageCheckpointKey& key, const std::vector<double>& v);
Result<std::vector<double>> parseNumbersCheckpoint(const std::string& bytes, const std::string& path,
                                                   const ImageCheckpointKey& key);

class MpiWorld;
// Rank 0 reads a file (a checkpoint) and sends its bytes, or why it could not, to every rank, so
// all resume from the same tallies or all fail with the same message (collective).
Result<std::string> readBytesOnRoot(const std::string& path, const MpiWorld& world);
// The far field's checkpoint, read on rank 0 and parsed on every rank.
Result<Checkpoint> readCheckpointOnRoot(const std::string& path, const CheckpointKey& key, const MpiWorld& world);

}  // namespace lampyris::app
