// What a run found on its receivers: illuminance maps (Illuminance), absorbed power on parts
// (PartIrradiance) and the stray-light path classes of each detector (PathClasses), with the
// same figures and units as run.json and the CSV files.
#include <pybind11/stl.h>

#include "api_result.h"
#include "bindings.h"
#include "conversions.h"
#include "receiver_views.h"

namespace lampyris::python {

namespace {

using ResultPtr = std::shared_ptr<ApiResult>;

struct IlluminanceView {
  ResultPtr result;
  size_t index = 0;
  [[nodiscard]] const IlluminanceMap& map() const { return result->outcome().illuminance[index]; }
  [[nodiscard]] py::array_t<double> plane(const std::vector<double>& values) const {
    return toArray(values, {map().cellsV, map().cellsU});
  }
};

// Cell centres along one axis, mm from the receiver's centre: u left to right, v top to bottom
// (the rows' order).
std::vector<double> cellCentres(int cells, double sizeMm, bool topDown) {
  std::vector<double> out;
  for (int i = 0; i < cells; ++i) {
    const double c = (double(i) + 0.5) / double(cells) * sizeMm - sizeMm / 2;
    out.push_back(topDown ? -c : c);
  }
  return out;
}

// A class's row; on an image (its measure the mean luminance it adds) in cd/m² and pixels.
py::dict pathClassRow(const PathClassReport::Row& row, const PathClassReport& report) {
  py::dict d;
  d["name"] = row.name;
  d["parts"] = row.parts;
  d["events"] = row.events;
  d["share"] = row.result.share;
  if (report.measure == PathClassReport::Measure::ImageLuminance) {
    d["mean_luminance_cd_m2"] = row.result.lm;
    d["sigma_cd_m2"] = row.result.sigmaLm;
    if (report.cdPerImageLuminance > 0) d["intensity_cd"] = row.result.lm * report.cdPerImageLuminance;
    d["centroid_px"] = py::make_tuple(row.result.uMm, row.result.vMm);
    d["rms_radius_px"] = row.result.rmsMm;
    return d;
  }
  d["lm"] = row.result.lm;
  d["sigma_lm"] = row.result.sigmaLm;
  if (report.onReceiver) {
    d["centroid_mm"] = py::make_tuple(row.result.uMm, row.result.vMm);
    d["rms_radius_mm"] = row.result.rmsMm;
  }
  return d;
}

}  // namespace

py::object pathClassesOf(const std::optional<PathClassReport>& report) {
  if (!report) return py::none();
  py::dict d;
  d["max_visits"] = report->maxVisits;
  d["classes"] = report->classes;
  d["passes"] = report->passes;
  const bool image = report->measure == PathClassReport::Measure::ImageLuminance;
  d[image ? "total_mean_luminance_cd_m2" : "total_lm"] = report->totalLm;
  py::list top;
  for (const auto& row : report->top) top.append(pathClassRow(row, *report));
  d["top"] = top;
  d[image ? "other_mean_luminance_cd_m2" : "other_lm"] = report->otherLm;
  d["other_share"] = report->otherShare;
  return d;
}

namespace {

void bindIlluminance(py::module_& m) {
  py::class_<IlluminanceView>(m, "Illuminance",
                              "An illuminance receiver's map: arrays indexed [row, column] from the top-left cell "
                              "(toward -right, +up), lx.")
      .def_property_readonly("name", [](const IlluminanceView& v) { return v.map().name; })
      .def_property_readonly(
          "lux", [](const IlluminanceView& v) { return v.plane(v.map().Y); },
          "Illuminance per cell, lx, shape (cells along up, cells along right).")
      .def_property_readonly(
          "xyz",
          [](const IlluminanceView& v) {
            const IlluminanceMap& i = v.map();
            return stack(i.X, i.Y, i.Z, i.cellsV, i.cellsU);
          },
          "Tristimulus X, Y (illuminance), Z per cell, lx, shape (rows, columns, 3).")
      .def_property_readonly(
          "rel_noise", [](const IlluminanceView& v) { return v.plane(v.map().relNoise); },
          "Relative standard error of the illuminance per cell (inf where no light came).")
      .def_property_readonly(
          "u_mm",
          [](const IlluminanceView& v) {
            return toArray(cellCentres(v.map().cellsU, v.map().widthMm, false), {v.map().cellsU});
          },
          "Each column's centre along right from the receiver's centre, mm.")
      .def_property_readonly(
          "v_mm",
          [](const IlluminanceView& v) {
            return toArray(cellCentres(v.map().cellsV, v.map().heightMm, true), {v.map().cellsV});
          },
          "Each row's centre along up from the receiver's centre, mm (the top row first).")
      .def_property_readonly(
          "extent_mm",
          [](const IlluminanceView& v) {
            const double w = v.map().widthMm / 2, h = v.map().heightMm / 2;
            return py::make_tuple(-w, w, -h, h);
          },
          "(left, right, bottom, top) in mm about the receiver's centre, for matplotlib's imshow(extent=...).")
      .def_property_readonly("mean_lx", [](const IlluminanceView& v) { return v.map().meanLx; })
      .def_property_readonly("min_lx", [](const IlluminanceView& v) { return v.map().minLx; })
      .def_property_readonly("max_lx", [](const IlluminanceView& v) { return v.map().maxLx; })
      .def_property_readonly(
          "uniformity", [](const IlluminanceView& v) { return v.map().uniformity; }, "min / mean illuminance.")
      .def_property_readonly(
          "flux_lm", [](const IlluminanceView& v) { return v.map().fluxLm; }, "Luminous flux on the receiver, lm.")
      .def_property_readonly("flux_sigma_lm", [](const IlluminanceView& v) { return v.map().fluxSigmaLm; })
      .def_property_readonly(
          "noise", [](const IlluminanceView& v) { return finiteOrNone(v.map().noise); },
          "RMS relative error over the lit cells.")
      .def_property_readonly("passes", [](const IlluminanceView& v) { return v.map().passes; })
      .def_property_readonly("photons", [](const IlluminanceView& v) { return v.map().photons; })
      .def_property_readonly(
          "path_classes", [](const IlluminanceView& v) { return pathClassesOf(v.map().pathClasses); },
          "With trace: path_classes, the receiver's flux by path class (as run.json); else None.")
      .def("__repr__", [](const IlluminanceView& v) {
        const IlluminanceMap& i = v.map();
        return "Illuminance('" + i.name + "', " + std::to_string(i.cellsU) + "x" + std::to_string(i.cellsV) +
               " cells, mean " + numberText(i.meanLx) + " lx)";
      });
}

py::dict partRow(const PartIrradiance& p) {
  py::dict d;
  d["absorbed_w"] = p.absorbedW;
  d["absorbed_sigma_w"] = p.absorbedSigmaW;
  d["peak_w_m2"] = p.peakWm2;
  d["peak_rel_noise"] = finiteOrNone(p.peakRelNoise);
  d["peak_at_mm"] = vecToPython(p.peakAtMm);
  d["patches"] = p.patches;
  d["rel_noise"] = finiteOrNone(p.relNoise());
  return d;
}

}  // namespace

py::dict illuminanceOf(const ResultPtr& r) {
  py::dict d;
  for (size_t i = 0; i < r->outcome().illuminance.size(); ++i)
    d[py::str(r->outcome().illuminance[i].name)] = IlluminanceView{r, i};
  return d;
}

py::object partIrradianceOf(const ResultPtr& r) {
  const auto& result = r->outcome().partIrradiance;
  if (!result) return py::none();
  py::dict parts;
  for (const auto& p : result->parts) parts[py::str(p.part)] = partRow(p);
  py::dict d;
  d["parts"] = parts;
  d["patch_mm"] = result->patchMm;
  d["passes"] = result->passes;
  d["photons"] = result->photons;
  d["noise"] = finiteOrNone(result->noise);
  return d;
}

py::dict pathClassesByDetector(const ResultPtr& r) {
  py::dict d;
  if (r->outcome().farFieldPathClasses) d["far_field"] = pathClassesOf(r->outcome().farFieldPathClasses);
  for (const auto& map : r->outcome().illuminance)
    if (map.pathClasses) d[py::str(map.name)] = pathClassesOf(map.pathClasses);
  for (const auto& img : r->outcome().images)
    if (img.pathClasses) d[py::str("image:" + img.name)] = pathClassesOf(img.pathClasses);
  return d;
}

void bindReceivers(py::module_& m) { bindIlluminance(m); }

}  // namespace lampyris::python
