#pragma once
// One writer for the tracer's OpenEXR files (images in cd/m², illuminance maps in lx): X, Y, Z
// as 32-bit float channels, row 0 at the top, with the caller's header attributes; written under
// a temporary name and renamed, so no partial file is left.
#include <string>
#include <utility>
#include <vector>

#include "lampyris/core/error.h"

namespace lampyris {

struct ExrAttributes {
  std::vector<std::pair<std::string, std::string>> strings;
  std::vector<std::pair<std::string, float>> floats;
};

// `what` names the content in an error ("image", "map").
Status writeXyzExr(const std::string& path, int width, int height, const std::vector<double>& X,
                   const std::vector<double>& Y, const std::vector<double>& Z, const ExrAttributes& attributes,
                   const std::string& what);

}  // namespace lampyris
