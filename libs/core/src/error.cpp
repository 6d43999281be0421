#include "lampyris/core/error.h"

#include <cstdio>

namespace lampyris {

std::string Error::toString() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) {
      out += ":" + std::to_string(line);
      if (column > 0) out += ":" + std::to_string(column);
    }
    out += ": ";
  }
  return out + message;
}

Error Error::withContext(const std::string& context) const {
  Error e = *this;
  e.message = context + ": " + message;
  return e;
}

Error makeError(std::string file, int line, std::string message) {
  return Error{std::move(file), line, 0, std::move(message)};
}

Error optionOutOfRange(const std::string& field, double value, const std::string& bound) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return Error{"", 0, 0, "found " + field + " " + text + ", expected " + bound};
}

}  // namespace lampyris
