#pragma once
// Small text helpers shared by the readers: whole-file reads, strict number parsing, splitting.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lampyris/core/error.h"

namespace lampyris {

Result<std::string> readWholeFile(const std::string& path);
// Strict: the whole token must be a finite or infinite number (no trailing junk).
std::optional<double> parseDouble(std::string_view s);
std::optional<long> parseInt(std::string_view s);
std::string_view trim(std::string_view s);
// Splits on any of the delimiter characters, dropping empty fields when `skipEmpty`.
std::vector<std::string_view> splitAny(std::string_view s, std::string_view delims, bool skipEmpty);
std::vector<std::string_view> splitLines(std::string_view text);  // handles \n, \r\n, \r
std::string toLower(std::string_view s);
// Text for HTML: &, <, > and " escaped.
std::string htmlEscape(std::string_view s);
// A number as printf's %g writes it ("0.9", "1e-06"), for messages.
std::string toShortString(double v);
// Writes `content` to `path` through a temporary name and a rename: whole or not at all.
Status writeFileAtomically(const std::string& path, std::string_view content);

}  // namespace lampyris
