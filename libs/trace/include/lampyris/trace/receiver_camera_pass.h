#pragma once
// A bidirectional illuminance receiver: the images' machinery (image_pass: camera paths in
// groups of rows, photons gathered at their visibility points, the pilot that guides the photons
// and spreads the paths, radius reduction) run on a camera whose pixels are the receiver's cells
// (ImageCamera::forReceiver). The receiver is observed as a white Lambertian surface laid on it,
// whose luminance L gives the illuminance E = π·L; the camera pass carries that π
// (camera_pass.h), so a pass gives lx per cell. What reaches the receiver through specular
// surfaces only is binned from the same photons (photon_gather.h). The illuminance estimate
// (illuminance.h) calls trace() in its passes; each pass draws from its own random streams, as an
// image's, so passes are bit-identical whoever traces them, and the pilot is the same on every
// process and every resume.
#include <memory>
#include <vector>

#include "lampyris/trace/image_plan.h"
#include "lampyris/trace/image_render.h"

namespace lampyris {

class ReceiverCameraPass final {
 public:
  // `options`: the scene's image options (imageOptionsFromScene) with the run's seed and photons
  // per pass; the receiver's streams are set apart from every image's by its `index`. Runs the
  // pilot.
  ReceiverCameraPass(const Scene& scene, const EmbreeScene& embree, const IlluminanceReceiver& receiver, size_t index,
                     ImageOptions options);
  ~ReceiverCameraPass();
  ReceiverCameraPass(const ReceiverCameraPass&) = delete;
  ReceiverCameraPass& operator=(const ReceiverCameraPass&) = delete;
  // Pass `pass`, lx per cell (XYZ), added to `lux` (one per cell, row-major from the top-left
  // cell); returns the photons it traced.
  long trace(long pass, std::vector<XYZ>& lux);
  // The method, the paths per cell and what the pilot found, one note a line.
  [[nodiscard]] const ImagePlan& plan() const;
  // The paths of each cell in every pass (adaptive sampling); empty: plan().samplesPerPixel
  // everywhere.
  [[nodiscard]] const std::vector<uint16_t>& samplesPerCell() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace lampyris
