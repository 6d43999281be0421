// Placeholder until the generator lands: refuses with a clear error.
#include "generators.h"

namespace lampyris::cad::detail {

Result<TopoDS_Shape> makePillowLens(const PillowLensSpec&) {
  return makeError("", 0, "generate: pillow_lens is not built yet");
}

}  // namespace lampyris::cad::detail
