// The sample rear lamp's lit appearance (data/lamps/rear-lamp/lamp.yaml, image `hv`, its own
// trace settings: 2 % noise over lit pixels, 8 stratified adaptive samples per pixel, guided
// photons): image time to the noise target with every pass tracing photons_per_pass photons
// (the baseline, as before the photon balance) and with the plan's balance (photon_balance.h),
// in the same run, and their ratio. Prints a Markdown table.
#include <cstdio>
#include <ctime>
#include <string>

#include "lampyris/trace/images/image_render.h"

using namespace lampyris;

namespace {

double cpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

struct Timed {
  ImageResult image;
  double cpuSeconds = 0;
};

Result<Timed> render(const Scene& scene, const EmbreeScene& embree, long imagePhotonsPerPass) {
  ImageOptions o = imageOptionsFromScene(scene);
  o.imagePhotonsPerPass = imagePhotonsPerPass;
  const double cpu0 = cpuSeconds();
  LAMPYRIS_ASSIGN_OR_RETURN(ImageResult r, renderImage(scene, embree, scene.images[0], &*scene.intensity, o));
  return Timed{std::move(r), cpuSeconds() - cpu0};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : LAMPYRIS_SOURCE_DIR "/data/lamps/rear-lamp/lamp.yaml";
  auto scene = loadScene(path);
  if (!scene) return std::fprintf(stderr, "%s\n", scene.error().toString().c_str()), 2;
  if (scene->images.empty() || !scene->intensity)
    return std::fprintf(stderr, "%s: found no image and intensity frame, expected both\n", path.c_str()), 2;
  auto embree = EmbreeScene::build(*scene);
  if (!embree) return std::fprintf(stderr, "%s\n", embree.error().toString().c_str()), 2;
  std::printf("image '%s' of %s, target %.3g %% over lit pixels\n\n", scene->images[0].name.c_str(), path.c_str(),
              100 * scene->trace.targetNoise);
  std::printf(
      "| photons a pass | passes | noise | image wall s | image cpu s | stopped by |\n|---|---|---|---|---|---|\n");
  double wall[2] = {0, 0};
  const long fixed[2] = {scene->trace.photonsPerPass, 0};
  for (int k = 0; k < 2; ++k) {
    auto t = render(*scene, **embree, fixed[k]);
    if (!t) return std::fprintf(stderr, "%s\n", t.error().toString().c_str()), 2;
    const ImageResult& r = t->image;
    wall[k] = r.seconds;
    std::printf("| %ld (%s) | %ld | %.2f %% | %.1f | %.1f | %s |\n", r.photonsPerPass,
                k == 0 ? "photons_per_pass" : "the plan's balance", r.passes, 100 * r.noise, r.seconds, t->cpuSeconds,
                toString(r.reason).c_str());
  }
  std::printf("\nimage time, balanced / photons_per_pass every pass: %.3f\n", wall[1] / wall[0]);
  return 0;
}
