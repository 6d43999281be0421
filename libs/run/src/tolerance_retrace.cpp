#include "lampyris/run/tolerance_retrace.h"

#include <algorithm>
#include <chrono>

#include "lampyris/core/transform.h"
#include "lampyris/run/stage_runner.h"
#include "lampyris/run/tolerance_study.h"
#include "lampyris/trace/path/embree_scene.h"

namespace lampyris::app {

namespace {

const char* const kAxes[3] = {"x", "y", "z"};

// Each value from two uniform numbers, in retracedVariables' order.
void drawMoves(const Tolerances& tol, Rng& rng, std::vector<double>& out) {
  auto add = [&](const ScalarTolerance& t, int count, bool clipToUnit) {
    for (int i = 0; i < count; ++i) {
      const double u1 = rng.uniform(), u2 = rng.uniform();
      const double v = t.draw(u1, u2);
      out.push_back(clipToUnit ? std::clamp(v, 0.0, 1.0) : v);  // a normal's far tail kept physical
    }
  };
  auto addAxes = [&](const std::optional<AxisTolerance>& t) {
    if (t) add(t->perAxis, t->count(), false);
  };
  for (const auto& s : tol.sources) addAxes(s.positionMm), addAxes(s.tiltDeg);
  for (const auto& m : tol.materials) {
    if (m.reflectance) add(*m.reflectance, 1, true);
    if (m.transmittance) add(*m.transmittance, 1, true);
  }
  for (const auto& p : tol.parts) addAxes(p.translateMm), addAxes(p.rotateDeg);
}

// The moving axes' values from `v` (advanced past them), 0 on the others.
Vec3d takeAxes(const std::optional<AxisTolerance>& t, const double*& v) {
  double a[3] = {0, 0, 0};
  if (t)
    for (int i = 0; i < 3; ++i)
      if (t->axes[size_t(i)]) a[i] = *v++;
  return {a[0], a[1], a[2]};
}

// `s` scaled so that its maximum is `value` (a constant one becomes `value`).
Spectrum withMaximum(const Spectrum& s, double value) {
  if (s.isConstant() || !(s.maxValue() > 0)) return Spectrum::constant(value);
  std::vector<double> v = s.values();
  for (double& x : v) x *= value / s.maxValue();
  return Spectrum(s.wavelengths(), v, Spectrum::Outside::Clamp);
}

}  // namespace

std::vector<ToleranceVariable> retracedVariables(const Tolerances& tol) {
  std::vector<ToleranceVariable> v;
  auto add = [&](const std::optional<AxisTolerance>& t, const std::string& prefix, const std::string& suffix,
                 const std::string& unit) {
    if (!t) return;
    for (size_t i = 0; i < 3; ++i)
      if (t->axes[i]) v.push_back({prefix + kAxes[i] + suffix, unit + kAxes[i]});
  };
  for (const auto& s : tol.sources) {
    add(s.positionMm, s.source + " d", "_mm", "mm along the source's ");
    add(s.tiltDeg, s.source + " tilt_", "_deg", "deg about the source's ");
  }
  for (const auto& m : tol.materials) {
    if (m.reflectance) v.push_back({m.material + " reflectance", "1"});
    if (m.transmittance) v.push_back({m.material + " transmittance", "1"});
  }
  for (const auto& p : tol.parts) {
    add(p.translateMm, p.pattern + " d", "_mm", "mm along world ");
    add(p.rotateDeg, p.pattern + " r", "_deg", "deg about world ");
  }
  return v;
}

SampleRetracer::SampleRetracer(Scene& scene, SampleTraceBudget budget) : scene_(scene), budget_(budget) {
  for (const Source& s : scene.sources) {
    sourcePosition_.push_back(s.position);
    sourceFrame_.push_back(s.frame);
  }
  for (const Part& p : scene.parts) {
    partPositions_.push_back(p.positions);
    partNormals_.push_back(p.normals);
  }
  for (const auto& m : scene.materials) materialParameters_.push_back(m->parameters);
}

SampleRetracer::~SampleRetracer() {
  for (size_t i = 0; i < scene_.sources.size(); ++i) {
    scene_.sources[i].position = sourcePosition_[i];
    scene_.sources[i].frame = sourceFrame_[i];
  }
  for (size_t i = 0; i < scene_.parts.size(); ++i) {
    scene_.parts[i].positions = partPositions_[i];
    scene_.parts[i].normals = partNormals_[i];
  }
  for (const MaterialTolerance& t : scene_.tolerances->materials) {
    Material& m = *scene_.materials[t.materialIndex];
    m.parameters = materialParameters_[t.materialIndex];
    (void)rebuildMaterialBsdf(m);  // the nominal parameters were valid when loaded
  }
}

void SampleRetracer::moveSource(const SourceTolerance& t, const double*& v) {
  Source& src = scene_.sources[t.sourceIndex];
  const Frame& f = sourceFrame_[t.sourceIndex];
  const Vec3d d = takeAxes(t.positionMm, v), a = takeAxes(t.tiltDeg, v);
  src.position = sourcePosition_[t.sourceIndex] + f.x * d.x + f.y * d.y + f.z * d.z;
  const Transform r = Transform::rotateXYZDeg({a.x, a.y, 0});  // about the source's own x, then y
  src.frame.x = f.fromLocal(r.vector({1, 0, 0}));
  src.frame.y = f.fromLocal(r.vector({0, 1, 0}));
  src.frame.z = f.fromLocal(r.vector({0, 0, 1}));
}

void SampleRetracer::movePart(const PartTolerance& t, const double*& v) {
  Bounds3d b;
  for (size_t i : t.parts)
    for (const Vec3d& p : partPositions_[i]) b.extend(p);
  const Vec3d c = b.center();
  const Vec3d shift = takeAxes(t.translateMm, v), angles = takeAxes(t.rotateDeg, v);
  const Transform move =
      Transform::translate(c + shift) * Transform::rotateXYZDeg(angles) * Transform::translate(c * -1.0);
  for (size_t i : t.parts) {
    Part& part = scene_.parts[i];
    for (size_t k = 0; k < part.positions.size(); ++k) part.positions[k] = move.point(partPositions_[i][k]);
    for (size_t k = 0; k < part.normals.size(); ++k) part.normals[k] = move.vector(partNormals_[i][k]);  // a rotation
  }
}

Status SampleRetracer::setMaterial(const MaterialTolerance& t, const double* v) {
  Material& m = *scene_.materials[t.materialIndex];
  const MaterialParameters& nominal = materialParameters_[t.materialIndex];
  m.parameters = nominal;
  if (t.reflectance) m.parameters.reflectance = withMaximum(nominal.reflectance, *v++);
  if (t.transmittance) m.parameters.transmittance = withMaximum(*nominal.transmittance, *v);
  if (Status s = rebuildMaterialBsdf(m); !s)
    return s.error().withContext("a drawn sample of the tolerances of material '" + t.material + "'");
  return {};
}

Status SampleRetracer::apply(const std::vector<double>& moves) {
  const Tolerances& tol = *scene_.tolerances;
  const double* v = moves.data();
  for (const auto& s : tol.sources) moveSource(s, v);
  for (const auto& m : tol.materials) {
    LAMPYRIS_TRY(setMaterial(m, v));
    v += (m.reflectance ? 1 : 0) + (m.transmittance ? 1 : 0);
  }
  for (const auto& p : tol.parts) movePart(p, v);
  return {};
}

Result<const SourceFarFieldAccumulator*> SampleRetracer::trace(Rng& rng, std::vector<double>& values) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> moves;
  drawMoves(*scene_.tolerances, rng, moves);
  values.insert(values.end(), moves.begin(), moves.end());
  ++traced_;
  LAMPYRIS_TRY(apply(moves));
  LAMPYRIS_ASSIGN_OR_RETURN(auto embree, EmbreeScene::build(scene_));
  const FarFieldAccumulator binning(*scene_.intensity);
  ForwardTracer tracer(scene_, *embree, binning);
  far_.emplace(*scene_.intensity, scene_.sources.size());
  tracer.keepPerSource(true);
  SourceFarFieldEstimate estimate(tracer, *far_, budget_.seed, budget_.photonsPerPass);
  // The budget alone stops the sample (no noise target, no time limit); one process, no checkpoint.
  const StageOptions options{{budget_.passes, budget_.passes, 0, 1e12}, {}};
  StageContext context;
  context.interrupted = budget_.interrupted;
  LAMPYRIS_TRY(runStage(estimate, {}, options, context));
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return &*far_;
}

}  // namespace lampyris::app
