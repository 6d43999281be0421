// Verdicts of a regulation check (result.check()): the lamp's verdict, every test point with
// its limits, value and margin, the SAE groups, the rules over many directions, the colour.
// The fields and their meaning are report.json's (libs/regulation/checker.h states them).
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.h"
#include "conversions.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/governing.h"

namespace lampyris::python {

namespace {

using namespace lampyris::regulation;

py::object limitOrNone(double v) { return std::isfinite(v) ? py::object(py::float_(v)) : py::none(); }

// The point, group or rule with the smallest margin and the limit it is against (governing.h).
py::object governingOf(const Verdicts& v) {
  const auto g = governing(v);
  if (!g) return py::dict();
  return py::dict(py::arg("kind") = g->kind, py::arg("name") = g->name, py::arg("limit") = g->limit,
                  py::arg("margin") = g->margin, py::arg("margin_half_width") = g->marginHalfWidth,
                  py::arg("verdict") = toString(g->verdict));
}

double smallestMargin(const Verdicts& v) {
  const auto g = governing(v);
  return g ? g->margin : double(INFINITY);
}

void bindPoint(py::module_& m) {
  py::class_<PointResult>(m, "PointVerdict",
                          "One test point: its limits, the value found, margin (> 0 passes) and verdict.")
      .def_property_readonly("name", [](const PointResult& p) { return p.point.name; })
      .def_property_readonly("h_deg", [](const PointResult& p) { return p.point.at.hDeg; })
      .def_property_readonly("v_deg", [](const PointResult& p) { return p.point.at.vDeg; })
      .def_property_readonly(
          "min_cd", [](const PointResult& p) { return p.point.minCd; }, "Minimum checked, cd (0: none).")
      .def_property_readonly("nominal_min_cd", [](const PointResult& p) { return p.point.nominalMinCd; })
      .def_property_readonly(
          "max_cd", [](const PointResult& p) { return limitOrNone(p.point.maxCd); },
          "Maximum checked, cd (None: none).")
      .def_readonly("value_cd", &PointResult::valueCd)
      .def_readonly("rel_noise", &PointResult::relNoise)
      .def_readonly("half_width_cd", &PointResult::halfWidthCd, "z·σ at the check's confidence, cd.")
      .def_readonly("margin", &PointResult::margin, "value/min − 1 (or 1 − value/max when the maximum governs).")
      .def_readonly("margin_half_width", &PointResult::marginHalfWidth)
      .def_property_readonly("governed_by", [](const PointResult& p) { return p.governedByMax ? "max" : "min"; })
      .def_readonly("passed_via_group", &PointResult::passedViaGroup)
      .def_property_readonly("verdict", [](const PointResult& p) { return toString(p.verdict); })
      .def("__repr__", [](const PointResult& p) {
        return "PointVerdict('" + p.point.name + "', value_cd=" + numberText(p.valueCd) +
               ", margin=" + numberText(p.margin) + ", " + toString(p.verdict) + ")";
      });
}

void bindGroupRuleColor(py::module_& m) {
  py::class_<GroupResult>(m, "GroupVerdict", "An SAE group of points: its total against the group minimum.")
      .def_readonly("name", &GroupResult::name)
      .def_readonly("total_cd", &GroupResult::totalCd)
      .def_readonly("min_total_cd", &GroupResult::minTotalCd)
      .def_readonly("half_width_cd", &GroupResult::halfWidthCd)
      .def_readonly("margin", &GroupResult::margin)
      .def_readonly("margin_half_width", &GroupResult::marginHalfWidth)
      .def_property_readonly("verdict", [](const GroupResult& g) { return toString(g.verdict); });
  py::class_<RuleResult>(
      m, "RuleVerdict",
      "A rule over many directions (field of visibility, maximum everywhere), by its worst direction.")
      .def_readonly("name", &RuleResult::name)
      .def_readonly("description", &RuleResult::description)
      .def_readonly("directions", &RuleResult::directions)
      .def_property_readonly("worst_h_deg", [](const RuleResult& r) { return r.worst.hDeg; })
      .def_property_readonly("worst_v_deg", [](const RuleResult& r) { return r.worst.vDeg; })
      .def_readonly("worst_value_cd", &RuleResult::worstValueCd)
      .def_readonly("limit_cd", &RuleResult::limitCd)
      .def_readonly("margin", &RuleResult::margin)
      .def_readonly("margin_half_width", &RuleResult::marginHalfWidth)
      .def_readonly("failed", &RuleResult::failed)
      .def_readonly("undecided", &RuleResult::undecided)
      .def_property_readonly("verdict", [](const RuleResult& r) { return toString(r.verdict); });
  py::class_<ColorResult>(m, "ColorVerdict", "The lamp's chromaticity against the colour's boundary.")
      .def_readonly("known", &ColorResult::known)
      .def_readonly("x", &ColorResult::x)
      .def_readonly("y", &ColorResult::y)
      .def_readonly("sigma", &ColorResult::sigma, "Standard error of (x, y), xy units.")
      .def_readonly("region", &ColorResult::region)
      .def_property_readonly(
          "lines",
          [](const ColorResult& c) {
            py::list out;
            for (const auto& l : c.lines)
              out.append(py::dict(py::arg("name") = l.name, py::arg("line") = l.line, py::arg("distance") = l.distance,
                                  py::arg("verdict") = toString(l.verdict)));
            return out;
          },
          "Each boundary line: its signed distance (positive inside) and verdict.")
      .def_property_readonly("verdict", [](const ColorResult& c) { return toString(c.verdict); });
}

}  // namespace

void bindVerdicts(py::module_& m) {
  bindPoint(m);
  bindGroupRuleColor(m);
  py::class_<Verdicts>(
      m, "Verdicts", "A regulation check: .verdict ('pass', 'fail' or 'undecided'), .points, .groups, .rules, .color.")
      .def_property_readonly("verdict", [](const Verdicts& v) { return toString(v.verdict); })
      .def_property_readonly("passed", [](const Verdicts& v) { return v.verdict == Verdict::Pass; })
      .def_readonly("points", &Verdicts::points)
      .def_readonly("groups", &Verdicts::groups)
      .def_readonly("rules", &Verdicts::rules)
      .def_readonly("color", &Verdicts::color)
      .def_property_readonly("regulation", [](const Verdicts& v) { return v.regulation.title(); })
      .def_property_readonly("confidence", [](const Verdicts& v) { return v.options.confidence; })
      .def_property_readonly("min_margin", &smallestMargin,
                             "The smallest margin over points, groups and rules (> 0: all pass).")
      .def_property_readonly(
          "governing", &governingOf,
          "The point, group or rule of the smallest margin: {kind, name, limit, margin, margin_half_width, verdict}.")
      .def(
          "point",
          [](const Verdicts& v, const std::string& name) {
            for (const auto& p : v.points)
              if (p.point.name == name) return p;
            throw py::key_error("found no test point '" + name + "'");
          },
          py::arg("name"), "The test point of that name ('H-V', '5U-20L').")
      .def("__str__",
           [](const Verdicts& v) { return v.regulation.title() + ": " + toString(v.verdict) + "\n" + v.toString(); })
      .def("__repr__", [](const Verdicts& v) {
        return "Verdicts(" + v.regulation.title() + ": " + toString(v.verdict) +
               ", min_margin=" + numberText(smallestMargin(v)) + ")";
      });
}

}  // namespace lampyris::python
