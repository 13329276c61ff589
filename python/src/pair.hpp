// Two feet of one walker tracked together (pipeline::track_pair): footnav.track_pair.
#pragma once

#include <pybind11/pybind11.h>

namespace footnav::python {

namespace py = pybind11;

/// The class PairResult and the functions _track_pair, _same_recording.
void register_pair(py::module_& m);

}  // namespace footnav::python
