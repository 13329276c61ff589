// Writing an output all or nothing: the bytes go to a temporary file in the target's folder,
// which is renamed over the target only once everything was written, synced and closed.
// A reader of the target therefore sees the old file or the complete new one, never half.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "footnav/io/error.hpp"

namespace footnav::io {

/// A buffered writer to a temporary file, renamed into place by commit().
/// Write errors are sticky: the first one is kept and returned by commit(); nothing is
/// renamed then and the temporary is removed. Destroying an uncommitted writer removes it too.
class AtomicFileWriter {
 public:
  /// Creates the temporary next to path. Fails when path is a folder or its folder is not
  /// writable. An existing device or pipe (/dev/null, /dev/full) is written in place instead.
  static Result<AtomicFileWriter> open(const std::string& path);
  /// Standard output, written in place (a pipe or a terminal has no all-or-nothing; a
  /// redirection to a file is the shell's). Messages name it "standard output".
  static Result<AtomicFileWriter> standard_output();

  AtomicFileWriter(AtomicFileWriter&& other) noexcept;
  AtomicFileWriter& operator=(AtomicFileWriter&& other) noexcept;
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();

  void write(std::string_view text);
  void put(char c) {
    if (pos_ == kBufferSize) flush_buffer();
    buf_[pos_++] = c;
  }
  /// Shortest text that reads back to the same double ("nan", "inf" for those).
  void write_double(double v);
  /// Fixed notation with the given digits after the point (e.g. 6: micrometres for metres).
  void write_fixed(double v, int digits);
  void write_int(int64_t v);
  void write_uint(uint64_t v);

  /// Flushes, syncs, closes and renames onto the target. After it the writer is spent.
  Status commit();

  const std::string& path() const { return path_; }

 private:
  static constexpr size_t kBufferSize = size_t(1) << 20;  // 1 MiB: few system calls
  AtomicFileWriter(std::string path, std::string temp_path, int fd);
  void flush_buffer();
  void fail(std::string message);
  void discard();
  /// Room for one number (64 chars) in the buffer.
  char* reserve(size_t n) {
    if (kBufferSize - pos_ < n) flush_buffer();
    return buf_.get() + pos_;
  }

  std::string path_;
  std::string temp_path_;
  int fd_ = -1;
  std::unique_ptr<char[]> buf_;
  size_t pos_ = 0;
  uint64_t written_ = 0;  ///< bytes handed to the file so far
  std::optional<IoError> error_;
};

}  // namespace footnav::io
