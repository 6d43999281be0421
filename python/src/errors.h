#pragma once
// Library errors as Python exceptions. lampyris.InputError (a ValueError) carries the CLI's one
// line ("file:line:col: found …, expected …") as its message and file, line, column as
// attributes; lampyris.Interrupted (a KeyboardInterrupt) carries the result traced so far.
#include <pybind11/pybind11.h>

#include "lampyris/core/error.h"

namespace lampyris::python {

namespace py = pybind11;

// Raises lampyris.InputError with the error's one line.
[[noreturn]] void raiseInputError(const Error& e);
[[noreturn]] void raiseInputError(const std::string& message);
inline void throwIfError(const Status& s) {
  if (!s) raiseInputError(s.error());
}
template <typename T>
T valueOrRaise(Result<T> r) {
  if (!r) raiseInputError(r.error());
  return std::move(*r);
}

// Raises lampyris.Interrupted(message) with `result` as its .result attribute.
[[noreturn]] void raiseInterrupted(const std::string& message, py::object result);

}  // namespace lampyris::python
