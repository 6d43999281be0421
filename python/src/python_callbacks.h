#pragma once
// A run's callbacks into Python. The run traces with the GIL released; each callback takes it
// for its moment, on the thread that called run(). Ctrl-C (Python's own SIGINT handler, run by
// PyErr_CheckSignals once per pass) and an exception raised by the progress callable both stop
// the run after its current pass, as SIGINT stops the command line; the exception is kept and
// raised once the run has returned.
#include <pybind11/pybind11.h>

#include <functional>
#include <optional>

#include "lampyris/run/run_pipeline.h"

namespace lampyris::python {

namespace py = pybind11;

class PythonCallbacks final {
 public:
  explicit PythonCallbacks(py::object progress) : progress_(std::move(progress)) {}
  PythonCallbacks(const PythonCallbacks&) = delete;
  PythonCallbacks& operator=(const PythonCallbacks&) = delete;

  // For RunOptions (they refer to this object: it must outlive the run).
  std::function<bool()> interrupted();
  std::function<void(const app::RunProgress&)> progress();  // empty without a callable

  // After the run, with the GIL held: was it Ctrl-C (a KeyboardInterrupt)?
  [[nodiscard]] bool keyboardInterrupt() const;
  // Raises the kept exception unless it was a KeyboardInterrupt (or there is none).
  void raiseOtherError();

 private:
  void keepPythonError();  // the GIL held and an exception set
  py::object progress_;
  std::optional<py::error_already_set> error_;
  bool stop_ = false;
};

}  // namespace lampyris::python
