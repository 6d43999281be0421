#pragma once
// The pieces of report.json shared by the single-function report and the lamp report
// (internal): a field, an object, an array of items at an indentation, and each result's object.
#include <optional>
#include <string>
#include <vector>

#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/governing.h"
#include "lampyris/regulation/report.h"

namespace lampyris::regulation::detail {

std::string field(const std::string& key, const std::string& value);  // "\"key\": value"
std::string object(const std::vector<std::string>& fields);           // {a, b} on one line
// Each item on its own line after `indent`, comma-separated.
std::string join(const std::vector<std::string>& items, const std::string& indent);

// A list, one item per line indented two more than `indent`, closed at `indent`.
template <typename T, typename F>
std::string array(const std::vector<T>& items, F toJson, const std::string& indent = "  ") {
  if (items.empty()) return "[]";
  std::vector<std::string> out;
  for (const auto& i : items) out.push_back(toJson(i));
  return "[\n" + join(out, indent + "  ") + indent + "]";
}

std::string regulationJson(const Regulation& r);
std::string pointJson(const PointResult& p);
std::string zoneJson(const GroupResult& g);
std::string ruleJson(const RuleResult& r);
std::string colorJson(const ColorResult& c);
std::string notCheckedJson(const NotChecked& n);
std::string contextJson(const ReportContext& ctx);
// "summary": the verdict, the smallest margin and what governs it (governing.h).
std::string summaryJson(Verdict verdict, const std::optional<Governing>& g);
extern const char* const kMarginDefinition;
// The lamp report's title: the context's, else "Lamp: stop, tail, turn".
std::string lampTitle(const LampVerdicts& lamp,
                      const ReportContext& ctx);  // margin_definition of a single-function report

}  // namespace lampyris::regulation::detail
