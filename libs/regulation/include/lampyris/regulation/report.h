#pragma once
// report.json and report.html (their content: docs/scene-file.md, "Output files") from a
// checker's Verdicts.
//
// report.json: {"verdict", "regulation": {standard, function, category, color, file, source,
// status, convention, point_rule}, "confidence", "margin_definition", "points": [{name, h_deg,
// v_deg, min_cd, max_cd (null when none), nominal_min_cd, value_cd, rel_noise, half_width_cd,
// margin, margin_half_width, verdict, group, passed_via_group}], "zones": [{name, total_cd,
// min_total_cd, half_width_cd, margin, margin_half_width, verdict}], "rules": [{name,
// description, directions, worst_h_deg, worst_v_deg, worst_value_cd, limit_cd, margin,
// margin_half_width, failed, undecided, verdict}], "not_checked": [{rule, reason}], "color":
// {x, y, sigma, region, verdict, lines: [{name, line, distance, verdict}]}, "context": {...}}.
// Numbers that are unknown are null.
//
// report.html: one self-contained page (no external resource, no script): the verdict at the
// top, an isocandela plot in (H, V) with every test point coloured by verdict, the table of
// points, groups and rules, the CIE 1931 diagram with the boundary and the lamp's (x, y), the
// lit-appearance images (each view a PNG embedded as base64, shown pixel for pixel, with its
// caption, in a <figure class='image-view'>; the figures in <table class='image-figures'>) and
// the caller's context (run plan, settings,
// versions, times). With a tolerance study (ReportContext::tolerance), a section
// <section id='tolerance'> before the run details: its summary (the yield with its interval),
// its table, and per chosen test point an inline SVG histogram of the point's intensity over the
// samples with its limits marked (<figure class='tolerance-histogram'>).
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/lamp.h"

namespace lampyris::regulation {

struct ReportContext {
  std::string title;  // "Sample tail lamp"; default: the regulation's title
  // Ordered key/value pairs shown in the page and copied to report.json "context": settings,
  // versions, times ("seconds": "42.1"). Values are text.
  std::vector<std::pair<std::string, std::string>> info;
  std::string runPlan;  // preformatted text (the run plan as printed), may be empty
  // A lit-appearance image: its views (PNG files, embedded; a missing file is an error), each
  // with its caption (what it shows, at which exposure or scale, in cd/m²), and its figures
  // (uniformity, noise: label and value with its unit), shown as a table beside the views.
  struct ImageView {
    std::string caption, pngPath;
  };
  struct Image {
    std::string title;  // "image 'hv'"
    std::vector<ImageView> views;
    std::vector<std::pair<std::string, std::string>> figures;
    std::string function = {};  // a lamp's function it shows (its report section); "": the lamp's
  };
  std::vector<Image> images;
  // A tolerance study (`lampyris tolerance`): text is escaped by the page.
  struct Histogram {
    std::string title, caption;  // "H-V", "pass 55 % of 2000 samples"
    std::vector<double> valuesCd;
    double minCd = 0, maxCd = INFINITY;  // the limits marked (0 / ∞: none)
  };
  struct ToleranceStudy {
    std::string summary;  // "yield 0.55 (95 % interval 0.52 … 0.58) over 2000 samples"
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::vector<Histogram> histograms;
    std::string note;  // how the samples were drawn and traced
  };
  std::optional<ToleranceStudy> tolerance;
};

std::string reportJson(const Verdicts& verdicts, const ReportContext& context);
// The confidence the verdicts carry, as the report states it: level, interval factor, how the
// noise was estimated and with how many degrees of freedom.
std::string confidenceLine(const Verdicts& verdicts);
Result<std::string> reportHtml(const Verdicts& verdicts, const IntensityGrid& grid, const ReportContext& context);

// Writes DIR/report.json and DIR/report.html, each whole or not at all.
Status writeReports(const std::string& dir, const Verdicts& verdicts, const IntensityGrid& grid,
                    const ReportContext& context);

// A lamp of several functions (DESIGN.md section 9; lamp.h).
//
// report.json: {"verdict", "title", "confidence", "z", "noise_method", "noise_dof" (of the first
// function: one trace, the same for all), "margin_definition", "functions": [{name, verdict,
// regulation, points, zones, rules, not_checked (the entries the lamp does not cover), color (as
// the single-function report), and failed_lamps: [{lamp, verdict, points, zones, rules}] when the
// function was checked with one lamp failed}], "ratios": [{rule, description, cite, status,
// numerator, denominator, directions, worst_point, worst_h_deg, worst_v_deg, numerator_cd,
// denominator_cd, ratio, required_ratio, margin, margin_half_width, failed, undecided,
// verdict}], "context"}.
//
// report.html: one self-contained page: the lamp verdict at the top with a line per function and
// ratio, a <section id='ratios'> table, then per function a <section class='function'
// id='function-<name>'> with its verdict, isocandela plot, points, zones and rules tables, its
// failed-lamp checks, its not-checked list and its colour diagram (the ids inside prefixed
// with "<name>-": id='stop-points'); the images once, the tolerance study, the run details.
// `grids` are the functions' grids in the order of lamp.functions.
std::string lampReportJson(const LampVerdicts& lamp, const ReportContext& context);
Result<std::string> lampReportHtml(const LampVerdicts& lamp, const std::vector<IntensityGrid>& grids,
                                   const ReportContext& context);
// Writes DIR/report.json and DIR/report.html, each whole or not at all.
Status writeLampReports(const std::string& dir, const LampVerdicts& lamp, const std::vector<IntensityGrid>& grids,
                        const ReportContext& context);

}  // namespace lampyris::regulation
