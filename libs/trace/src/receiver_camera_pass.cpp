#include "lampyris/trace/receiver_camera_pass.h"

#include "image_pass.h"

namespace lampyris {

namespace {
// Receivers' stream salts lie past any image's (an image's salt is its index).
constexpr uint64_t kReceiverSalt = uint64_t(1) << 32;
}  // namespace

struct ReceiverCameraPass::State {
  ReceiverSet cells;
  ImageOptions options;
  ImagePlan plan;
  ImageCamera camera;
  image_pass::PassRunner runner;  // holds the three above
  State(const Scene& s, const EmbreeScene& e, const IlluminanceReceiver& r, ImageOptions o)
      : cells({r}),
        options(std::move(o)),
        plan(planReceiver(s, r, options.samplesPerPixel, options.photonsPerPass)),
        camera(ImageCamera::forReceiver(r, plan.samplesPerPixel)),
        runner(s, e, camera, options, plan) {}
};

ReceiverCameraPass::ReceiverCameraPass(const Scene& scene, const EmbreeScene& embree,
                                       const IlluminanceReceiver& receiver, size_t index, ImageOptions options) {
  options.streamSalt = kReceiverSalt + index;
  state_ = std::make_unique<State>(scene, embree, receiver, std::move(options));
  image_pass::PassRunner& runner = state_->runner;
  runner.receivers = &state_->cells;
  runner.runPilot();
  const std::string who = "receiver '" + receiver.name + "'";
  for (size_t l = 0; l < runner.guides.size(); ++l)
    state_->plan.notes.push_back(
        image_pass::guideNote(who, runner.lights.light(l), runner.guides[l], state_->options.photonsPerPass));
  if (!runner.samples.perPixel.empty()) state_->plan.notes.push_back(image_pass::allocationNote(who, runner));
}

ReceiverCameraPass::~ReceiverCameraPass() = default;

long ReceiverCameraPass::trace(long pass, std::vector<XYZ>& lux) { return state_->runner.run(pass, lux); }

const ImagePlan& ReceiverCameraPass::plan() const { return state_->plan; }

const std::vector<uint16_t>& ReceiverCameraPass::samplesPerCell() const { return state_->runner.samples.perPixel; }

}  // namespace lampyris
