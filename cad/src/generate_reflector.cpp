// Placeholder until the generator lands: refuses with a clear error.
#include "generators.h"

namespace lampyris::cad::detail {

Result<TopoDS_Shape> makeReflector(const ReflectorSpec&) {
  return makeError("", 0, "generate: reflector is not built yet");
}

}  // namespace lampyris::cad::detail
