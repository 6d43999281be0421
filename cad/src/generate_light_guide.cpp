// Placeholder until the generator lands: refuses with a clear error.
#include "generators.h"

namespace lampyris::cad::detail {

Result<TopoDS_Shape> makeLightGuide(const LightGuideSpec&) {
  return makeError("", 0, "generate: light_guide is not built yet");
}

}  // namespace lampyris::cad::detail
