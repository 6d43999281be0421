// On the sample lamp, the intensity from an orthographic image,
// I(d) = Σ L·A_pixel, equals the forward tracer's far-field intensity at the same (H, V)
// within their combined noise (|z| ≤ 3, both noises from the spread between passes).
#include <gtest/gtest.h>

#include <cmath>

#include "image_harness.h"

namespace lampyris {

TEST(ImageFarField, OrthographicImageIntensityEqualsForwardFarField) {
  auto scene = loadScene(std::string(LAMPYRIS_SOURCE_DIR) + "/data/samples/red-lens-cup/scene.yaml");
  ASSERT_TRUE(scene) << scene.error().toString();
  auto embree = EmbreeScene::build(*scene);
  ASSERT_TRUE(embree) << embree.error().toString();
  const IntensityDetector& det = *scene->intensity;

  FarFieldAccumulator acc(det);
  ForwardTracer tracer(*scene, **embree, acc);
  ProgressiveOptions fo;
  fo.photonsPerPass = 400000;
  fo.limits.minPasses = fo.limits.maxPasses = 12;
  fo.limits.targetNoise = 1e-9;
  fo.limits.maxSeconds = 1e9;
  fo.seed = 11;
  runForwardProgressive(tracer, acc, fo);
  const IntensityGrid grid = acc.result();

  // The forward bin is 1° wide and the beam not much wider, so the image side is averaged
  // over the same bin: an 8 x 8 midpoint grid of views, weighted by cos V (vertical_polar).
  struct View {
    double h, v;
  };
  const int sub = 8;
  for (const View view : {View{0, 0}, View{3, -2}, View{-12, 6}}) {
    const int ih = grid.h.binOf(view.h), iv = grid.v.binOf(view.v);
    double sumW = 0, sumI = 0, sumVar = 0;
    for (int a = 0; a < sub; ++a)
      for (int b = 0; b < sub; ++b) {
        ImageDetector img;
        img.name = "view";
        img.view = {grid.h.at(ih) + ((a + 0.5) / sub - 0.5) * grid.h.step,
                    grid.v.at(iv) + ((b + 0.5) / sub - 0.5) * grid.v.step};
        img.center = Vec3d{0, 0, 8};
        img.width = img.height = 56;
        img.pixelMm = 1.0;
        auto r = renderImage(*scene, **embree, img, &det,
                             testing::fixedPasses(ImageMethod::Auto, 8, 0, 1, 5 + uint64_t(a * sub + b)));
        ASSERT_TRUE(r) << r.error().toString();
        EXPECT_EQ(r->plan.method, ImageMethod::BackwardOnly) << "the lamp shows only specular surfaces and the die";
        const double w = std::cos(img.view.vDeg * 3.14159265358979 / 180);
        sumW += w;
        sumI += w * r->intensity.cd;
        sumVar += w * w * r->intensity.sigma * r->intensity.sigma;
      }
    const double image = sumI / sumW, imageSigma = std::sqrt(sumVar) / sumW;
    const double forward = grid.intensity(ih, iv), forwardSigma = grid.relNoise[grid.index(ih, iv)] * forward;
    const double z = (image - forward) / std::hypot(imageSigma, forwardSigma);
    std::printf("H %.0f V %.0f: image %.3f ± %.3f cd, forward %.3f ± %.3f cd, z = %.2f\n", view.h, view.v, image,
                imageSigma, forward, forwardSigma, z);
    EXPECT_LE(std::abs(z), 3.0);
    EXPECT_LT(imageSigma, 0.05 * image);
  }
}

}  // namespace lampyris
