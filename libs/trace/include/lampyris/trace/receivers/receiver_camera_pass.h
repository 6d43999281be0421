#pragma once
// Bidirectional illuminance receivers: the images' machinery (image_pass: camera paths in blocks
// of rows, photons gathered at their visibility points, the pilot that guides the photons and
// spreads the paths, radius reduction) run on cameras whose pixels are the receivers' cells
// (ImageCamera::forReceiver). A receiver is observed as a white Lambertian surface laid on it,
// whose luminance L gives the illuminance E = π·L; the camera pass carries that π
// (camera_pass.h), so a pass gives lx per cell. Each receiver has its own camera pass, pilot and
// paths per cell; one photon pass a pass serves them all: gathered at all their visibility
// points, and binned where it reaches them through specular surfaces only (photon_gather.h). Its
// photons follow guides summed from the receivers' pilots. The illuminance estimate
// (illuminance.h) calls trace() in its passes; each pass draws from its own random streams, as an
// image's, so passes are bit-identical whoever traces them, and the pilots are the same on every
// process and every resume.
#include <memory>
#include <string>
#include <vector>

#include "lampyris/trace/images/image_plan.h"
#include "lampyris/trace/images/image_render.h"
#include "lampyris/trace/receivers/receiver_set.h"

namespace lampyris {

class ReceiverCameraPasses final {
 public:
  // The receivers of `receivers` it does not bin (ReceiverSet::binned); `options`: the scene's
  // image options (imageOptionsFromScene) with the run's seed and photons per pass. Runs the
  // pilots.
  ReceiverCameraPasses(const Scene& scene, const EmbreeScene& embree, const ReceiverSet& receivers,
                       ImageOptions options);
  ~ReceiverCameraPasses();
  ReceiverCameraPasses(const ReceiverCameraPasses&) = delete;
  ReceiverCameraPasses& operator=(const ReceiverCameraPasses&) = delete;
  [[nodiscard]] bool empty() const { return states_.empty(); }
  // Pass `pass`, lx per cell (XYZ), added to `lux` (one per cell of the receiver set, flat); the
  // binned receivers' cells are left alone. Returns the photons it traced.
  long trace(long pass, std::vector<XYZ>& lux);
  // Receiver r's plan (method, paths per cell, what its pilot found), null for a binned one.
  [[nodiscard]] const ImagePlan* plan(size_t r) const;
  // Receiver r's paths per cell in every pass (adaptive sampling); empty: its plan's
  // samplesPerPixel everywhere, or a binned receiver.
  [[nodiscard]] const std::vector<uint16_t>& samplesPerCell(size_t r) const;
  // For the run plan: how the shared photons are guided, one line per light.
  [[nodiscard]] const std::vector<std::string>& photonNotes() const { return photonNotes_; }

 private:
  struct State;
  struct Photons;
  const ReceiverSet& receivers_;
  std::vector<std::unique_ptr<State>> states_;  // one per bidirectional receiver, in the set's order
  std::vector<size_t> receiverOf_;              // states_[k] is receiver receiverOf_[k]'s
  std::unique_ptr<Photons> photons_;            // the shared photon pass
  std::vector<std::string> photonNotes_;
};

}  // namespace lampyris
