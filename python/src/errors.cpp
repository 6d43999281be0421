#include "errors.h"

#include "bindings.h"

#include <algorithm>

namespace lampyris::python {

namespace {

// The exception classes, created once by bindErrors and kept for the life of the interpreter.
PyObject* gInputError = nullptr;
PyObject* gInterrupted = nullptr;

// The CLI's "lampyris: <line>" without its prefix: one line, whatever the message held.
std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

[[noreturn]] void raise(PyObject* type, const py::object& instance) {
  PyErr_SetObject(type, instance.ptr());
  throw py::error_already_set();
}

}  // namespace

void bindErrors(py::module_& m) {
  gInputError = PyErr_NewExceptionWithDoc(
      "lampyris.InputError",
      "Bad input, with the command line's one-line message: 'file:line:col: found X, expected Y'.\n"
      "Attributes: file (str, '' when not about a file), line and column (int, 0 when unknown).",
      PyExc_ValueError, nullptr);
  gInterrupted = PyErr_NewExceptionWithDoc(
      "lampyris.Interrupted",
      "Ctrl-C stopped a run after its current pass, as the command line stops. Attribute result: "
      "the Result traced so far (its interrupted_in says where it stopped).",
      PyExc_KeyboardInterrupt, nullptr);
  m.add_object("InputError", py::handle(gInputError));
  m.add_object("Interrupted", py::handle(gInterrupted));
}

void raiseInputError(const Error& e) {
  py::object exc = py::reinterpret_borrow<py::object>(gInputError)(oneLine(e.toString()));
  exc.attr("file") = e.file;
  exc.attr("line") = e.line;
  exc.attr("column") = e.column;
  raise(gInputError, exc);
}

void raiseInputError(const std::string& message) { raiseInputError(Error{"", 0, 0, message}); }

void raiseInterrupted(const std::string& message, py::object result) {
  py::object exc = py::reinterpret_borrow<py::object>(gInterrupted)(message);
  exc.attr("result") = std::move(result);
  raise(gInterrupted, exc);
}

}  // namespace lampyris::python
