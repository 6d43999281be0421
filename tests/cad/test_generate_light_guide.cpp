// The light guide generator (issue 29, build 4): the swept rod and its V grooves as a closed
// solid, the groove count and layout, the volumes against π r² L less the analytic V-groove
// volumes, the uniform depth design against its flux model's equal-extraction equations, and
// the spec errors. The shapes are checked through the public path: tessellated as the scene
// loads them, and written to STEP and read back for their exact volume (BRepGProp).
#include <gtest/gtest.h>

#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "cad_test_util.h"
#include "lampyris/cad/generate.h"
#include "lampyris/cad/guide_prisms.h"

namespace lampyris::cad {
namespace {

constexpr double kPi = std::numbers::pi;

LightGuideSpec straightGuide(double lengthMm, std::optional<PrismSpec> prisms = std::nullopt) {
  LightGuideSpec g;
  g.pathMm = {{0, 0, 0}, {lengthMm, 0, 0}};
  g.diameterMm = 6;
  g.prisms = std::move(prisms);
  return g;
}

LightGuideSpec bentGuide(std::optional<PrismSpec> prisms = std::nullopt) {
  LightGuideSpec g;
  g.pathMm = {{0, 0, 0}, {100, 0, 0}, {150, 0, 20}};
  g.diameterMm = 6;
  g.prisms = std::move(prisms);
  return g;
}

PrismSpec prisms(double pitch, std::vector<double> depths, double angleDeg = 45) {
  PrismSpec p;
  p.pitchMm = pitch;
  p.depthMm = std::move(depths);
  p.angleDeg = angleDeg;
  p.side = {0, 0, -1};
  return p;
}

GeneratedPartSpec part(const LightGuideSpec& guide) { return {"Guide", guide, std::nullopt, std::nullopt}; }

// The exact B-rep as written to STEP and read back (the STEP writer keeps mm).
TopoDS_Shape exactShape(const LightGuideSpec& guide, const std::string& name) {
  const std::string path = testing::scratchDir("light_guide_" + name) + "/guide.step";
  const Status written = writeGeneratedStep(path, part(guide));
  EXPECT_TRUE(written.ok()) << (written.ok() ? "" : written.error().toString());
  STEPControl_Reader reader;
  EXPECT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  return reader.OneShape();
}

double volumeOf(const TopoDS_Shape& shape) {
  GProp_GProps props;
  BRepGProp::VolumeProperties(shape, props, 1e-9, Standard_True);
  return props.Mass();
}

int planarFaces(const TopoDS_Shape& shape) {
  int count = 0;
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next())
    if (BRepAdaptor_Surface(TopoDS::Face(f.Current())).GetType() == GeomAbs_Plane) ++count;
  return count;
}

// Volume a symmetric V groove of depth d, faces at θ to the axis, removes from a straight rod of
// radius r: the circular segments above y = r − d + |t| tan θ integrated along the axis t,
// (2 / tan θ) ∫_{r−d}^{r} A(h) dh with A(h) = r² acos(h/r) − h √(r² − h²), in closed form.
double vGrooveVolume(double d, double angleDeg, double r) {
  const double h0 = r - d, c = std::sqrt(r * r - h0 * h0);
  const double integral = r * r * c - r * r * h0 * std::acos(h0 / r) - c * c * c / 3;
  return 2 / std::tan(angleDeg * kPi / 180) * integral;
}

TEST(LightGuideGenerator, StraightRodIsAClosedSolidOfVolumePiR2L) {
  const LightGuideSpec guide = straightGuide(100);
  const auto mesh = tessellateGenerated(part(guide), {0.01, 5});
  ASSERT_TRUE(mesh.ok()) << mesh.error().toString();
  EXPECT_TRUE(mesh->isSolid);
  EXPECT_TRUE(mesh->closed()) << mesh->checks.toString();
  // Exact geometry: BRepGProp's relative error at eps 1e-9 is far below 1e-7 of π r² L.
  EXPECT_NEAR(volumeOf(exactShape(guide, "plain")), kPi * 9 * 100, 1e-7 * kPi * 9 * 100);
}

TEST(LightGuideGenerator, StraightGuideLosesTheGroovesVolume) {
  const double angle = 40, clearance = 1 + 2 + 3 / std::tan(angle * kPi / 180);
  const LightGuideSpec guide = straightGuide(100, prisms(2.0, {0.1, 0.5}, angle));
  // The stations: every 2 mm, clear of each end by pitch/2 + 2 mm + r / tan 40° = 6.58 mm.
  const std::vector<double> stations = prismStationsMm(guide, 100);
  const size_t expectedCount = size_t(std::floor((100 - 2 * clearance) / 2.0)) + 1;
  ASSERT_EQ(stations.size(), expectedCount);
  EXPECT_GE(stations.front(), clearance);
  EXPECT_LE(stations.back(), 100 - clearance);
  const TopoDS_Shape shape = exactShape(guide, "ramp");
  // Two end caps (normals ±x), and two planar faces per groove, their normals at 90° − 40° to
  // the axis (the face at 40° to it) and on the prisms' side (−z).
  int caps = 0, grooveFaces = 0;
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
    const BRepAdaptor_Surface surface(TopoDS::Face(f.Current()));
    if (surface.GetType() != GeomAbs_Plane) continue;
    const gp_Dir normal = surface.Plane().Axis().Direction();
    if (std::abs(std::abs(normal.X()) - 1) < 1e-9) ++caps;
    if (std::abs(std::abs(normal.X()) - std::sin(angle * kPi / 180)) < 1e-9 && surface.Value(0, 0).Z() < 0)
      ++grooveFaces;
  }
  EXPECT_EQ(caps, 2);
  EXPECT_EQ(grooveFaces, 2 * int(expectedCount));
  EXPECT_EQ(planarFaces(shape), 2 + 2 * int(expectedCount));
  // Ramp 0.1 → 0.5 mm; grooves 2d / tan 40° ≤ 1.2 mm wide at 2 mm pitch do not overlap.
  double grooves = 0;
  for (size_t i = 0; i < expectedCount; ++i)
    grooves += vGrooveVolume(0.1 + 0.4 * double(i) / double(expectedCount - 1), angle, 3);
  // Tolerance: BRepGProp's integration (eps 1e-9, relative) over a 2827 mm³ solid, and the STEP
  // round trip's 1e-7 mm on ~2000 mm² of surface, together below 1e-3 mm³; the grooves total ~9 mm³.
  EXPECT_NEAR(volumeOf(shape), kPi * 9 * 100 - grooves, 1e-3);
}

TEST(LightGuideGenerator, BentGuideIsAClosedSolidWithItsGrooves) {
  const LightGuideSpec plain = bentGuide();
  const auto length = lightGuideLengthMm(plain);
  ASSERT_TRUE(length.ok()) << length.error().toString();
  // A second measure of the curve's length: the chord lengths bound it from below.
  EXPECT_GT(*length, 100 + std::hypot(50.0, 20.0));
  EXPECT_LT(*length, 100 + std::hypot(50.0, 20.0) + 5);
  // Pappus: a circle swept normal to a curve (bend radius ≫ r) encloses π r² L; the swept surface
  // approximates the exact tube to ~1e-7 mm (OpenCASCADE's sweep tolerance) over its 2900 mm².
  EXPECT_NEAR(volumeOf(exactShape(plain, "bent_plain")), kPi * 9 * *length, 1e-6 * kPi * 9 * *length);

  const LightGuideSpec guide = bentGuide(prisms(4.0, {0.05, 0.4}));
  const auto mesh = tessellateGenerated(part(guide), {0.01, 5});
  ASSERT_TRUE(mesh.ok()) << mesh.error().toString();
  EXPECT_TRUE(mesh->closed()) << mesh->checks.toString();
  const size_t count = prismStationsMm(guide, *length).size();
  EXPECT_EQ(count, size_t(std::floor((*length - 2 * (2 + 2 + 3)) / 4.0)) + 1);
  EXPECT_EQ(planarFaces(exactShape(guide, "bent_prisms")), 2 + 2 * int(count));
}

TEST(LightGuideGenerator, OverlappingGroovesStillCutOneClosedSolid) {
  // 0.8 mm deep at 45°: 1.6 mm wide at the surface, every groove overlaps its neighbours at 1 mm.
  const LightGuideSpec guide = straightGuide(40, prisms(1.0, {0.8}));
  const auto mesh = tessellateGenerated(part(guide), {0.01, 5});
  ASSERT_TRUE(mesh.ok()) << mesh.error().toString();
  EXPECT_TRUE(mesh->closed()) << mesh->checks.toString();
  // Every overlap cut too: the grooves make a sawtooth whose ridges lie 0.8 − 0.5 · tan 45° =
  // 0.3 mm above the rod's lowest line (z = −3), so between the first and last prism no vertex
  // near y = 0 lies below z = −2.75 (an uncut overlap would leave the rod's surface there).
  const std::vector<double> s = prismStationsMm(guide, 40);
  ASSERT_GT(s.size(), 10u);
  double lowest = 0;
  for (const Vec3d& p : mesh->positions)
    if (p.x > s.front() && p.x < s.back() && std::abs(p.y) < 0.1) lowest = std::min(lowest, p.z);
  EXPECT_GT(lowest, -3 + 0.25);
}

// What each prism of a design extracts (fractions of the flux entering the guide), marched
// forward through the model: x(d_i, max d_<i) of what reaches it, `efficiency` times that in a
// "trace", the guided flux absorbed by k over each pitch.
std::vector<double> extractedFlux(const LightGuideSpec& guide, const std::vector<double>& depths,
                                  double efficiency = 1) {
  const std::vector<double> s = prismStationsMm(guide, guide.pathMm.back().x - guide.pathMm.front().x);
  const double pitch = guide.prisms->pitchMm, k = attenuationPerPitch(guide);
  double reaching = 1, deepest = 0;
  std::vector<double> out;
  for (size_t i = 0; i < depths.size(); ++i) {
    out.push_back(efficiency * prismExtraction(depths[i], deepest, 3, refillLengthMm(pitch, s[i])) * reaching);
    deepest = std::max(deepest, depths[i]);
    reaching = (reaching - out.back()) * k;
  }
  return out;
}

TEST(LightGuideDepths, UniformDepthsRiseAndExtractEqualFlux) {
  PrismSpec p = prisms(1.0, {});
  p.uniform = true;
  LightGuideSpec guide = straightGuide(200, p);
  guide.absorptionPerMm = 0.002;
  const auto depths = uniformPrismDepths(guide);
  ASSERT_TRUE(depths.ok()) << depths.error().toString();
  ASSERT_EQ(depths->size(), prismStationsMm(guide, 200).size());
  for (size_t i = 1; i < depths->size(); ++i) EXPECT_GT((*depths)[i], (*depths)[i - 1]) << i;
  // The deepest: a groove 0.9 of the 1 mm pitch wide at 45° (0.45 mm), below 0.4 r = 1.2 mm.
  EXPECT_NEAR(depths->back(), 0.45, 1e-6);
  // k over one pitch of the TIR cone's mean path 2 / (1 + cos θc), written out.
  const double cosCritical = std::sqrt(1 - 1 / (1.49 * 1.49));
  EXPECT_NEAR(attenuationPerPitch(guide), std::exp(-0.002 * 2 / (1 + cosCritical) * 1.0), 1e-15);
  // Every prism extracts the same flux (the bisections' precision: 1e-9 of it).
  const std::vector<double> flux = extractedFlux(guide, *depths);
  for (size_t i = 0; i < flux.size(); ++i) EXPECT_NEAR(flux[i], flux[0], 1e-9 * flux[0]) << "prism " << i;
}

TEST(LightGuideDepths, WithoutAbsorptionPrismIExtractsOneOverNMinusIPlusTheEndLoss) {
  PrismSpec p = prisms(1.0, {0.9});  // the deepest prism's depth given
  p.uniform = true;
  const LightGuideSpec guide = straightGuide(120, p);
  const auto depths = uniformPrismDepths(guide);
  ASSERT_TRUE(depths.ok()) << depths.error().toString();
  EXPECT_NEAR(depths->back(), 0.9, 1e-6);
  const std::vector<double> flux = extractedFlux(guide, *depths);
  // The fraction of what reaches it each prism takes: Φ_i = 1 − Σ_{j<i} E_j without absorption.
  const size_t n = flux.size();
  double reaching = 1;
  std::vector<double> fraction;
  for (double e : flux) {
    fraction.push_back(e / reaching);
    reaching -= e;
  }
  const double endLoss = (1 - fraction.back()) / fraction.back();
  EXPECT_NEAR(endLoss, reaching / flux.back(), 1e-6 * endLoss);  // what leaves the end, in units of E
  for (size_t i = 0; i < n; ++i) EXPECT_NEAR(fraction[i], 1 / (double(n - i) + endLoss), 1e-9) << i;
}

TEST(LightGuideDepths, MeasuredSharesCorrectTheDepthsOnce) {
  PrismSpec p = prisms(2.0, {});
  p.uniform = true;
  LightGuideSpec guide = straightGuide(100, p);
  guide.absorptionPerMm = 0.001;
  const auto model = uniformPrismDepths(guide);
  ASSERT_TRUE(model.ok());
  // A "trace" in which every prism extracts only 70 % of what the model says, measured against
  // the flux entering the guide (absorbed over the first station too).
  const double toFirst = std::exp(-0.001 * guidedPathFactor(1.49) * prismStationsMm(guide, 100).front());
  std::vector<double> measured = extractedFlux(guide, *model, 0.7);
  for (double& m : measured) m *= toFirst;
  const auto corrected = uniformPrismDepths(guide, measured);
  ASSERT_TRUE(corrected.ok()) << corrected.error().toString();
  ASSERT_EQ(corrected->size(), model->size());
  // The corrected guide, traced by the same 70 %, extracts evenly, its last prism as deep.
  const std::vector<double> flux = extractedFlux(guide, *corrected, 0.7);
  for (size_t i = 0; i < flux.size(); ++i) EXPECT_NEAR(flux[i], flux[0], 1e-9 * flux[0]) << i;
  EXPECT_NEAR(corrected->back(), model->back(), 1e-6);
  // Deeper than the model's (but the last, d_max), which the 70 % trace shows as uneven.
  for (size_t i = 0; i + 1 < model->size(); ++i) EXPECT_GT((*corrected)[i], (*model)[i]) << i;
  const std::vector<double> uneven = extractedFlux(guide, *model, 0.7);
  EXPECT_GT(std::abs(uneven.back() / uneven.front() - 1), 1e-3);
  EXPECT_FALSE(uniformPrismDepths(guide, {0.1, 0.2}).ok());
}

TEST(LightGuideDepths, ExtractionIsZoneIncrementPlusRefillAcrossTheChord) {
  EXPECT_NEAR(prismCaptureShare(3, 3), 0.5, 1e-12);  // half the disk
  EXPECT_NEAR(prismCaptureShare(0, 3), 0.0, 1e-12);
  // A shallow segment: area ≈ (4/3) √(2 r d) d.
  EXPECT_NEAR(prismCaptureShare(1e-4, 3), 4.0 / 3 * std::sqrt(2 * 3 * 1e-4) * 1e-4 / (9 * kPi), 1e-10);
  for (double d : {0.01, 0.3, 1.7, 2.9}) EXPECT_NEAR(depthForCaptureShare(prismCaptureShare(d, 3), 3), d, 1e-9);
  // The chord of a segment of height d: 2 √(r² − (r − d)²).
  EXPECT_NEAR(prismChordMm(0.5, 3), 2 * std::sqrt(9 - 2.5 * 2.5), 1e-12);
  // x(d, d_before) written out from docs/design.md: ζ (c(d) − c(d_before))⁺ + β L chord / (π r²),
  // the refill scaled by d / (L tan 10°) below that depth; L = p (1 + A e^{−s/λ}).
  const double L = refillLengthMm(1.0, 1e9);
  EXPECT_NEAR(L, 1.0, 1e-12);
  EXPECT_NEAR(refillLengthMm(1.0, 15), 1 + kSteepRefill * std::exp(-1.0), 1e-12);
  const double deep = 0.4, before = 0.3;
  const double expected = kZoneCapture * (prismCaptureShare(deep, 3) - prismCaptureShare(before, 3)) +
                          kZoneRefill * L * prismChordMm(deep, 3) / (9 * kPi);
  EXPECT_NEAR(prismExtraction(deep, before, 3, L), expected, 1e-15);
  // Shallower than a prism before it: refill only, scaled down in a thin zone.
  const double thin = 0.05, thinScale = thin / (L * std::tan(kRefillAngleDeg * kPi / 180));
  EXPECT_NEAR(prismExtraction(thin, before, 3, L), thinScale * kZoneRefill * L * prismChordMm(thin, 3) / (9 * kPi),
              1e-15);
}

TEST(LightGuideGenerator, BadSpecsAreRefused) {
  auto message = [](LightGuideSpec g) {
    const auto r = tessellateGenerated(part(g), {0.01, 5});
    return r.ok() ? std::string("accepted") : r.error().toString();
  };
  LightGuideSpec onePoint = straightGuide(50);
  onePoint.pathMm.resize(1);
  EXPECT_NE(message(onePoint).find("fewer than 2 points"), std::string::npos);
  LightGuideSpec thin = straightGuide(50);
  thin.diameterMm = 0;
  EXPECT_NE(message(thin).find("diameter"), std::string::npos);
  EXPECT_NE(message(straightGuide(50, prisms(2, std::vector<double>(40, 0.2)))).find("at most one per prism"),
            std::string::npos);
  PrismSpec along = prisms(2, {0.2});
  along.side = {1, 0, 0};
  EXPECT_NE(message(straightGuide(50, along)).find("across it"), std::string::npos);
  PrismSpec ramped = prisms(2, {0.1, 0.3});
  ramped.uniform = true;
  EXPECT_NE(message(straightGuide(50, ramped)).find("uniform"), std::string::npos);
  EXPECT_NE(message(straightGuide(50, prisms(2, {3.5}))).find("within [0, radius)"), std::string::npos);
}

}  // namespace
}  // namespace lampyris::cad
