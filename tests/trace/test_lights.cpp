// The light interface (light.h) against independent answers: a light's photons carry its flux
// and colour; the direct illuminance of
// a Lambertian die is Lambert's polygon formula; the ray-file light's direct light agrees with
// the intensity binned straight from its rays. Statistical checks at 5σ of their own Monte
// Carlo error (fixed seeds): a false alarm has probability < 1e-6 per check.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lampyris/core/cie.h"
#include "lampyris/photometry/ray_file.h"
#include "lampyris/trace/lights/light.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

LightNumbers numbers(Rng& rng) { return {rng.uniform(), rng.uniform(), rng.uniform()}; }

constexpr double kPi = std::numbers::pi;

Source lambertianLed(double w, double h, double flux) {
  Source s;
  s.name = "led";
  s.position = {1, -2, 3};
  s.frame = Frame::fromZY({0.2, 0.1, 1}, {0, 1, 0});
  s.emitterWidthMm = w;
  s.emitterHeightMm = h;
  s.fluxLm = flux;
  s.profile = makeLambertianProfile();
  s.spectrum = Spectrum::gaussian(625, 18);
  return s;
}

// Mean and standard error of samples.
struct Mean {
  double sum = 0, sum2 = 0;
  long n = 0;
  void add(double v) {
    sum += v;
    sum2 += v * v;
    ++n;
  }
  [[nodiscard]] double mean() const { return sum / double(n); }
  [[nodiscard]] double sigma() const {
    return std::sqrt(std::max(0.0, sum2 / double(n) - mean() * mean()) / double(n));
  }
};

// The die's corners in world space, counter-clockwise about its normal.
std::vector<Vec3d> corners(const Source& s) {
  const double a = s.emitterWidthMm / 2, b = s.emitterHeightMm / 2;
  std::vector<Vec3d> c;
  for (const auto& [u, v] : {std::pair{-a, -b}, {a, -b}, {a, b}, {-a, b}})
    c.push_back(s.position + s.frame.x * u + s.frame.y * v);
  return c;
}

// Illuminance at x on a plane of normal n from a Lambertian polygon of luminance L (Lambert's
// formula: E = L/2 Σ θ_i (n · unit(v_i × v_{i+1})), vertices seen from x).
double lambertPolygon(const Vec3d& x, const Vec3d& n, const std::vector<Vec3d>& poly, double L) {
  double sum = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec3d a = normalize(poly[i] - x), b = normalize(poly[(i + 1) % poly.size()] - x);
    const double theta = std::acos(std::clamp(dot(a, b), -1.0, 1.0));
    sum += theta * dot(n, normalize(cross(a, b)));
  }
  return L / 2 * std::abs(sum);
}

}  // namespace

TEST(Lights, AnLedsPhotonsCarryItsFluxAndColour) {
  const Source s = lambertianLed(1.0, 0.5, 42);
  const auto light = makeLight(s, {});
  Mean X, Y, Z;
  for (uint64_t i = 0; i < 400000; ++i) {
    Rng rng(3, 0, i);
    const PhotonSample ph = light->sampleLe(drawEmissionNumbers(rng));
    const XYZ c = cmf(ph.nm) * ph.lumens;
    X.add(c.X);
    Y.add(c.Y);
    Z.add(c.Z);
    ASSERT_NEAR(dot(ph.origin - s.position, s.frame.z), 0, 1e-12) << "photons start on the die";
    ASSERT_GE(dot(ph.direction, s.frame.z), 0) << "a Lambertian die emits forward";
  }
  const XYZ spectrum = spectrumToXYZ(s.spectrum);
  EXPECT_NEAR(Y.mean(), 42, 5 * Y.sigma());
  EXPECT_NEAR(X.mean(), 42 * spectrum.X / spectrum.Y, 5 * X.sigma());
  EXPECT_NEAR(Z.mean(), 42 * spectrum.Z / spectrum.Y, 5 * Z.sigma() + 1e-12);
}

TEST(Lights, DirectIlluminanceOfALambertianDieIsLambertsPolygonFormula) {
  const Source s = lambertianLed(2.0, 1.0, 10);
  const auto light = makeLight(s, {});
  const double L = s.fluxLm / (kPi * s.emitterWidthMm * s.emitterHeightMm * 1e-6);  // cd/m²
  // Points in front of the die on a plane tilted off it, which sees the whole die.
  for (const Vec3d offset : {Vec3d{0, 0, 1}, Vec3d{0.8, 0.3, 1.5}, Vec3d{-3, 1, 2}}) {
    const Vec3d x = s.position + s.frame.fromLocal(offset);
    const Vec3d n = normalize(-s.frame.z + s.frame.x * 0.2);
    for (const Vec3d& c : corners(s)) ASSERT_GT(dot(c - x, n), 0);
    Mean E;
    for (uint64_t i = 0; i < 200000; ++i) {
      Rng rng(7, 0, i);
      const LightSample ls = light->sampleLi(x, numbers(rng));
      // The luminous part of what sampleLi gives per unit BSDF: illuminance (lx).
      E.add(ls.weight * std::max(0.0, dot(ls.wiWorld, n)) * photopicV(ls.nm));
    }
    const double exact = lambertPolygon(x, n, corners(s), L);  // cd/m² · sr = lx
    EXPECT_NEAR(E.mean(), exact, 5 * E.sigma()) << "at " << offset.x << ", " << offset.y << ", " << offset.z;
  }
}

TEST(Lights, ARayFilesDirectLightMatchesItsRaysBinnedStraight) {
  const std::string file =
      std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/rayfiles/rayfile_LERTDUW_S2WP_green_100k_20161013_IES_TM25.TM25RAY";
  auto rays = readRayFile(file);
  ASSERT_TRUE(rays.ok()) << rays.error().toString();
  const auto dir = testing::testDir("ray-light");
  auto scene = loadScene(testing::writeText(
      dir / "scene.yaml",
      "version: 1\nsources:\n  - {name: osram, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], "
      "distribution: {rayfile: " +
          file +
          "}}\n"
          "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 10], v_deg: [-10, 10, 10]}\n"));
  ASSERT_TRUE(scene) << scene.error().toString();
  const Source& src = scene->sources[0];
  const auto light = makeLight(src, {});
  EXPECT_NE(light->describe().find("100000 rays"), std::string::npos) << light->describe();
  // A ray's luminous share: its flux, times ȳ(λ) when it carries its own wavelength.
  auto luminous = [&](const Ray& r) { return r.flux * (rays->hasWavelengths ? photopicV(r.wavelengthNm) : 1.0); };
  double total = 0;
  for (const Ray& r : rays->rays) total += luminous(r);
  // Far away the direct illuminance is I(ω)/R²; I(ω) from the rays inside a 12° cone about ω.
  const double R = 5000, coneCos = std::cos(12 * kPi / 180), cone = 2 * kPi * (1 - coneCos);
  for (const double thetaDeg : {0.0, 30.0, 60.0}) {
    const Vec3d w{std::sin(thetaDeg * kPi / 180), 0, std::cos(thetaDeg * kPi / 180)};
    double inCone = 0, inCone2 = 0;
    for (const Ray& r : rays->rays)
      if (dot(r.direction, w) >= coneCos) {
        inCone += luminous(r);
        inCone2 += luminous(r) * luminous(r);
      }
    const double I = src.fluxLm * inCone / total / cone, sigmaI = src.fluxLm * std::sqrt(inCone2) / total / cone;
    Mean E;  // lx: E[weight·cos θx·ȳ(λ)]
    for (uint64_t i = 0; i < 100000; ++i) {
      Rng rng(9, 0, i);
      const LightSample ls = light->sampleLi(w * R, numbers(rng));
      E.add(ls.weight * std::max(0.0, dot(ls.wiWorld, -w)) * photopicV(ls.nm));
    }
    const double E_lx = E.mean() * 1e-6 * R * R;  // I = E·R², R in m
    EXPECT_NEAR(E_lx / I, 1.0, 0.03 + 5 * (sigmaI / I + E.sigma() / E.mean()))
        << "at " << thetaDeg << "°: direct " << E_lx << " cd, rays " << I << " cd";
  }
}

}  // namespace lampyris
