#pragma once
// What governs a verdict: the point, group, rule (or, for a lamp, ratio) with the smallest
// margin, and the limit that margin is against. The summary line of `evaluate`, report.json's
// `summary` and the Python API's `governing` are this one choice.
#include <optional>
#include <string>

#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/lamp.h"

namespace lampyris::regulation {

struct Governing {
  std::string kind;   // "point", "group", "rule" or "ratio"
  std::string name;   // "H-V", "3", "field_of_visibility", "stop_to_position"; a lamp's "tail: H-V"
  std::string limit;  // what the margin is against: "max 260 cd", "min 60 cd", "total min 380 cd", "ratio 5"
  double margin = 0, marginHalfWidth = 0;
  Verdict verdict = Verdict::Undecided;
};

// None when no item has a finite margin.
std::optional<Governing> governing(const Verdicts& verdicts);
// Over every function (its own items, named "<function>: <item>") and every ratio.
std::optional<Governing> governing(const LampVerdicts& lamp);
// "smallest margin +16.2 % ± 3.1 % at point H-V (max 260 cd)", or "no margin" without one.
std::string marginText(const std::optional<Governing>& g);

}  // namespace lampyris::regulation
