#pragma once
// Once per process: OpenCASCADE's messenger loses its printers (it writes to stdout, which
// must stay clean for --json), and the STEP reader is told to work in millimetres and to read
// sub-shape names. guardOcct runs a callable and turns OpenCASCADE exceptions into Errors.
#include <exception>
#include <string>
#include <utility>

#include <Standard_Failure.hxx>

#include "lampyris/core/error.h"

namespace lampyris::cad::detail {

void initOcctSession();

template <typename F>
auto guardOcct(const std::string& file, const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Standard_Failure& e) {
    return makeError(
        file, 0,
        what + ": OpenCASCADE " + e.DynamicType()->Name() + ": " + (e.GetMessageString() ? e.GetMessageString() : ""));
  } catch (const std::exception& e) {
    return makeError(file, 0, what + ": " + e.what());
  }
}

}  // namespace lampyris::cad::detail
