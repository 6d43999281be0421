// Stray-light path classes of an image (camera_pass.h, photon_gather.h): light that reaches a
// camera path is classed by every part it went through, the photon's side joined with the
// camera's read backward. How two sides join; and the physics: a white Lambertian plate (ρ = 0.8)
// under a glass slab (n = 1.5, no absorption), lit by the sun at 60° through the slab and seen
// through it by an orthographic camera looking straight down. Each interface reflects the
// unpolarised Fresnel R(θ) (the same inside at the matching angle), so with T = 1 − R the
// plate's luminance of one diffuse reflection is L₁ = ρ/π · Eₙ cos 60° · T(60°)², and the camera
// sees it times T(0°)² under the class "Slab → Plate → Slab", times R(60°)² more under the
// sunlight's ghost "Slab [T R R T] → Plate → Slab" and times R(0°)² more under the view's ghost
// "Slab → Plate → Slab [T R R T]": the two ghosts differ (R(60°)² = 7.9e-3, R(0°)² = 1.6e-3), so
// a join that read a side the wrong way round fails. Each class's mean over 16 passes is checked
// at 5 standard errors of its spread over the passes (t with 15 degrees of freedom: false alarm
// < 2e-4 each), fixed seed. The classes add up to the image in every pass.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fresnel_formula.h"
#include "lampyris/trace/images/image_render.h"
#include "lampyris/trace/path/path_class.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

constexpr unsigned kReflect = 1u, kTransmit = 2u;  // bsdf.h's kReflection, kTransmission
constexpr double kPi = std::numbers::pi;

PathClass follow(int maxVisits, const std::vector<std::pair<uint32_t, unsigned>>& hits, bool lastOpen) {
  PathTracker t(maxVisits);
  for (size_t i = 0; i < hits.size(); ++i) {
    t.hit(hits[i].first);
    if (!lastOpen || i + 1 < hits.size()) t.scattered(hits[i].second);
  }
  return t.current();
}

}  // namespace

// Light through a lens (part 0) onto a reflector (1) and on to a bezel (2), where a camera path
// that came through the lens and off the reflector meets it: one class, in the light's order.
TEST(ImagePathClasses, JoiningReadsTheCameraSideBackward) {
  const PathClass light = follow(6, {{0, kTransmit}, {0, kTransmit}, {2, 0}}, true);
  // The camera went into the lens (T), reflected inside it (R), left it (T), then the reflector.
  const PathClass camera = follow(6, {{0, kTransmit}, {0, kReflect}, {0, kTransmit}, {1, kReflect}, {2, 0}}, true);
  const PathClass joined = joinPathClasses(light, camera, VertexEvent::Reflected, 6);
  ASSERT_EQ(joined.visits, 4);
  EXPECT_EQ(joined.part[0], 0u);
  EXPECT_EQ(joined.part[1], 2u);
  EXPECT_EQ(joined.part[2], 1u);
  EXPECT_EQ(joined.part[3], 0u);
  const std::vector<std::string> names = {"Lens", "Reflector", "Bezel"};
  const std::vector<bool> dielectric = {true, false, false};
  EXPECT_EQ(pathClassName(joined, names, dielectric), "Lens → Bezel → Reflector → Lens [T R T]");
  EXPECT_EQ(visitEvents(joined, 1), "R");
  // Light straight from a source, met on the bezel: the vertex's event opens the class.
  const PathClass direct = joinPathClasses(PathClass{}, follow(6, {{2, 0}}, true), VertexEvent::Transmitted, 6);
  ASSERT_EQ(direct.visits, 1);
  EXPECT_EQ(visitEvents(direct, 0), "T");
  // A camera side that reflects off the bezel and then, inside the lens, meets the light: the
  // lens visit of the light and of the camera are one visit, in the light's order of events.
  const PathClass inLens =
      joinPathClasses(follow(6, {{0, kTransmit}, {0, 0}}, true),
                      follow(6, {{2, kReflect}, {0, kReflect}, {0, 0}}, true), VertexEvent::Transmitted, 6);
  ASSERT_EQ(inLens.visits, 2);
  EXPECT_EQ(visitEvents(inLens, 0), "T T R");
  EXPECT_EQ(inLens.part[1], 2u);
  // Past the cap: the first visits and "more".
  const PathClass capped = joinPathClasses(light, camera, VertexEvent::Reflected, 2);
  EXPECT_EQ(capped.visits, 2);
  EXPECT_TRUE(capped.more);
}

namespace {

constexpr double kSunLx = 100000, kSunDeg = 60, kIor = 1.5, kRho = 0.8;

// The slab 200 × 200 × 10 mm (top at z = 0), the plate's top at z = −15, the camera over the
// plate's centre looking down at a 60 × 60 mm field (well inside the sunlit part of the plate).
std::string plateUnderSlabScene() {
  char sun[120];
  std::snprintf(sun, sizeof sun, "[%.15f, 0, %.15f]", std::sin(kSunDeg * kPi / 180), -std::cos(kSunDeg * kPi / 180));
  return std::string(
             "version: 1\nmaterials:\n  glass: {type: dielectric, ior: 1.5}\n  white: {type: lambert, reflectance: "
             "0.8}\n") +
         "geometry:\n"
         "  - {name: Slab, shape: {type: box, min: [-100, -100, -10], max: [100, 100, 0]}, material: glass}\n"
         "  - {name: Plate, shape: {type: box, min: [-75, -75, -16], max: [75, 75, -15]}, material: white}\n"
         "sources:\n  - {name: sun, type: sun, direction: " +
         sun +
         ", illuminance_lx: 100000, angular_diameter_deg: 0.01,\n     spectrum: {file: line.csv}}\n"
         "detectors:\n"
         "  intensity: {axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-1, 1, 1], v_deg: [-1, 1, 1]}\n"
         "  images:\n    - {name: top, view: {h_deg: 0, v_deg: 0}, center: [0, 0, -15], pixels: [16, 16], pixel_mm: "
         "3.75}\n"
         "trace: {path_classes: {max_visits: 6, top: 12}}\n";
}

// Exactly `passes` passes of `samples` camera samples per pixel, with `photons` photons in the
// pilot and at most that many a pass (the plan's balance).
ImageOptions fixedPasses(const Scene& scene, ImageMethod method, long passes, long photons, int samples,
                         uint64_t seed) {
  ImageOptions o = imageOptionsFromScene(scene);
  o.method = method;
  o.seed = seed;
  o.photonsPerPass = photons;
  o.samplesPerPixel = samples;
  o.limits.minPasses = o.limits.maxPasses = passes;
  o.limits.targetNoise = 0;
  o.limits.maxSeconds = 1e9;
  return o;
}

// The plate-under-slab scene, in a folder of its own, as `fixedPasses` renders it.
Result<ImageResult> renderPlateUnderSlab(const std::string& folder, ImageMethod method, long passes, long photons,
                                         int samples, uint64_t seed) {
  const auto dir = testing::testDir(folder);
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  auto s = testing::loadInline(dir, plateUnderSlabScene());
  if (!s.embree) return Error{"", 0, 0, "the plate-under-slab scene did not load"};
  const ImageOptions o = fixedPasses(s.scene, method, passes, photons, samples, seed);
  return renderImage(s.scene, *s.embree, s.scene.images[0], &*s.scene.intensity, o);
}

double meanOf(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / double(v.size());
}

const PathClassResult* findClass(const PathClassReport& r, const std::string& name) {
  for (const auto& row : r.top)
    if (row.name == name) return &row.result;
  return nullptr;
}

}  // namespace

TEST(ImagePathClasses, PlateUnderASlabSeparatesBothGhostsByTheirFresnelShares) {
  auto img = renderPlateUnderSlab("image_path_classes_slab", ImageMethod::Auto, 16, 100'000, 64, 11);
  ASSERT_TRUE(img) << img.error().toString();
  ASSERT_TRUE(img->pathClasses);
  const PathClassReport& r = *img->pathClasses;
  EXPECT_EQ(r.passes, 16);
  EXPECT_EQ(r.measure, PathClassReport::Measure::ImageLuminance);

  const double R60 = testing::unpolarisedFresnel(kSunDeg, kIor), R0 = testing::unpolarisedFresnel(0, kIor);
  const double L1 = kRho / kPi * kSunLx * std::cos(kSunDeg * kPi / 180) * (1 - R60) * (1 - R60) * (1 - R0) * (1 - R0);
  auto expectClass = [&](const std::string& name, double expected) {
    const PathClassResult* c = findClass(r, name);
    ASSERT_NE(c, nullptr) << "no class " << name;
    std::printf("  %-34s %10.4f ± %.4f cd/m² (expected %.4f, share %.5f)\n", name.c_str(), c->lm, c->sigmaLm, expected,
                c->share);
    EXPECT_NEAR(c->lm, expected, 5 * c->sigmaLm) << name << ": σ " << c->sigmaLm << " cd/m²";
    EXPECT_LT(c->sigmaLm, 0.1 * expected) << name << ": too noisy to tell";
    // The sunlit field is uniform: each class lands over the whole image, centred on it.
    EXPECT_NEAR(c->uMm, 8, 1.0) << name;
    EXPECT_NEAR(c->vMm, 8, 1.0) << name;
  };
  expectClass("Slab → Plate → Slab", L1);
  expectClass("Slab [T R R T] → Plate → Slab", L1 * R60 * R60);
  expectClass("Slab → Plate → Slab [T R R T]", L1 * R0 * R0);

  // Every deposit has its class: the classes add up to the image's mean luminance.
  const double meanY = meanOf(img->Y);
  EXPECT_NEAR(r.totalLm, meanY, 1e-9 * meanY);
}

// A Lambertian panel of 1000 cd/m² facing up under the slab (no plate), seen through it: the
// camera paths alone carry the image, bidirectionally as backward, and class it "Slab" (L T(0°)²)
// and "Slab [T R R T]" (L T(0°)² R(0°)²), the view's ghost; every deposit has its class.
TEST(ImagePathClasses, PanelSeenThroughASlabIsClassedByTheCameraPaths) {
  const auto dir = testing::testDir("image_path_classes_panel");
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  std::string yaml = plateUnderSlabScene();
  yaml.replace(yaml.find("  - {name: Plate"), yaml.find("sources:") - yaml.find("  - {name: Plate"), "");
  yaml.replace(
      yaml.find("sources:"), yaml.find("detectors:") - yaml.find("sources:"),
      "sources:\n  - {name: panel, type: surface, luminance_cd_m2: 1000, distribution: lambertian,\n"
      "     shape: {type: rectangle, center: [0, 0, -15], normal: [0, 0, 1], up: [0, 1, 0], size: [150, 150]},\n"
      "     spectrum: {file: line.csv}}\n");
  auto s = testing::loadInline(dir, yaml);
  ASSERT_TRUE(s.embree);
  const double R = testing::unpolarisedFresnel(0, kIor), T = 1 - R;
  for (const ImageMethod method : {ImageMethod::Bidirectional, ImageMethod::BackwardOnly}) {
    const ImageOptions o = fixedPasses(s.scene, method, 16, 10'000, 64, 5);
    auto img = renderImage(s.scene, *s.embree, s.scene.images[0], &*s.scene.intensity, o);
    ASSERT_TRUE(img) << img.error().toString();
    ASSERT_TRUE(img->pathClasses);
    const PathClassReport& r = *img->pathClasses;
    for (const auto& [name, expected] : {std::pair<std::string, double>{"Slab", 1000 * T * T},
                                         std::pair<std::string, double>{"Slab [T R R T]", 1000 * T * T * R * R}}) {
      const PathClassResult* c = findClass(r, name);
      ASSERT_NE(c, nullptr) << toString(method) << ": no class " << name;
      std::printf("  %-13s %-16s %10.4f ± %.4f cd/m² (expected %.4f)\n", toString(method).c_str(), name.c_str(), c->lm,
                  c->sigmaLm, expected);
      // A camera path that splits at the slab's faces carries the direct class with no noise at
      // all: then only the single-precision throughputs' rounding (1e-6) is left.
      EXPECT_NEAR(c->lm, expected, 5 * c->sigmaLm + 1e-6 * expected) << toString(method) << " " << name;
      EXPECT_LT(c->sigmaLm, 0.1 * expected) << toString(method) << " " << name;
    }
    EXPECT_NEAR(r.totalLm, meanOf(img->Y), 1e-9 * meanOf(img->Y)) << toString(method);
  }
}

// Forward-only images class their photons too (the photon's own parts, in its order), and every
// binned deposit has its class.
TEST(ImagePathClasses, ForwardOnlyImageClassesAddUpToTheImage) {
  auto img = renderPlateUnderSlab("image_path_classes_forward", ImageMethod::ForwardOnly, 2, 200'000, 1, 1);
  ASSERT_TRUE(img) << img.error().toString();
  ASSERT_EQ(img->plan.method, ImageMethod::ForwardOnly);
  ASSERT_TRUE(img->pathClasses);
  const double meanY = meanOf(img->Y);
  ASSERT_GT(meanY, 0);
  EXPECT_NEAR(img->pathClasses->totalLm, meanY, 1e-9 * meanY);
  EXPECT_NE(findClass(*img->pathClasses, "Slab → Plate → Slab"), nullptr);
}

}  // namespace lampyris
