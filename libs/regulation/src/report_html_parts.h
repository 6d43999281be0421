#pragma once
// The pieces of report.html shared by the single-function page and the lamp page (internal):
// the style sheet, verdict badges, the tables of points, zones and rules, the not-checked list,
// the colour section, the lit-appearance images and the tolerance study.
#include <string>
#include <vector>

#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/report.h"

namespace lampyris::regulation::detail {

extern const char* const kStyle;  // the page's <style> content
std::string badge(Verdict v);     // a coloured verdict label
std::string pct(double margin);   // "12.3 %", "–" when not finite

std::string pointTable(const Verdicts& v);  // <h2> and <table id='points'>, a row id='point-i' per point
std::string groupTable(const Verdicts& v);  // "" without groups
std::string ruleTable(const Verdicts& v);   // "" without rules
std::string notCheckedList(const std::vector<NotChecked>& list);  // "" when empty
std::string colourSection(const Verdicts& v);                     // with the CIE diagram
Result<std::string> imagesSection(const ReportContext& ctx);      // "" without images; a bad PNG is an error
// The same of some images, under `heading` (an <h2> or <h3>).
Result<std::string> imagesSection(const std::vector<const ReportContext::Image*>& images, const std::string& heading);
std::string toleranceSection(const ReportContext& ctx);  // "" without a study

// `html` with `prefix` put before every id and every url(#…) reference, so that one page can
// hold several functions' sections, each with the single page's ids (id='stop-points').
std::string prefixIds(const std::string& html, const std::string& prefix);

}  // namespace lampyris::regulation::detail
