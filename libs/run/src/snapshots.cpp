#include "snapshots.h"

#include <cstdio>
#include <filesystem>

#include "lampyris/core/text.h"
#include "lampyris/trace/output/image_preview.h"

namespace lampyris::app {

void SnapshotRecorder::afterPass(long passes, const std::vector<double>& meanY) {
  if (passes < next_) return;
  frames_.emplace_back(passes, meanY);
  while (next_ <= passes) next_ *= 2;
}

Status SnapshotRecorder::write(const ImageResult& final, const std::string& outDir) const {
  const auto dir = std::filesystem::path(outDir) / "snapshots";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir.string(), 0, 0, "cannot create the snapshot folder: " + ec.message()};
  const ImagePreview scale = previewOf(final);  // one scale for every frame
  ImageResult frame;
  frame.width = final.width;
  frame.height = final.height;
  auto writeFrame = [&](long passes, const std::vector<double>& Y) -> Status {
    char name[64];
    std::snprintf(name, sizeof name, "_pass_%06ld.png", passes);
    frame.Y = Y;
    LAMPYRIS_ASSIGN_OR_RETURN(auto png, luminanceView(frame, scale).png());
    return writeFileAtomically((dir / ("image_" + final.name + name)).string(), png);
  };
  for (const auto& [passes, Y] : frames_)
    if (passes != final.passes) LAMPYRIS_TRY(writeFrame(passes, Y));
  return writeFrame(final.passes, final.Y);
}

}  // namespace lampyris::app
