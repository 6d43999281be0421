#include "lampyris/trace/receivers/receiver_camera_pass.h"

#include <algorithm>
#include <span>

#include "images/image_pass.h"

namespace lampyris {

namespace {
// Receivers' stream salts lie past any image's (an image's salt is its index): their camera
// passes' kReceiverSalt + r, their shared photons' kReceiverSalt − 1.
constexpr uint64_t kReceiverSalt = uint64_t(1) << 32;
}  // namespace

// One receiver: its camera pass and pilot.
struct ReceiverCameraPasses::State {
  ReceiverSet cell;  // the receiver alone, for its plan's and camera's sake
  ImageOptions options;
  ImagePlan plan;
  ImageCamera camera;
  image_pass::PassRunner runner;  // holds the three above
  State(const Scene& s, const EmbreeScene& e, const IlluminanceReceiver& r, ImageOptions o)
      : cell({r}),
        options(std::move(o)),
        plan(planReceiver(s, r, options.samplesPerPixel, options.photonsPerPass)),
        camera(ImageCamera::forReceiver(r, plan.samplesPerPixel)),
        runner(s, e, camera, options, plan) {}
};

// The photon pass all receivers share: a runner of its own streams and guides (its camera, the
// first receiver's, is not used), binning for the whole set.
struct ReceiverCameraPasses::Photons {
  ImageOptions options;
  image_pass::PassRunner runner;
  Photons(const Scene& s, const EmbreeScene& e, const State& first, ImageOptions o)
      : options(std::move(o)), runner(s, e, first.camera, options, first.plan) {}
};

ReceiverCameraPasses::ReceiverCameraPasses(const Scene& scene, const EmbreeScene& embree, const ReceiverSet& receivers,
                                           ImageOptions options)
    : receivers_(receivers) {
  const size_t cells = size_t(DirectionGuide::kCells);
  std::vector<double> usefulness;
  for (size_t r = 0; r < receivers.size(); ++r) {
    if (receivers.binned(r)) continue;
    ImageOptions own = options;
    own.streamSalt = kReceiverSalt + r;
    states_.push_back(std::make_unique<State>(scene, embree, receivers.receiver(r), own));
    receiverOf_.push_back(r);
    image_pass::PassRunner& runner = states_.back()->runner;
    runner.runPilot();
    if (!runner.samples.perPixel.empty())
      states_.back()->plan.notes.push_back(
          image_pass::allocationNote("receiver '" + receivers.receiver(r).name + "'", runner));
    usefulness.resize(runner.pilotUsefulness.size(), 0.0);
    for (size_t i = 0; i < runner.pilotUsefulness.size(); ++i) usefulness[i] += runner.pilotUsefulness[i];
  }
  if (states_.empty()) return;
  options.streamSalt = kReceiverSalt - 1;
  photons_ = std::make_unique<Photons>(scene, embree, *states_.front(), options);
  image_pass::PassRunner& shared = photons_->runner;
  shared.receivers = &receivers_;
  for (size_t l = 0; l < shared.lights.size() && !usefulness.empty(); ++l) {
    shared.guides.emplace_back(std::span<const double>(usefulness).subspan(l * cells, cells), image_pass::kGuideFloor);
    photonNotes_.push_back(image_pass::guideNote("bidirectional receivers", shared.lights.light(l), shared.guides[l],
                                                 options.photonsPerPass));
  }
}

ReceiverCameraPasses::~ReceiverCameraPasses() = default;

// Each receiver's camera pass, its points' pixels made the set's flat cells; then the shared
// photons, in groups of at most the visibility-point cap (any group gathers a whole pass).
long ReceiverCameraPasses::trace(long pass, std::vector<XYZ>& lux) {
  std::vector<VisibilityPoint> points;
  for (size_t k = 0; k < states_.size(); ++k) {
    const size_t r = receiverOf_[k], first = receivers_.firstCell(r);
    std::vector<XYZ> own(receivers_.cellsOf(r));
    const size_t before = points.size();
    states_[k]->runner.traceCamera(pass, own, points);
    for (size_t i = before; i < points.size(); ++i) points[i].pixel += uint32_t(first);
    for (size_t i = 0; i < own.size(); ++i) lux[first + i] += own[i];
  }
  image_pass::PassRunner& shared = photons_->runner;
  const size_t cap = size_t(std::max(1L, shared.opt.maxVisibilityPoints));
  if (points.size() <= cap) return shared.gather(pass, points, true, lux);
  long traced = 0;
  for (size_t at = 0; at < points.size(); at += cap) {
    const std::vector<VisibilityPoint> group(points.begin() + std::ptrdiff_t(at),
                                             points.begin() + std::ptrdiff_t(std::min(at + cap, points.size())));
    traced += shared.gather(pass, group, at == 0, lux);
  }
  return traced;
}

const ImagePlan* ReceiverCameraPasses::plan(size_t r) const {
  for (size_t k = 0; k < states_.size(); ++k)
    if (receiverOf_[k] == r) return &states_[k]->plan;
  return nullptr;
}

const std::vector<uint16_t>& ReceiverCameraPasses::samplesPerCell(size_t r) const {
  static const std::vector<uint16_t> kNone;
  for (size_t k = 0; k < states_.size(); ++k)
    if (receiverOf_[k] == r) return states_[k]->runner.samples.perPixel;
  return kNone;
}

}  // namespace lampyris
