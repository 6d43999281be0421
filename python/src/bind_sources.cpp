// scene.sources[name] (flux, position, axis, up of an LED; an emitting surface's luminance) and
// scene.trace (trace settings).
#include <algorithm>
#include <climits>
#include <cmath>

#include "bindings.h"
#include "conversions.h"
#include "errors.h"
#include "views.h"

namespace lampyris::python {

namespace {

void setFlux(const SourceView& v, double flux) {
  if (!(flux > 0 && std::isfinite(flux)))
    raiseInputError("source '" + v.source().name + "': found flux_lm " + numberText(flux) +
                    ", expected a positive luminous flux");
  v.source().fluxLm = flux;
  v.record("flux_lm", numberText(flux));
}

void setPosition(const SourceView& v, const py::handle& value) {
  const Vec3d p = vecFromPython(value, "source '" + v.source().name + "' position_mm");
  v.source().position = p;
  v.record("position_mm", vecText(p));
}

// The die keeps its orientation about the new axis as far as it can (its `up` as close as
// possible to the old one), as the scene file's `up` key does.
void setAxis(const SourceView& v, const py::handle& value) {
  Source& s = v.source();
  const Vec3d axis = vecFromPython(value, "source '" + s.name + "' axis");
  if (!(length(axis) > 0)) raiseInputError("source '" + s.name + "': found a zero axis, expected a direction");
  s.frame = Frame::fromZY(axis, s.frame.y);
  v.record("axis", vecText(s.frame.z));
}

void setUp(const SourceView& v, const py::handle& value) {
  Source& s = v.source();
  const Vec3d up = vecFromPython(value, "source '" + s.name + "' up");
  if (!(length(up - s.frame.z * dot(up, s.frame.z)) > 1e-9 * length(up)))
    raiseInputError("source '" + s.name + "': found up " + vecText(up) +
                    " along the axis, expected a direction across it");
  s.frame = Frame::fromZY(s.frame.z, up);
  v.record("up", vecText(s.frame.y));
}

const char* kindOf(const Source& s) {
  if (s.sun) return "sun";
  if (s.surface) return "surface";
  return s.rays ? "rayfile" : "led";
}

// An emitting surface's luminance along its normal; setting it sets the flux (Φ = π·L·A when
// Lambertian), as the scene file's luminance_cd_m2 does.
py::object luminance(const SourceView& v) {
  if (!v.source().surface) return py::none();
  return py::float_(v.source().luminanceAlongAxisCdM2());
}

void setLuminance(const SourceView& v, double cdM2) {
  Source& s = v.source();
  if (!s.surface)
    raiseInputError("source '" + s.name + "': found luminance_cd_m2 for a " + kindOf(s) +
                    " source, expected an emitting surface (type: surface)");
  const double alongNormal = s.profile->density({0, 0, 1});
  if (!(cdM2 > 0 && std::isfinite(cdM2)) || !(alongNormal > 0))
    raiseInputError("source '" + s.name + "': found luminance_cd_m2 " + numberText(cdM2) +
                    (alongNormal > 0 ? ", expected a positive luminance"
                                     : " for a distribution with no intensity along the normal, expected flux_lm"));
  s.fluxLm = cdM2 * s.emitterAreaMm2() * 1e-6 / alongNormal;
  v.record("luminance_cd_m2", numberText(cdM2));
}

void bindSource(py::module_& m) {
  py::class_<SourceView>(m, "Source", "A source of the scene, edited in place (the next run uses the new values).")
      .def_property_readonly("name", [](const SourceView& v) { return v.source().name; })
      .def_property(
          "flux_lm", [](const SourceView& v) { return v.source().fluxLm; }, &setFlux, "Luminous flux, lm.")
      .def_property(
          "position_mm", [](const SourceView& v) { return vecToPython(v.source().position); }, &setPosition,
          "Centre of the emitter, mm (world frame), as (x, y, z).")
      .def_property(
          "position", [](const SourceView& v) { return vecToPython(v.source().position); }, &setPosition,
          "Same as position_mm: mm.")
      .def_property(
          "axis", [](const SourceView& v) { return vecToPython(v.source().frame.z); }, &setAxis,
          "Emission axis, a unit vector (any length is normalised).")
      .def_property(
          "up", [](const SourceView& v) { return vecToPython(v.source().frame.y); }, &setUp,
          "The die's up direction, across the axis (unit).")
      .def_property_readonly(
          "emitter_mm",
          [](const SourceView& v) { return py::make_tuple(v.source().emitterWidthMm, v.source().emitterHeightMm); },
          "Emitting die or surface (width along x, height along up; a disk: its diameter twice), mm.")
      .def_property_readonly(
          "kind", [](const SourceView& v) { return std::string(kindOf(v.source())); },
          "What the source is: 'led', 'rayfile', 'sun' or 'surface' (an emitting surface).")
      .def_property("luminance_cd_m2", &luminance, &setLuminance,
                    "An emitting surface's luminance along its normal, cd/m² (setting it sets flux_lm; "
                    "Lambertian: Φ = π·L·A); None for other sources.")
      .def_property_readonly("spectrum", [](const SourceView& v) { return v.source().spectrumText; })
      .def("__repr__", [](const SourceView& v) {
        const Source& s = v.source();
        return "Source('" + s.name + "', flux_lm=" + numberText(s.fluxLm) + ", position_mm=" + vecText(s.position) +
               ", axis=" + vecText(s.frame.z) + ")";
      });
  bindNamedViews<SourceView>(m, "Sources", "The scene's sources by name: scene.sources['led1'].flux_lm = 7.");
}

// A count setting and its lower bound, as the scene file's trace: block reads it.
template <typename T>
void bindCount(py::class_<TraceView>& c, const char* key, T TraceSettings::*field, long lo, const char* doc,
               long hi = LONG_MAX) {
  c.def_property(
      key, [field](const TraceView& v) { return long(v.settings().*field); },
      [key, field, lo, hi](const TraceView& v, long value) {
        if (value < lo)
          raiseInputError(std::string("trace: found ") + key + " = " + std::to_string(value) + ", expected at least " +
                          std::to_string(lo));
        TraceSettings& t = v.settings();
        t.*field = T(std::min(value, hi));
        if (t.maxPasses < t.minPasses) t.minPasses = t.maxPasses;
        v.scene->recordEdit(std::string("trace.") + key, std::to_string(value));
      },
      doc);
}

void bindFlag(py::class_<TraceView>& c, const char* key, bool TraceSettings::*field, const char* doc) {
  c.def_property(
      key, [field](const TraceView& v) { return v.settings().*field; },
      [key, field](const TraceView& v, bool value) {
        v.settings().*field = value;
        v.scene->recordEdit(std::string("trace.") + key, value ? "true" : "false");
      },
      doc);
}

void bindTrace(py::module_& m) {
  py::class_<TraceView> c(m, "Trace", "The scene's trace settings (the file's trace: block), edited in place.");
  c.def_property(
      "method", [](const TraceView& v) { return v.settings().method; },
      [](const TraceView& v, const std::string& s) {
        if (s != "auto" && s != "forward" && s != "backward" && s != "bidirectional")
          raiseInputError("trace: found method '" + s + "', expected auto, forward, backward or bidirectional");
        v.settings().method = s;
        v.scene->recordEdit("trace.method", s);
      });
  c.def_property(
      "target_noise", [](const TraceView& v) { return v.settings().targetNoise; },
      [](const TraceView& v, double x) {
        if (!(x > 0 && x < 1))
          raiseInputError("trace: found target_noise " + numberText(x) + ", expected a relative error in (0, 1)");
        v.settings().targetNoise = x;
        v.scene->recordEdit("trace.target_noise", numberText(x));
      },
      "Relative standard error to reach (far field: rms over the brightest 10 % of bins).");
  c.def_property(
      "max_seconds", [](const TraceView& v) { return v.settings().maxSeconds; },
      [](const TraceView& v, double x) {
        if (!(x > 0 && std::isfinite(x)))
          raiseInputError("trace: found max_seconds " + numberText(x) + ", expected a positive time");
        v.settings().maxSeconds = x;
        v.scene->recordEdit("trace.max_seconds", numberText(x));
      },
      "Time limit of a run, s.");
  bindCount(c, "seed", &TraceSettings::seed, 0, "Seed of the random streams: a fixed seed reproduces a run.");
  bindCount(c, "photons_per_pass", &TraceSettings::photonsPerPass, 1,
            "Photons per pass (for an image with a photon pass: at most this many, the plan's choice).");
  bindCount(c, "image_photons_per_pass", &TraceSettings::imagePhotonsPerPass, 0,
            "An image's photons per pass (0: the plan balances them against the camera samples).");
  bindCount(c, "min_passes", &TraceSettings::minPasses, 2, "Passes before the noise target may stop a run.");
  bindCount(c, "max_passes", &TraceSettings::maxPasses, 1, "Passes after which a run stops.");
  bindCount(c, "max_bounces", &TraceSettings::maxBounces, 1, "Interactions after which a path stops.");
  bindCount(c, "backward_depth", &TraceSettings::backwardDepth, 1,
            "Non-specular vertices a camera path may sample through (at most 1000).", 1000);
  bindCount(c, "max_visibility_points", &TraceSettings::maxVisibilityPoints, 1000,
            "Visibility points per camera pass (memory bound).");
  bindCount(c, "samples_per_pixel", &TraceSettings::samplesPerPixel, 0,
            "Camera samples per pixel and pass (0: the plan's choice; at most 65536).", 65536);
  bindFlag(c, "guide_photons", &TraceSettings::guidePhotons, "Image photons aimed where a pilot found them useful.");
  bindFlag(c, "adaptive_sampling", &TraceSettings::adaptiveSampling,
           "Image camera samples spread where a pilot found the lit pixels vary most.");
  c.def_property(
      "radius_alpha", [](const TraceView& v) { return v.settings().radiusAlpha; },
      [](const TraceView& v, double x) {
        if (!(x > 0 && x <= 1)) raiseInputError("trace: found radius_alpha " + numberText(x) + ", expected (0, 1]");
        v.settings().radiusAlpha = x;
        v.scene->recordEdit("trace.radius_alpha", numberText(x));
      },
      "Progressive radius reduction of the integration spheres (SPPM's alpha); 1 keeps them.");
  c.def("__repr__", [](const TraceView& v) {
    const TraceSettings& t = v.settings();
    return "Trace(method='" + t.method + "', target_noise=" + numberText(t.targetNoise) +
           ", max_seconds=" + numberText(t.maxSeconds) + ", seed=" + std::to_string(t.seed) +
           ", photons_per_pass=" + std::to_string(t.photonsPerPass) + ", min_passes=" + std::to_string(t.minPasses) +
           ", max_passes=" + std::to_string(t.maxPasses) + ")";
  });
}

}  // namespace

void bindSources(py::module_& m) {
  bindSource(m);
  bindTrace(m);
}

}  // namespace lampyris::python
