// libFuzzer target of one recording reader, chosen at compile time by FOOTNAV_FUZZ_FORMAT
// ("auto" goes through format recognition). Arbitrary bytes are the file; the reader must
// return a recording or an error, never crash, hang or break the Recording contract; the
// streamed reader must hand over the same samples or give the same error.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "footnav/io/read_recording.hpp"
#include "memory_file.hpp"

#ifndef FOOTNAV_FUZZ_FORMAT
#error "define FOOTNAV_FUZZ_FORMAT to a format name of footnav::io::format_names() or auto"
#endif

namespace {

[[noreturn]] void violated(const char* what) {
  std::fprintf(stderr, "footnav fuzz (%s): %s\n", FOOTNAV_FUZZ_FORMAT, what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  footnav::fuzz::MemoryFile file(data, size);
  if (!file.ok()) return 0;
  footnav::io::ReadOptions options;
  options.format = FOOTNAV_FUZZ_FORMAT;
  if (options.format == "generic-csv") {
    options.columns = "t=0,ax=1,ay=2,az=3,gx=4,gy=5,gz=6,mx=7,my=8,mz=9";
    options.accel_unit = "g";
    options.gyro_unit = "deg/s";
  }
  const auto rec = footnav::io::read_recording(file.path(), options);
  // The streamed reader agrees with the whole one: the same samples, or the same error.
  size_t streamed = 0;
  const auto str = footnav::io::stream_recording(
      file.path(), options, [&](const footnav::core::ImuSample* s, size_t n) {
        if (n == 0 || n > 4096) violated("streamed chunk of a bad size");
        for (size_t i = 0; i < n; ++i) {
          if (rec.ok() && (streamed + i >= rec.value().samples.size() ||
                           !(s[i].t_s == rec.value().samples[streamed + i].t_s)))
            violated("streamed samples differ from the whole read");
        }
        streamed += n;
      });
  if (rec.ok() != str.ok()) violated("streamed and whole reads disagree on success");
  if (!rec.ok() && rec.error().to_string() != str.error().to_string())
    violated("streamed and whole reads give different errors");
  if (rec.ok() && streamed != rec.value().samples.size()) violated("streamed sample count differs");
  if (!rec.ok()) {
    // Every error names the file it is about and says what was expected.
    if (rec.error().file != file.path()) violated("error does not name the file");
    if (rec.error().message.empty()) violated("error without a message");
    return 0;
  }
  const auto& r = rec.value();
  if (r.samples.empty()) violated("a recording without samples");
  if (options.format != "auto" && r.format != options.format) violated("format name changed");
  double prev = -INFINITY;
  for (const auto& s : r.samples) {
    if (!std::isfinite(s.t_s)) violated("non-finite timestamp in a recording");
    if (s.t_s < prev) violated("time goes backwards in a recording");
    prev = s.t_s;
  }
  if (!(r.nominal_rate_hz >= 0)) violated("negative or NaN nominal rate");
  return 0;
}
