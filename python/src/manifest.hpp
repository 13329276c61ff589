// footnav._read_manifest: a manifest's recordings as plain dicts, read and checked by the same
// code as `footnav eval --manifest`, so that the cohort in Python resolves paths and formats
// exactly as the command line does.
#pragma once

#include <pybind11/pybind11.h>

namespace footnav::python {

namespace py = pybind11;

/// Adds _read_manifest to the module.
void register_manifest(py::module_& m);

}  // namespace footnav::python
