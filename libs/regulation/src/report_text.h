#pragma once
// Text helpers shared by the report writers (internal).
#include <string>
#include <string_view>

#include "lampyris/core/text.h"  // htmlEscape

namespace lampyris::regulation::detail {

std::string jsonNumber(double v);  // %.10g, null when not finite
std::string base64(std::string_view bytes);
std::string fmt(double v, int significant = 4);  // "1.23", "∞" for infinity, "–" for NaN

}  // namespace lampyris::regulation::detail
