#pragma once
// `--snapshots`: an image's luminance as it converges, for watching a run. The mean image is
// kept after passes 1, 2, 4, 8, … (each doubling of the passes halves the variance) and after the
// last, and written when the image ends (also when interrupted) as false-colour PNGs on the
// final image's cd/m² scale, so the frames compare: OUT/snapshots/image_<name>_pass_<NNNNNN>.png.
#include <string>
#include <utility>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/trace/images/image_render.h"

namespace lampyris::app {

class SnapshotRecorder final {
 public:
  // After every round of the image (ImageOptions::afterPass): keeps meanY when `passes` reached
  // the next power of two.
  void afterPass(long passes, const std::vector<double>& meanY);
  // Writes the kept frames and the final image's into outDir/snapshots/.
  Status write(const ImageResult& final, const std::string& outDir) const;

 private:
  long next_ = 1;
  std::vector<std::pair<long, std::vector<double>>> frames_;
};

}  // namespace lampyris::app
