// The pillow lens generator (issue 29 Build 3): a closed, valid, outward-oriented solid with one
// face per pillow, a volume between the flat plate's and the plate's plus the pillows' sag
// (BRepGProp, and the mesh's divergence-theorem volume as a second method), and pillows whose
// exact normals refract collimated light into the spread: this file's own vector Snell law on
// the B-rep read back from STEP, independent of the generator's design code.
#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepTools.hxx>
#include <GProp_GProps.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <cmath>
#include <iterator>
#include <numbers>
#include <optional>

#include "cad_test_util.h"
#include "lampyris/cad/generate.h"

namespace lampyris::cad {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

// DESIGN §8's example lens: 60 x 30 mm, pitch 6 x 4 (10 whole columns; 7.5 rows: 8 rows, the
// outer two 3 mm tall), 3 mm thick, 40 x 15 degrees.
PillowLensSpec designExample(bool inner) {
  PillowLensSpec s;
  s.center = {0, -20, 0};
  s.normal = {0, -1, 0};
  s.up = {0, 0, 1};
  s.widthMm = 60, s.heightMm = 30, s.thicknessMm = 3;
  s.pitchHMm = 6, s.pitchVMm = 4;
  s.spreadDeg = {40, 15};
  s.innerFace = inner;
  s.ior = 1.49;
  return s;
}

// A lens in a frame tilted off every axis, so a mix-up of right, up and normal shows.
PillowLensSpec tiltedLens(bool inner) {
  PillowLensSpec s = designExample(inner);
  s.center = {5, 2, -7};
  s.normal = normalize(Vec3d{0.6, 0.0, 0.8});
  s.up = normalize(cross(s.normal, Vec3d{0.3, 1, 0.2}));
  return s;
}

GeneratedPartSpec named(const PillowLensSpec& lens) { return {"Lens", lens, std::nullopt, std::nullopt}; }

// The generated B-rep as a user gets it: written to STEP and read back.
TopoDS_Shape readBack(const PillowLensSpec& lens, const std::string& test) {
  const std::string path = testing::scratchDir(test) + "/lens.step";
  const Status written = writeGeneratedStep(path, named(lens));
  EXPECT_TRUE(written.ok()) << (written.ok() ? "" : written.error().toString());
  STEPControl_Reader reader;
  EXPECT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  return reader.OneShape();
}

double meshVolume(const Part& part) {  // divergence theorem; positive for outward triangles
  double sixTimes = 0;
  for (const auto& t : part.triangles)
    sixTimes += dot(part.positions[t[0]], cross(part.positions[t[1]], part.positions[t[2]]));
  return sixTimes / 6;
}

class PillowLensFaces : public ::testing::TestWithParam<bool> {};

TEST_P(PillowLensFaces, IsAClosedSolidOfOneFacePerPillowAndThePlatesVolume) {
  const PillowLensSpec lens = designExample(GetParam());
  auto part = tessellateGenerated(named(lens), {0.01, 5});
  ASSERT_TRUE(part.ok()) << part.error().toString();
  EXPECT_TRUE(part->closed()) << part->checks.toString();
  EXPECT_EQ(part->faces.size(), 10u * 8u + 5u);  // 80 pillows, 4 side walls, the flat face

  const TopoDS_Shape shape = readBack(lens, GetParam() ? "pillow_inner" : "pillow_outer");
  int pillows = 0, planes = 0;
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
    const GeomAbs_SurfaceType type = BRepAdaptor_Surface(TopoDS::Face(e.Current())).GetType();
    pillows += type == GeomAbs_BSplineSurface, planes += type == GeomAbs_Plane;
  }
  EXPECT_EQ(pillows, 80);
  EXPECT_EQ(planes, 5);

  // Thickest point over the thinnest (the pillows' corners, where the plate is 3 mm): the sag.
  double lo = INFINITY, hi = -INFINITY;
  for (const Vec3d& p : part->positions)
    lo = std::min(lo, dot(p - lens.center, lens.normal)), hi = std::max(hi, dot(p - lens.center, lens.normal));
  const double sag = hi - lo - lens.thicknessMm, plate = lens.widthMm * lens.heightMm * lens.thicknessMm;
  EXPECT_GT(sag, 0.1);
  GProp_GProps props;
  BRepGProp::VolumeProperties(shape, props);
  EXPECT_GT(props.Mass(), plate);
  EXPECT_LT(props.Mass(), plate + lens.widthMm * lens.heightMm * sag);
  // The mesh encloses the same volume (chords within 0.01 mm of ~1900 mm² of curved faces cut
  // at most ~20 mm³), and a positive one: its triangles face outward.
  EXPECT_NEAR(meshVolume(*part), props.Mass(), 20.0);
}

INSTANTIATE_TEST_SUITE_P(InnerAndOuter, PillowLensFaces, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& face) { return face.param ? "Inner" : "Outer"; });

// Vector Snell: d refracted at a surface of normal n (either side), eta = n_from / n_to.
std::optional<Vec3d> snell(const Vec3d& d, const Vec3d& n, double eta) {
  const Vec3d m = dot(d, n) < 0 ? n : -n;
  const double c = -dot(d, m), k = 1 - eta * eta * (1 - c * c);
  if (k < 0) return std::nullopt;
  return normalize(d * eta + m * (eta * c - std::sqrt(k)));
}

struct Deflection {
  double h = 0, v = 0;  // degrees, vertical_polar about the lens's normal
  double x = 0, y = 0;  // where, from the pillow's centre, along right and up (mm)
};

// Light along `normal` through the pillow face at (u, v): refracted by the pillow (into the
// material for an inner face, out of it for an outer one) and, for an inner face, out through
// the flat outer face; the flat inner face of an outer-pillow lens is met at normal incidence.
std::optional<Deflection> deflectionAt(const TopoDS_Face& face, double u, double v, const PillowLensSpec& lens,
                                       const Vec3d& pillowCentre) {
  BRepAdaptor_Surface surface(face);
  BRepLProp_SLProps props(surface, u, v, 1, 1e-9);
  if (!props.IsNormalDefined()) return std::nullopt;
  const gp_Dir n = props.Normal();
  const gp_Pnt p = props.Value();
  const Vec3d normal{n.X(), n.Y(), n.Z()}, point{p.X(), p.Y(), p.Z()};
  std::optional<Vec3d> out = snell(lens.normal, normal, lens.innerFace ? 1 / lens.ior : lens.ior);
  if (out && lens.innerFace) out = snell(*out, lens.normal, lens.ior);
  if (!out) return std::nullopt;
  const Vec3d right = cross(lens.up, lens.normal);
  return Deflection{std::atan2(dot(*out, right), dot(*out, lens.normal)) / kDegree,
                    std::asin(dot(*out, lens.up)) / kDegree, dot(point - pillowCentre, right),
                    dot(point - pillowCentre, lens.up)};
}

// The pillow's centre (on the inner face's plane) from the face's extent: whole pillows only.
std::optional<Vec3d> wholePillowCentre(const TopoDS_Face& face, const PillowLensSpec& lens) {
  double u1, u2, v1, v2;
  BRepTools::UVBounds(face, u1, u2, v1, v2);
  BRepAdaptor_Surface s(face);
  const Vec3d right = cross(lens.up, lens.normal);
  const auto at = [&](double u, double v) {
    const gp_Pnt p = s.Value(u, v);
    return Vec3d{p.X(), p.Y(), p.Z()};
  };
  const Vec3d a = at(u1, v1), b = at(u2, v2);
  const double width = std::abs(dot(b - a, right)), height = std::abs(dot(b - a, lens.up));
  if (std::abs(width - lens.pitchHMm) > 1e-6 || std::abs(height - lens.pitchVMm) > 1e-6) return std::nullopt;
  const Vec3d mid = (a + b) * 0.5;
  return mid - lens.normal * dot(mid - lens.center, lens.normal);
}

class PillowLensOptics : public ::testing::TestWithParam<bool> {};

// Where on a face the deflection is sampled, as fractions of its parameter ranges: its edges and
// middle (the lines the design is exact on) and points between at uneven spacing, so that none
// falls where the profiles' spline error happens to vanish (a cubic Hermite's slope is exact at
// its knots and at its segments' midpoints).
constexpr double kSampleFractions[] = {0, 0.07, 0.16, 0.29, 0.37, 0.5, 0.58, 0.66, 0.79, 0.91, 1};
constexpr int kSamplesAcross = int(std::size(kSampleFractions));

// On every pillow (whole or clipped), 11 x 11 points of each face: the far-field deflection is
// inside the 40 x 15 window, to 0.01°: the profiles are cubic Hermite splines of the exact slopes
// at 9 points across a pillow, whose slope error is a few 10⁻³ degrees of deflection. On the
// whole pillows the window is filled: the widest deflections reach ±20 and ±7.5 degrees, and on
// the line where they are widest H is linear in x, −20 x / 3 degrees (V: −7.5 y / 2), to 0.01°.
// Which line that is, is physics: on a separable face a tilt across changes the deflection
// along. Out of the material (outer face) it adds to it: widest along the pillow's edges. Into
// the material (inner face) Snell's sine compresses first: widest along its middle.
TEST_P(PillowLensOptics, ExactNormalsRefractCollimatedLightIntoTheSpread) {
  const PillowLensSpec lens = tiltedLens(GetParam());
  const TopoDS_Shape shape = readBack(lens, GetParam() ? "pillow_optics_inner" : "pillow_optics_outer");
  const double tolerance = 0.01, halfH = lens.spreadDeg.h / 2, halfV = lens.spreadDeg.v / 2;
  double widestH = 0, widestV = 0, worstLinearity = 0;
  int samples = 0, whole = 0;
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face face = TopoDS::Face(e.Current());
    if (BRepAdaptor_Surface(face).GetType() != GeomAbs_BSplineSurface) continue;
    const auto centre = wholePillowCentre(face, lens);
    whole += centre.has_value();
    double u1, u2, v1, v2;
    BRepTools::UVBounds(face, u1, u2, v1, v2);
    for (double i : kSampleFractions)
      for (double j : kSampleFractions) {
        const auto d = deflectionAt(face, u1 + (u2 - u1) * i, v1 + (v2 - v1) * j, lens, centre.value_or(lens.center));
        ASSERT_TRUE(d.has_value()) << "total internal reflection on a pillow";
        ++samples;
        EXPECT_LE(std::abs(d->h), halfH + tolerance);
        EXPECT_LE(std::abs(d->v), halfV + tolerance);
        if (!centre) continue;
        widestH = std::max(widestH, std::abs(d->h)), widestV = std::max(widestV, std::abs(d->v));
        const double acrossH = lens.innerFace ? 0 : lens.pitchVMm / 2, acrossV = lens.innerFace ? 0 : lens.pitchHMm / 2;
        if (std::abs(std::abs(d->y) - acrossH) < 1e-6)
          worstLinearity = std::max(worstLinearity, std::abs(d->h + halfH * d->x / (lens.pitchHMm / 2)));
        if (std::abs(std::abs(d->x) - acrossV) < 1e-6)
          worstLinearity = std::max(worstLinearity, std::abs(d->v + halfV * d->y / (lens.pitchVMm / 2)));
      }
  }
  EXPECT_EQ(whole, 10 * 6);  // the two clipped rows are not whole
  EXPECT_EQ(samples, 80 * kSamplesAcross * kSamplesAcross);
  EXPECT_NEAR(widestH, halfH, tolerance);
  EXPECT_NEAR(widestV, halfV, tolerance);
  EXPECT_LT(worstLinearity, tolerance);
}

INSTANTIATE_TEST_SUITE_P(InnerAndOuter, PillowLensOptics, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& face) { return face.param ? "Inner" : "Outer"; });

// With no spread the pillows are flat: the plate itself, 60 x 30 x 3 mm = 5400 mm³ to rounding
// (its mesh is exact: every face is flat), still one face per pillow.
TEST(PillowLensFlat, NoSpreadIsTheFlatPlate) {
  PillowLensSpec lens = designExample(true);
  lens.spreadDeg = {0, 0};
  auto part = tessellateGenerated(named(lens), {0.01, 5});
  ASSERT_TRUE(part.ok()) << part.error().toString();
  EXPECT_TRUE(part->closed()) << part->checks.toString();
  EXPECT_EQ(part->faces.size(), 85u);
  EXPECT_NEAR(meshVolume(*part), 5400, 1e-6);
}

TEST(PillowLensErrors, BadSpecsAreRefusedWithWhatIsWrong) {
  const auto refused = [](const PillowLensSpec& lens, const std::string& words) {
    auto part = tessellateGenerated(named(lens), {0.01, 5});
    ASSERT_FALSE(part.ok());
    EXPECT_NE(part.error().toString().find(words), std::string::npos) << part.error().toString();
  };
  PillowLensSpec lens = designExample(true);
  lens.pitchHMm = 0;
  refused(lens, "pitch");
  lens = designExample(true);
  lens.normal = {0, -2, 0};
  refused(lens, "normal");
  lens = designExample(true);
  lens.ior = 1;
  refused(lens, "index");
  // Out of PMMA into air no ray leaves more than 90 − 42.2 = 47.8 degrees off its path, so an
  // outer face cannot spread 110 degrees (±55); the inner face can (it refracts into the plate).
  lens = designExample(false);
  lens.spreadDeg = {110, 15};
  refused(lens, "total internal reflection");
  lens.innerFace = true;
  auto wide = tessellateGenerated(named(lens), {0.02, 10});
  EXPECT_TRUE(wide.ok()) << wide.error().toString();
}

}  // namespace
}  // namespace lampyris::cad
