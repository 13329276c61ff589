#include "manifest.hpp"

#include <pybind11/stl.h>

#include <string>

#include "footnav/eval/manifest.hpp"

namespace footnav::python {

namespace {

py::list read_manifest(const std::string& path) {
  const eval::Result<eval::Manifest> m = eval::read_manifest(path);
  if (!m) throw py::value_error(m.error);
  py::list out;
  for (const eval::RecordingEntry& r : m.value.recordings) {
    py::list kinds;
    for (const eval::TruthEntry& t : r.truth) kinds.append(t.kind);
    py::dict d;
    d["id"] = r.id;
    d["path"] = r.path.string();
    d["format"] = r.format;
    d["sensor"] = r.sensor.empty() ? py::object(py::none()) : py::object(py::str(r.sensor));
    d["truth"] = kinds;
    out.append(std::move(d));
  }
  return out;
}

}  // namespace

void register_manifest(py::module_& m) {
  m.def("_read_manifest", &read_manifest, py::arg("path"), R"doc(
The recordings of a manifest (schema footnav-manifest/1) as dicts {"id", "path" (resolved
against the manifest's folder), "format", "sensor" (None unless the format has several),
"truth" (the kinds: closed_loop, mocap, ...)}. Raises ValueError naming the file and field.
)doc");
}

}  // namespace footnav::python
