// A lamp of several functions (`functions:` in the scene, DESIGN.md section 9): result.check()
// gives LampVerdicts (.verdict, .functions by name, .ratios); result.functions["stop"] gives a
// function's far field (.intensity) and its own check (.check(), .verdicts). The fields and their
// meaning are report.json's (libs/regulation/lamp.h, ratio.h).
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.h"
#include "conversions.h"
#include "lampyris/regulation/lamp.h"

namespace lampyris::python {

namespace {

using namespace lampyris::regulation;

void bindRatio(py::module_& m) {
  py::class_<RatioResult>(m, "RatioVerdict",
                          "A ratio rule between two functions (e.g. UN R148 4.8.3.5 stop / position >= 5:1), "
                          "at its worst direction.")
      .def_readonly("rule", &RatioResult::rule)
      .def_readonly("description", &RatioResult::description)
      .def_readonly("cite", &RatioResult::cite)
      .def_readonly("numerator", &RatioResult::numeratorName)
      .def_readonly("denominator", &RatioResult::denominatorName)
      .def_readonly("directions", &RatioResult::directions)
      .def_property_readonly("worst_h_deg", [](const RatioResult& r) { return r.worst.hDeg; })
      .def_property_readonly("worst_v_deg", [](const RatioResult& r) { return r.worst.vDeg; })
      .def_readonly("numerator_cd", &RatioResult::numeratorCd)
      .def_readonly("denominator_cd", &RatioResult::denominatorCd)
      .def_property_readonly("ratio", [](const RatioResult& r) { return finiteOrNone(r.ratio); })
      .def_readonly("required_ratio", &RatioResult::requiredRatio)
      .def_property_readonly("margin", [](const RatioResult& r) { return finiteOrNone(r.margin); })
      .def_property_readonly("margin_half_width", [](const RatioResult& r) { return finiteOrNone(r.marginHalfWidth); })
      .def_property_readonly("verdict", [](const RatioResult& r) { return toString(r.verdict); })
      .def("__repr__", [](const RatioResult& r) { return "RatioVerdict(" + r.toString() + ")"; });
}

py::dict failedLampsOf(const FunctionVerdicts& f) {
  py::dict d;
  for (const auto& [lamp, v] : f.failedLamps) d[py::str(lamp)] = v;
  return d;
}

void bindFunctionVerdicts(py::module_& m) {
  py::class_<FunctionVerdicts>(m, "FunctionVerdicts", "One function of a lamp: its check and its failed-lamp checks.")
      .def_readonly("name", &FunctionVerdicts::name)
      .def_readonly("verdicts", &FunctionVerdicts::verdicts, "Its regulation's check (Verdicts).")
      .def_property_readonly("failed_lamps", &failedLampsOf,
                             "A \"D\" lamp's minima with each lamp failed: Verdicts by the failed lamp's glob.")
      .def_property_readonly("not_checked",
                             [](const FunctionVerdicts& f) {
                               py::list l;
                               for (const auto& n : f.notChecked) l.append(py::make_tuple(n.rule, n.reason));
                               return l;
                             })
      .def_property_readonly("verdict", [](const FunctionVerdicts& f) { return toString(f.verdict); })
      .def("__repr__", [](const FunctionVerdicts& f) {
        return "FunctionVerdicts('" + f.name + "', " + f.verdicts.regulation.title() + ": " + toString(f.verdict) + ")";
      });
}

}  // namespace

void bindLamp(py::module_& m) {
  bindRatio(m);
  bindFunctionVerdicts(m);
  py::class_<LampVerdicts>(m, "LampVerdicts",
                           "A lamp of several functions: .verdict, .functions (by name), .ratios. It passes only "
                           "when every function and ratio passes.")
      .def_property_readonly("verdict", [](const LampVerdicts& l) { return toString(l.verdict); })
      .def_property_readonly("passed", [](const LampVerdicts& l) { return l.verdict == Verdict::Pass; })
      .def_property_readonly("functions",
                             [](const LampVerdicts& l) {
                               py::dict d;
                               for (const auto& f : l.functions) d[py::str(f.name)] = f;
                               return d;
                             })
      .def_readonly("ratios", &LampVerdicts::ratios)
      .def("__repr__", [](const LampVerdicts& l) {
        return "LampVerdicts(" + toString(l.verdict) + ", " + std::to_string(l.functions.size()) + " functions, " +
               std::to_string(l.ratios.size()) + " ratios)";
      });
}

}  // namespace lampyris::python
