// Emitting surfaces (type: surface) against analytic answers: a Lambertian shape of luminance L
// and area A carries Φ = π·L·A from uniform points of it; its far field is I(θ) = L·A·cos θ in
// front and nothing behind; with an IES table it is L·A·I(ω)/I(normal); the illuminance under a
// rectangle is π·L times the configuration factor from a point to a parallel rectangle, by
// photons on a receiver and by the camera pass's direct light on a white plane (ρE/π); a camera
// sees L on the front and nothing from behind. Photon counts with one-wavelength spectra are
// binomial: checked at 5 standard errors (false alarm < 6e-7 each); tracer estimates at the
// family threshold of their own pass-to-pass noise (false alarm 1e-3 over all pixels or bins).
// Fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "far_field_exact.h"
#include "image_harness.h"
#include "lampyris/core/statistics.h"
#include "lampyris/photometry/ies.h"
#include "lampyris/trace/lights/direction_guide.h"
#include "lampyris/trace/lights/light.h"
#include "lampyris/trace/receivers/illuminance.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;

std::filesystem::path dirWithLine(const std::string& name) {
  const auto dir = testing::testDir(name);
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  return dir;
}

// Configuration factor from a point to a parallel rectangle [0, a] × [0, b] with a corner
// straight above it at height c (Howell's catalogue, case B-3; Modest, Radiative Heat Transfer).
double cornerFactor(double a, double b, double c) {
  const double A = a / c, B = b / c;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
         (2 * kPi);
}

// The factor to the rectangle [x0, x1] × [y0, y1] at height c from the origin, by corner
// rectangles with signs (the signed distance to each edge).
double rectangleFactor(double x0, double x1, double y0, double y1, double c) {
  auto corner = [c](double x, double y) {
    const double s = (x < 0 ? -1.0 : 1.0) * (y < 0 ? -1.0 : 1.0);
    return s * cornerFactor(std::abs(x), std::abs(y), c);
  };
  return corner(x1, y1) - corner(x0, y1) - corner(x1, y0) + corner(x0, y0);
}

// E (lx) at (x, y, 0) under a Lambertian rectangle of luminance L centred above the origin at
// height h (size w × d along x and y), averaged over an n × n grid in the square of side `cell`.
double cellIlluminance(double L, double w, double d, double h, double x, double y, double cell, int n = 16) {
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double px = x + (i + 0.5) / n * cell - cell / 2, py = y + (j + 0.5) / n * cell - cell / 2;
      sum += kPi * L * rectangleFactor(-w / 2 - px, w / 2 - px, -d / 2 - py, d / 2 - py, h);
    }
  return sum / (n * n);
}

// Every pixel of r against exact(px, py) (cd/m²): dark where it is 0, else within the family
// threshold of its own pass-to-pass noise over the lit pixels.
void expectPixels(const ImageResult& r, long passes, const std::function<double(int, int)>& exact) {
  int lit = 0;
  for (int py = 0; py < r.height; ++py)
    for (int px = 0; px < r.width; ++px) lit += exact(px, py) > 0 ? 1 : 0;
  const double t = familyThreshold(lit, double(passes - 1));
  double worst = 0;
  for (int py = 0; py < r.height; ++py)
    for (int px = 0; px < r.width; ++px) {
      const size_t i = size_t(py * r.width + px);
      const double want = exact(px, py), got = r.Y[i], sigma = r.relNoise[i] * got;
      if (want == 0) {
        EXPECT_EQ(got, 0) << "pixel " << px << "," << py << " should be dark";
        continue;
      }
      ASSERT_GT(sigma, 0) << "pixel " << px << "," << py;
      worst = std::max(worst, std::abs(got - want) / sigma);
      EXPECT_LE(std::abs(got - want), t * sigma) << "pixel " << px << "," << py << ": " << got << ", exact " << want;
    }
  std::printf("worst |z| = %.2f over %d lit pixels (threshold %.2f)\n", worst, lit, t);
}

// The rectangle 40 × 20 mm, 10 mm above the plane z = 0, facing down.
constexpr double kL = 10000, kW = 40, kD = 20, kH = 10;
const char* kPanelOverPlane = R"(version: 1
sources:
  - name: panel
    type: surface
    shape: {type: rectangle, center: [0, 0, 10], normal: [0, 0, -1], up: [0, 1, 0], size: [40, 20]}
    luminance_cd_m2: 10000
    distribution: lambertian
    spectrum: {file: line.csv}
)";

}  // namespace

TEST(SurfaceLight, ALambertianShapesPhotonsCarryPiLAFromUniformPoints) {
  const auto dir = dirWithLine("surface_flux");
  auto s = testing::loadInline(dir, std::string(R"(version: 1
sources:
  - {name: disk, type: surface, shape: {type: disk, center: [1, 2, 3], normal: [0, 1, 1], radius: 5},
     luminance_cd_m2: 2000, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
)"));
  ASSERT_EQ(s.scene.sources.size(), 1u);
  const Source& src = s.scene.sources[0];
  const double area = kPi * 25e-6;  // m²
  EXPECT_NEAR(src.fluxLm, kPi * 2000 * area, 1e-12 * src.fluxLm) << "Φ = π·L·A";
  EXPECT_NEAR(src.luminanceAlongAxisCdM2(), 2000, 1e-9);
  const auto light = makeLight(src, {});
  double sum = 0, sum2 = 0;
  long inner = 0;
  const long n = 200000;
  for (long i = 0; i < n; ++i) {
    Rng rng(11, 0, uint64_t(i));
    const PhotonSample ph = light->sampleLe(drawEmissionNumbers(rng));
    const double y = ph.lumens * cmf(ph.nm).Y;
    sum += y;
    sum2 += y * y;
    const Vec3d q = ph.origin - src.position;
    ASSERT_NEAR(dot(q, src.frame.z), 0, 1e-9) << "photons start on the disk's plane";
    ASSERT_LE(length(q), 5 * (1 + 1e-12)) << "within its radius";
    ASSERT_GT(dot(ph.direction, src.frame.z), 0) << "toward its front";
    inner += length(q) < 2.5 ? 1 : 0;
  }
  const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / n);
  EXPECT_NEAR(mean, src.fluxLm, 5 * se);
  // Uniform in area: a quarter of the photons start within half the radius.
  EXPECT_NEAR(double(inner), n / 4.0, 5 * std::sqrt(n * 0.25 * 0.75));
  EXPECT_NE(light->describe().find("emitting disk of 10 mm diameter"), std::string::npos) << light->describe();
}

// Guided photons (two direction numbers drawn from a learnt density) carry the same flux: their
// weights divide by the guide's density. A guide that favours a quarter of [0, 1)² tenfold.
TEST(SurfaceLight, GuidedPhotonsCarryTheSameFlux) {
  auto s = testing::loadInline(dirWithLine("surface_guided"), R"(version: 1
sources:
  - {name: panel, type: surface, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0],
     size: [30, 10]}, luminance_cd_m2: 1000, distribution: lambertian, spectrum: {file: line.csv}}
)");
  ASSERT_EQ(s.scene.sources.size(), 1u);
  std::vector<double> usefulness(DirectionGuide::kCells, 1.0);
  for (int c = 0; c < DirectionGuide::kCells; ++c)
    if (c % DirectionGuide::kCellsPerAxis < DirectionGuide::kCellsPerAxis / 4) usefulness[size_t(c)] = 10;
  const DirectionGuide guide(usefulness, 0.2);
  ASSERT_TRUE(guide.active());
  const auto light = makeLight(s.scene.sources[0], {});
  double sum = 0, sum2 = 0;
  const long n = 200000;
  for (long i = 0; i < n; ++i) {
    Rng rng(17, 0, uint64_t(i));
    const PhotonSample ph = light->sampleGuidedLe(drawEmissionNumbers(rng), guide);
    ASSERT_GE(ph.guideCell, 0);
    const double y = ph.lumens * cmf(ph.nm).Y;
    sum += y;
    sum2 += y * y;
  }
  const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / n);
  EXPECT_NEAR(mean, kPi * 1000 * 300e-6, 5 * se);
}

// The whole sphere of directions in 10° bins: I = L·A·cos θ in front of a 40 × 10 mm panel,
// nothing behind it, and the bins' flux sums to π·L·A.
TEST(SurfaceLight, LambertianFarFieldIsLACosThetaAndNothingBehind) {
  const auto dir = dirWithLine("surface_far_field");
  const auto r = testing::traceScene(dir, R"(version: 1
sources:
  - name: panel
    type: surface
    shape: {type: rectangle, center: [0, 0, 5], normal: [0, -1, 0], up: [0, 0, 1], size: [40, 10]}
    luminance_cd_m2: 2000
    distribution: lambertian
    spectrum: {file: line.csv}
detectors:
  intensity: {axis: [0, -1, 0], up: [0, 0, 1], h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]}
)",
                                     50000, 8, 3);
  const double LA = 2000 * 400e-6;  // cd
  const IntensityGrid& g = r.grid;
  const GoniometricFrame& frame = r.scene.intensity->frame;
  const double t = familyThreshold(double(g.Y.size()), 8 - 1);
  double flux = 0, worst = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const double exact = testing::binAverage(g, frame, ih, iv, [&](const Vec3d& w) {
        return LA * std::max(0.0, dot(w, Vec3d{0, -1, 0}));
      });
      const double got = g.intensity(ih, iv);
      flux += got * g.binSolidAngle(ih, iv);
      if (exact == 0) {
        EXPECT_EQ(got, 0) << "behind the panel: H " << g.h.at(ih) << ", V " << g.v.at(iv);
        continue;
      }
      const double sigma = g.relNoise[g.index(ih, iv)] * got;
      worst = std::max(worst, std::abs(got - exact) / sigma);
      EXPECT_LE(std::abs(got - exact), t * sigma)
          << "H " << g.h.at(ih) << ", V " << g.v.at(iv) << ": " << got << " cd, exact " << exact;
    }
  std::printf("worst |z| = %.2f (threshold %.2f)\n", worst, t);
  // Every photon lands in a bin, each carrying Φ/N (to ȳ's change over the 0.25 nm line, < 1e-5).
  EXPECT_NEAR(flux, kPi * LA, 1e-4 * flux) << "the bins hold the whole flux π·L·A";
}

// The real comet.ies (type C, a floodlight's beam) on a 20 mm disk: I(ω) = L·A·I(ω)/I(normal).
TEST(SurfaceLight, IesFarFieldFollowsTheTableScaledToTheLuminanceAlongTheNormal) {
  const std::string ies = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/photometry/comet.ies";
  const auto table = readIes(ies);
  ASSERT_TRUE(table.ok()) << table.error().toString();
  const auto dir = dirWithLine("surface_ies");
  const auto r = testing::traceScene(dir,
                                     R"(version: 1
sources:
  - {name: lamp, type: surface, shape: {type: disk, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], radius: 10},
     luminance_cd_m2: 5000, distribution: {ies: )" +
                                         ies + R"(}, spectrum: {file: line.csv}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-85, 85, 10], v_deg: [-85, 85, 10]}
)",
                                     50000, 8, 5);
  const double LA = 5000 * kPi * 100e-6;
  const double onAxis = table->intensity({0, 0, 1});
  const IntensityGrid& g = r.grid;
  const GoniometricFrame& frame = r.scene.intensity->frame;
  const double t = familyThreshold(double(g.Y.size()), 8 - 1);
  double worst = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      // The source frame is the detector's here (axis z, up y): local = world.
      const double exact =
          testing::binAverage(g, frame, ih, iv, [&](const Vec3d& w) { return LA * table->intensity(w) / onAxis; });
      const double got = g.intensity(ih, iv);
      if (got == 0) {  // no photon in the bin: likely (e^−μ > 1e-6) only where μ, the count expected, is small
        EXPECT_LT(exact * g.binSolidAngle(ih, iv) / r.scene.sources[0].fluxLm * 50000 * 8, 14)
            << "H " << g.h.at(ih) << ", V " << g.v.at(iv) << ": no light, table " << exact;
        continue;
      }
      worst = std::max(worst, std::abs(got - exact) / (g.relNoise[g.index(ih, iv)] * got));
      EXPECT_LE(std::abs(got - exact), t * g.relNoise[g.index(ih, iv)] * got)
          << "H " << g.h.at(ih) << ", V " << g.v.at(iv) << ": " << got << " cd, table " << exact;
    }
  std::printf("worst |z| = %.2f (threshold %.2f)\n", worst, t);
  // The table lies in front of the disk (γ 0–90°): its front half holds all of its stated flux,
  // so Φ = L·A times the table's flux over its intensity along the normal (to the quadrature).
  const double expectedFlux = LA * table->integratedLumens() / onAxis;
  EXPECT_NEAR(r.scene.sources[0].fluxLm, expectedFlux, 1e-3 * expectedFlux);
}

// Receiver cells of 10 mm on the plane under the panel: E = π·L·F per cell by photons.
TEST(SurfaceLight, IlluminanceUnderARectangleIsPiLTimesTheConfigurationFactor) {
  const auto dir = dirWithLine("surface_receiver");
  auto s = testing::loadInline(dir, std::string(kPanelOverPlane) + R"(detectors:
  illuminance:
    - {name: floor, rectangle: {center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [80, 60]}, pixels: [8, 6]}
)");
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  const long n = 400'000;
  const IlluminancePass pass = tracer.tracePass(7, 0, n);
  const double photonLumens = LightSampler(s.scene).totalFluxLm() / double(n);
  const double cellM2 = rs.cellAreaM2(0);
  for (size_t c = 0; c < rs.cellCount(); ++c) {
    const Vec2d at = rs.cellCentreMm(0, c);
    const double expected = cellIlluminance(kL, kW, kD, kH, at.x, at.y, 10) * cellM2;  // lm
    const double p = expected / (photonLumens * double(n));
    const double sigma = photonLumens * std::sqrt(double(n) * p * (1 - p));
    EXPECT_NEAR(pass.cellLumens[c].Y, expected, 5 * sigma + 1e-9)
        << "cell at " << at.x << ", " << at.y << " mm: " << pass.cellLumens[c].Y / cellM2 << " lx, exact "
        << expected / cellM2;
  }
}

// The same plane, white (ρ = 0.5), seen from above through the panel's back (rays cross it, its
// back is dark): ρE/π per pixel by the camera pass's direct light toward the panel, with and
// without a photon pass.
TEST(SurfaceLight, CameraSeesThePlaneItLightsAtRhoEOverPi) {
  const auto dir = dirWithLine("surface_lit_plane");
  auto s = testing::loadInline(dir, std::string(kPanelOverPlane) + R"(geometry:
  - {name: plane, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [200, 200]},
     material: white}
materials:
  white: {type: lambert, reflectance: 0.5}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 10], v_deg: [-10, 10, 10]}
  images:
    - {name: top, view: {h_deg: 0, v_deg: 0}, center: [0, 0, 0], pixels: [16, 12], pixel_mm: 5}
)");
  ASSERT_TRUE(s.embree);
  const long passes = 16;
  // Plain backward, and bidirectional: the panel's photons reach the visibility points only
  // after the plane, so they add nothing here and the direct light must not be counted twice.
  for (const auto& [method, photons] :
       {std::pair{ImageMethod::BackwardOnly, 0L}, {ImageMethod::Bidirectional, 10000L}}) {
    const auto r = testing::render(s, s.scene.images[0], testing::fixedPasses(method, passes, photons, 4));
    ASSERT_EQ(r.Y.size(), size_t(16 * 12));
    EXPECT_EQ(r.photons > 0, photons > 0);
    expectPixels(r, passes, [](int px, int py) {
      const double x = (px + 0.5 - 8) * 5, y = (6 - py - 0.5) * 5;
      return 0.5 / kPi * cellIlluminance(kL, kW, kD, kH, x, y, 5);
    });
  }
}

// An orthographic camera above two 8 × 8 mm panels, the left facing it, the right facing away;
// pixel edges on the panels' edges. Left: L in every pixel; right and around: dark.
TEST(SurfaceLight, ACameraSeesItsLuminanceFromTheFrontAndNothingFromBehind) {
  const auto dir = dirWithLine("surface_seen");
  auto s = testing::loadInline(dir, R"(version: 1
sources:
  - {name: front, type: surface, shape: {type: rectangle, center: [-6, 0, 0], normal: [0, 0, 1], up: [0, 1, 0],
     size: [8, 8]}, luminance_cd_m2: 3000, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
  - {name: back, type: surface, shape: {type: rectangle, center: [6, 0, 0], normal: [0, 0, -1], up: [0, 1, 0],
     size: [8, 8]}, luminance_cd_m2: 3000, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 10], v_deg: [-10, 10, 10]}
  images:
    - {name: top, view: {h_deg: 0, v_deg: 0}, center: [0, 0, 0], pixels: [24, 12], pixel_mm: 1}
)");
  ASSERT_TRUE(s.embree);
  const long passes = 8;
  const auto r = testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::BackwardOnly, passes, 0, 4));
  ASSERT_EQ(r.Y.size(), size_t(24 * 12));
  expectPixels(r, passes, [](int px, int py) {
    const bool onFront = px >= 2 && px < 10 && py >= 2 && py < 10;  // x in [−10, −2], y in [−4, 4]
    return onFront ? 3000.0 : 0.0;
  });
}

// A perspective camera 60 mm off a 400 mm panel, looking at it 50° off its normal, sees L in
// every pixel (Lambertian: the same luminance at any angle); from behind, nothing.
TEST(SurfaceLight, APerspectiveCameraSeesTheSameLuminanceObliquelyAndNothingFromBehind) {
  for (const double side : {1.0, -1.0}) {
    const auto dir = dirWithLine(side > 0 ? "surface_oblique_front" : "surface_oblique_back");
    const double a = 50 * kPi / 180;
    char camera[200];
    std::snprintf(camera, sizeof camera, "[%.12f, 0, %.12f]", 60 * std::sin(a), side * 60 * std::cos(a));
    auto s = testing::loadInline(dir, std::string(R"(version: 1
sources:
  - {name: panel, type: surface, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0],
     size: [400, 400]}, luminance_cd_m2: 3000, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  images:
    - {name: eye, position: )") + camera + R"(, look_at: [0, 0, 0], fov_deg: 30, pixels: [8, 8]}
)");
    ASSERT_TRUE(s.embree);
    const long passes = 8;
    const auto r = testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::BackwardOnly, passes, 0, 4));
    ASSERT_EQ(r.Y.size(), 64u);
    expectPixels(r, passes, [side](int, int) { return side > 0 ? 3000.0 : 0.0; });
  }
}

// Direct light toward a disk: the illuminance on its axis is πL·r²/(h² + r²), and every
// direction drawn points into the disk (within its solid angle).
TEST(SurfaceLight, DirectLightTowardADiskHasItsIlluminance) {
  const auto dir = dirWithLine("surface_disk_direct");
  auto s = testing::loadInline(dir, R"(version: 1
sources:
  - {name: disk, type: surface, shape: {type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 6},
     luminance_cd_m2: 1000, distribution: lambertian, spectrum: {file: line.csv}}
)");
  ASSERT_EQ(s.scene.sources.size(), 1u);
  const auto light = makeLight(s.scene.sources[0], {});
  const double h = 8, r = 6;
  const Vec3d x{0, 0, h};
  double e = 0, e2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    Rng rng(13, 0, uint64_t(i));
    const LightSample ls = light->sampleLi(x, {rng.uniform(), rng.uniform(), rng.uniform()});
    ASSERT_LE(-ls.wiWorld.z, 1.0);
    ASSERT_GE(-ls.wiWorld.z, h / std::hypot(h, r) - 1e-12) << "a direction inside the disk's cone";
    const double v = ls.weight * cmf(ls.nm).Y * std::max(0.0, -ls.wiWorld.z);
    e += v;
    e2 += v * v;
  }
  const double mE = e / n, sE = std::sqrt((e2 / n - mE * mE) / n);
  EXPECT_NEAR(mE, kPi * 1000 * r * r / (h * h + r * r), 5 * sE + 1e-9);
  EXPECT_EQ(light->sampleLi({0, 0, -h}, {0.3, 0.6, 0.5}).weight, 0) << "behind it: no light";
  EXPECT_FALSE(light->emittedAlong({0, 0, -h}, {0, 0, 1}, INFINITY, 0.5)) << "its back is dark";
  EXPECT_TRUE(light->emittedAlong(x, {0, 0, -1}, INFINITY, 0.5)) << "its front shines";
}

}  // namespace lampyris
