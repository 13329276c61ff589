// footnav.Tracker: the streaming trackers of the core (PaperTracker, EskfTracker) for samples
// that arrive a few at a time, e.g. from a serial port.
#pragma once

#include <pybind11/pybind11.h>

namespace footnav::python {

namespace py = pybind11;

/// Adds the Tracker class to the module.
void register_tracker(py::module_& m);

}  // namespace footnav::python
