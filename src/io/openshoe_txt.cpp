// KTH OpenShoe text log (openshoe-txt) of a MicroStrain 3DM-GX2: a few header lines, then
// rows tagged 0xcb (the GX2 "acceleration, angular rate and magnetometer" packet) with 17
// whitespace-separated fields:
//   0 tag, 1-3 a_x..a_z (g), 4-6 w_x..w_z (rad/s), 7 counter, 8 checksum, 9 nr,
//   10 filtered ts (s), 11 unfiltered ts (s), 12 predicted ts (s), 13 freq (Hz),
//   14-16 m_x..m_z (gauss)
// Time is the filtered timestamp (s since 1970: kept as the file has it). "+nan" fields occur.
#include "footnav/core/math/conventions.hpp"
#include "readers.hpp"
#include "table_reader.hpp"

namespace footnav::io::detail {

Result<Recording> read_openshoe_txt(const std::string& path, const SampleStream* stream) {
  auto file = read_whole_file(path, detail::access_for(stream));
  if (!file) return file.error();
  const std::string_view data = file.value().view();
  if (auto e = check_text(path, data, "OpenShoe rows tagged 0xcb with 17 fields")) return *e;
  TableSpec spec;
  spec.delimiter = 0;
  spec.row_tag = "0xcb";
  spec.names = {"tag",     "a_x",  "a_y",            "a_z",              "ar_x",         "ar_y",
                "ar_z",    "Counter", "Checksum",    "Nr",               "Filtered ts",  "Unfiltered ts",
                "Pred. ts", "Freq", "m_x",           "m_y",              "m_z"};
  spec.time.index = 10;
  for (int k = 0; k < 3; ++k) {
    spec.accel[k] = {1 + k, core::kStandardGravity_mps2, -1};
    spec.gyro[k] = {4 + k, 1, -1};
    spec.mag[k] = {14 + k, core::kGaussToMicrotesla, -1};
  }
  RecordingBuilder b(path, "openshoe-txt", stream, &file.value());
  auto r = read_table(data, 0, spec, b);
  if (r.ok() && b.size() == 0)
    return IoError{path, 0, 0, "no rows tagged 0xcb, expected OpenShoe data rows"};
  return r;
}

}  // namespace footnav::io::detail
