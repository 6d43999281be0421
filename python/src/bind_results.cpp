// Result (one run), its far field (Intensity) and images (Image) as NumPy arrays with their
// axes and units, the run's timing counters and the progress record.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "api_result.h"
#include "bindings.h"
#include "conversions.h"
#include "lampyris/regulation/checker.h"
#include "receiver_views.h"

namespace lampyris::python {

namespace {

using ResultPtr = std::shared_ptr<ApiResult>;

// The lamp's far field, or with `function` that function's (a `functions:` scene).
struct IntensityView {
  ResultPtr result;
  std::optional<size_t> function;
  [[nodiscard]] const IntensityGrid& grid() const {
    return function ? result->outcome().functionGrids[*function] : *result->outcome().intensity;
  }
  [[nodiscard]] py::array_t<double> table(const std::vector<double>& values) const {
    return toArray(values, {grid().v.count(), grid().h.count()});
  }
};

struct ImageView {
  ResultPtr result;
  size_t index = 0;
  [[nodiscard]] const ImageResult& image() const { return result->outcome().images[index]; }
  [[nodiscard]] py::array_t<double> plane(const std::vector<double>& values) const {
    return toArray(values, {image().height, image().width});
  }
};

std::vector<double> axisValues(const GridAxis& a) {
  std::vector<double> out;
  for (int i = 0; i < a.count(); ++i) out.push_back(a.at(i));
  return out;
}

// Per-bin chromaticity as intensity.csv writes it (0 where the bin is dark).
std::vector<double> chromaticity(const IntensityGrid& g, bool wantX) {
  std::vector<double> out(g.Y.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const double s = g.X[i] + g.Y[i] + g.Z[i];
    out[i] = s > 0 ? (wantX ? g.X[i] : g.Y[i]) / s : 0;
  }
  return out;
}

void bindIntensity(py::module_& m) {
  py::class_<IntensityView>(m, "Intensity", "The far field on its (H, V) grid: arrays indexed [v, h].")
      .def_property_readonly(
          "h_deg", [](const IntensityView& v) { return toArray(axisValues(v.grid().h), {v.grid().h.count()}); },
          "H of each column, degrees.")
      .def_property_readonly(
          "v_deg", [](const IntensityView& v) { return toArray(axisValues(v.grid().v), {v.grid().v.count()}); },
          "V of each row, degrees.")
      .def_property_readonly(
          "cd", [](const IntensityView& v) { return v.table(v.grid().Y); },
          "Luminous intensity, cd, shape (len(v_deg), len(h_deg)).")
      .def_property_readonly(
          "rel_noise", [](const IntensityView& v) { return v.table(v.grid().relNoise); },
          "Relative standard error of cd per bin (1 = 100 %).")
      .def_property_readonly(
          "x", [](const IntensityView& v) { return v.table(chromaticity(v.grid(), true)); },
          "CIE 1931 x per bin (0 where dark).")
      .def_property_readonly(
          "y", [](const IntensityView& v) { return v.table(chromaticity(v.grid(), false)); },
          "CIE 1931 y per bin (0 where dark).")
      .def_property_readonly(
          "xyz_cd",
          [](const IntensityView& v) {
            const IntensityGrid& g = v.grid();
            return stack(g.X, g.Y, g.Z, g.v.count(), g.h.count());
          },
          "Tristimulus X, Y (= cd), Z per bin, cd, shape (len(v_deg), len(h_deg), 3).")
      .def_property_readonly(
          "solid_angle_sr",
          [](const IntensityView& v) {
            const IntensityGrid& g = v.grid();
            std::vector<double> sr;
            for (int iv = 0; iv < g.v.count(); ++iv)
              for (int ih = 0; ih < g.h.count(); ++ih) sr.push_back(g.binSolidAngle(ih, iv));
            return v.table(sr);
          },
          "Solid angle of each bin, sr.")
      .def_property_readonly("convention", [](const IntensityView& v) { return toString(v.grid().convention); })
      .def_property_readonly(
          "chromaticity_sigma", [](const IntensityView& v) { return finiteOrNone(v.grid().chromaticitySigma); },
          "Standard error of the lamp's (x, y), xy units (None while unknown).")
      .def(
          "at",
          [](const IntensityView& v, double h, double vv) {
            int ih = 0, iv = 0;
            if (!regulation::binCentredOn(v.grid(), HV{h, vv}, ih, iv))
              throw py::key_error("no bin centred on H " + numberText(h) + ", V " + numberText(vv) + " deg");
            return v.grid().intensity(ih, iv);
          },
          py::arg("h_deg"), py::arg("v_deg"), "Intensity of the bin centred on (H, V), cd.")
      .def("__repr__", [](const IntensityView& v) {
        const IntensityGrid& g = v.grid();
        return "Intensity(h_deg " + g.h.toString() + ", v_deg " + g.v.toString() + ", " + toString(g.convention) + ")";
      });
}

void bindImage(py::module_& m) {
  py::class_<ImageView>(m, "Image", "A lit-appearance image: arrays indexed [row, column] from the top-left pixel.")
      .def_property_readonly("name", [](const ImageView& v) { return v.image().name; })
      .def_property_readonly(
          "xyz",
          [](const ImageView& v) {
            const ImageResult& i = v.image();
            return stack(i.X, i.Y, i.Z, i.height, i.width);
          },
          "Tristimulus X, Y (luminance), Z per pixel, cd/m², shape (height, width, 3).")
      .def_property_readonly(
          "luminance_cd_m2", [](const ImageView& v) { return v.plane(v.image().Y); },
          "Luminance, cd/m², shape (height, width).")
      .def_property_readonly(
          "rel_noise", [](const ImageView& v) { return v.plane(v.image().relNoise); },
          "Relative standard error of the luminance per pixel (0 where dark).")
      .def_property_readonly("width", [](const ImageView& v) { return v.image().width; })
      .def_property_readonly("height", [](const ImageView& v) { return v.image().height; })
      .def_property_readonly(
          "pixel_mm",
          [](const ImageView& v) {
            return v.image().pixelMm > 0 ? py::object(py::float_(v.image().pixelMm)) : py::none();
          },
          "Pixel size, mm (None for a perspective image).")
      .def_property_readonly(
          "extent_mm",
          [](const ImageView& v) -> py::object {
            const ImageResult& i = v.image();
            if (!(i.pixelMm > 0)) return py::none();
            const double w = i.width * i.pixelMm / 2, h = i.height * i.pixelMm / 2;
            return py::make_tuple(-w, w, -h, h);
          },
          "(left, right, bottom, top) in mm about the image centre, for matplotlib's imshow(extent=...).")
      .def_property_readonly(
          "intensity_cd",
          [](const ImageView& v) {
            return v.image().pixelMm > 0 ? py::object(py::float_(v.image().intensity.cd)) : py::none();
          },
          "I = Σ L·A over the pixels, cd (orthographic images).")
      .def_property_readonly("intensity_sigma_cd",
                             [](const ImageView& v) {
                               return v.image().pixelMm > 0 ? py::object(py::float_(v.image().intensity.sigma))
                                                            : py::none();
                             })
      .def_property_readonly(
          "path_classes", [](const ImageView& v) { return pathClassesOf(v.image().pathClasses); },
          "With trace: path_classes, the image's light by the parts it went through: per class the mean "
          "luminance it adds over the image (cd/m²), its share, where it lands (pixels); else None.")
      .def_property_readonly("passes", [](const ImageView& v) { return v.image().passes; })
      .def_property_readonly("photons", [](const ImageView& v) { return v.image().photons; })
      .def_property_readonly(
          "photons_per_pass", [](const ImageView& v) { return v.image().photonsPerPass; },
          "Photons of each group of a pass (the plan's balance, or image_photons_per_pass); 0 without photons.")
      .def_property_readonly(
          "noise", [](const ImageView& v) { return finiteOrNone(v.image().noise); },
          "RMS relative error over the lit pixels.")
      .def_property_readonly("seconds", [](const ImageView& v) { return v.image().seconds; })
      .def_property_readonly("stopped_by", [](const ImageView& v) { return toString(v.image().reason); })
      .def_property_readonly("method", [](const ImageView& v) { return toString(v.image().plan.method); })
      .def_property_readonly(
          "stats",
          [](const ImageView& v) {
            const ImageStats& s = v.image().stats;
            py::dict d;
            d["mean_cd_m2"] = s.meanCdM2;
            d["max_cd_m2"] = s.maxCdM2;
            d["mean_all_cd_m2"] = s.meanAllCdM2;
            d["uniformity_min_max"] = s.uniformityMinMax;
            d["uniformity_min_mean"] = s.uniformityMinMean;
            d["lit_pixels"] = s.litPixels;
            d["lit_threshold_cd_m2"] = s.litThresholdCdM2;
            return d;
          },
          "Luminance statistics over the lit pixels (Y ≥ 5 % of the 99.5th percentile), cd/m².")
      .def("__repr__", [](const ImageView& v) {
        const ImageResult& i = v.image();
        return "Image('" + i.name + "', " + std::to_string(i.width) + "x" + std::to_string(i.height) + ", " +
               std::to_string(i.passes) + " passes)";
      });
}

// One function of a `functions:` scene: its far field and its check.
struct FunctionView {
  ResultPtr result;
  size_t index = 0;
};

void bindFunction(py::module_& m) {
  py::class_<FunctionView>(m, "Function", "One function of a lamp: its far field and its regulation's check.")
      .def_property_readonly("name",
                             [](const FunctionView& f) { return f.result->outcome().scene.functions[f.index].name; })
      .def_property_readonly(
          "intensity",
          [](const FunctionView& f) {
            return IntensityView{f.result, f.index};
          },
          "The function's far field: the traced tallies recombined with its flux factors.")
      .def(
          "check",
          [](const FunctionView& f, double confidence) { return f.result->checkFunction(f.index, confidence); },
          py::arg("confidence") = 0.95, "The function against its own regulation; returns Verdicts.")
      .def_property_readonly(
          "verdicts", [](const FunctionView& f) { return f.result->checkFunction(f.index, 0.95); }, "check() at 95 %.")
      .def("__repr__", [](const FunctionView& f) {
        return "Function('" + f.result->outcome().scene.functions[f.index].name + "')";
      });
}

py::dict functionsOf(const ResultPtr& r) {
  py::dict d;
  if (r->outcome().functionGrids.empty()) return d;
  for (size_t i = 0; i < r->outcome().scene.functions.size(); ++i)
    d[py::str(r->outcome().scene.functions[i].name)] = FunctionView{r, i};
  return d;
}

py::dict imagesOf(const ResultPtr& r) {
  py::dict d;
  for (size_t i = 0; i < r->outcome().images.size(); ++i) d[py::str(r->outcome().images[i].name)] = ImageView{r, i};
  return d;
}

py::dict energyOf(const ProgressiveSummary& s) {
  const double k = s.passes > 0 ? 1.0 / double(s.passes) : 0.0;
  py::dict d;
  d["emitted"] = s.energy.emitted * k;
  d["escaped"] = s.energy.escaped * k;
  d["escaped_into_grid"] = s.energy.escapedInGrid * k;
  d["absorbed"] = s.energy.absorbed * k;
  d["bounce_limit"] = s.energy.bounceLimit * k;
  d["leaked"] = s.energy.leaked * k;
  return d;
}

void bindResult(py::module_& m) {
  py::class_<ApiResult, ResultPtr>(m, "Result", "One run of a Scene: its far field, images, verdicts and files.")
      .def_property_readonly(
          "intensity",
          [](const ResultPtr& r) -> py::object {
            if (!r->outcome().intensity) return py::none();
            return py::cast(IntensityView{r, std::nullopt});
          },
          "The far field (None without an intensity detector).")
      .def_property_readonly("images", &imagesOf, "The lit-appearance images by name.")
      .def_property_readonly("functions", &functionsOf,
                             "With functions: in the scene, each function by name (Function: .intensity, .check()).")
      .def_property_readonly("illuminance", &illuminanceOf, "The illuminance receivers' maps by name.")
      .def_property_readonly(
          "part_irradiance", &partIrradianceOf,
          "Absorbed power on the chosen parts (as part_irradiance.csv), None without detectors.part_irradiance.")
      .def_property_readonly(
          "path_classes", &pathClassesByDetector,
          "With trace: path_classes, each detector's light by path class ('far_field', the receivers' names, "
          "'image:<name>').")
      .def_property_readonly(
          "passes", [](const ResultPtr& r) { return r->outcome().summary.passes; }, "Far-field passes.")
      .def_property_readonly(
          "photons", [](const ResultPtr& r) { return r->outcome().summary.photons; }, "Far-field photons.")
      .def_property_readonly(
          "noise", [](const ResultPtr& r) { return finiteOrNone(r->outcome().summary.noise); },
          "Far field: rms relative standard error of the brightest 10 % of bins.")
      .def_property_readonly(
          "seconds", [](const ResultPtr& r) { return r->outcome().summary.seconds; }, "Far-field tracing time, s.")
      .def_property_readonly(
          "stopped_by", [](const ResultPtr& r) { return toString(r->outcome().summary.reason); },
          "Why the far field stopped: noise_target_reached, verdicts_decided, time_limit, pass_limit or interrupted.")
      .def_property_readonly("interrupted", [](const ResultPtr& r) { return r->outcome().interrupted(); })
      .def_property_readonly(
          "interrupted_in", [](const ResultPtr& r) { return r->outcome().interruptedIn; },
          "Where Ctrl-C stopped the run ('' when it finished).")
      .def_property_readonly(
          "plan", [](const ResultPtr& r) { return describe(r->outcome().plan); },
          "The run plan, as the command line prints it.")
      .def_property_readonly(
          "energy_lm_per_pass", [](const ResultPtr& r) { return energyOf(r->outcome().summary); },
          "Where the light of one far-field pass went, lm (as run.json).")
      .def_property_readonly("timing", [](const ResultPtr& r) { return r->timing(); })
      .def_property_readonly("scene_path", &ApiResult::scenePath)
      .def(
          "check",
          [](const ResultPtr& r, double confidence, std::optional<std::string> standard,
             std::optional<std::string> function, std::optional<std::string> category,
             std::optional<std::string> color) -> py::object {
            if (!r->outcome().scene.functions.empty() && !standard && !function && !category && !color)
              return py::cast(r->checkLamp(confidence));
            return py::cast(r->check(
                {confidence, std::move(standard), std::move(function), std::move(category), std::move(color)}));
          },
          py::arg("confidence") = 0.95, py::arg("standard") = py::none(), py::arg("function") = py::none(),
          py::arg("category") = py::none(), py::arg("color") = py::none(),
          "Checks the far field against the scene's regulation (or the one named here, fields overriding the "
          "scene's block) at the given two-sided confidence; returns Verdicts. With functions: in the scene and no "
          "regulation named, checks every function and ratio; returns LampVerdicts.")
      .def(
          "save", [](const ResultPtr& r, const std::string& dir, std::optional<bool> report) { r->save(dir, report); },
          py::arg("dir"), py::arg("report") = py::none(),
          "Writes the command line's files into dir: image_<name>.exr/.png/_luminance.png, intensity.csv/.ies, "
          "run.json, and with report (default: when the scene has a regulation and the run finished) "
          "report.json/.html, as evaluate does.")
      .def("__repr__", [](const ResultPtr& r) {
        const ProgressiveSummary& s = r->outcome().summary;
        return "Result(" + std::to_string(s.passes) + " passes, " + std::to_string(s.photons) + " photons, noise " +
               numberText(s.noise) + ", " + std::to_string(r->outcome().images.size()) + " images, stopped by " +
               toString(s.reason) + ")";
      });
}

}  // namespace

void bindResults(py::module_& m) {
  bindIntensity(m);
  bindFunction(m);
  bindImage(m);
  bindResult(m);
  py::class_<app::RunProgress>(m, "Progress", "What a progress callback is given after every pass.")
      .def_readonly("stage", &app::RunProgress::stage, "'far field' or \"image 'name'\".")
      .def_readonly("passes", &app::RunProgress::passes)
      .def_readonly("photons", &app::RunProgress::photons)
      .def_property_readonly(
          "noise", [](const app::RunProgress& p) { return finiteOrNone(p.noise); },
          "Far field: rms relative error at the brightest 10 % of bins; None for images.")
      .def_readonly("seconds", &app::RunProgress::seconds, "Since the stage began, s.")
      .def("__repr__", [](const app::RunProgress& p) {
        return "Progress(" + p.stage + ", pass " + std::to_string(p.passes) + ", " + std::to_string(p.photons) +
               " photons, " + numberText(p.seconds) + " s)";
      });
  py::class_<RunTiming>(
      m, "Timing", "What a run cost beyond tracing, since the previous run of its Scene (the first counts the load).")
      .def_readonly("imports", &RunTiming::imports, "Scene file reads with their CAD import.")
      .def_readonly("import_s", &RunTiming::importSeconds, "Seconds spent on them.")
      .def_readonly("bvh_builds", &RunTiming::bvhBuilds, "Embree BVH builds.")
      .def_readonly("bvh_s", &RunTiming::bvhSeconds, "Seconds spent on them.")
      .def_readonly("trace_s", &RunTiming::traceSeconds, "Seconds of the run itself (far field and images).")
      .def("__repr__", [](const RunTiming& t) {
        return "Timing(imports=" + std::to_string(t.imports) + ", import_s=" + numberText(t.importSeconds) +
               ", bvh_builds=" + std::to_string(t.bvhBuilds) + ", bvh_s=" + numberText(t.bvhSeconds) +
               ", trace_s=" + numberText(t.traceSeconds) + ")";
      });
}

}  // namespace lampyris::python
