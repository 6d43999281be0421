#include "python_callbacks.h"

#include <pybind11/stl.h>

namespace lampyris::python {

void PythonCallbacks::keepPythonError() {
  if (!error_) error_.emplace();  // fetches and clears the set exception
  stop_ = true;
}

std::function<bool()> PythonCallbacks::interrupted() {
  return [this] {
    if (stop_) return true;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) keepPythonError();
    return stop_;
  };
}

std::function<void(const app::RunProgress&)> PythonCallbacks::progress() {
  if (progress_.is_none()) return {};
  return [this](const app::RunProgress& p) {
    if (stop_) return;
    py::gil_scoped_acquire gil;
    try {
      progress_(p);
    } catch (py::error_already_set& e) {
      e.restore();
      keepPythonError();
    }
  };
}

bool PythonCallbacks::keyboardInterrupt() const { return error_ && error_->matches(PyExc_KeyboardInterrupt); }

void PythonCallbacks::raiseOtherError() {
  if (error_ && !keyboardInterrupt()) throw *error_;
}

}  // namespace lampyris::python
