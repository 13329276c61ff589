// The input side of footnav stream: bytes from a serial port or a pipe cut into lines, with
// garbage (binary bytes, over-long lines, a line cut off by a reconnect) dropped and counted.
// Memory is one fixed line buffer: an endless stream costs nothing more.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace footnav::app {

/// Counts of what the assembler threw away.
struct LineDrops {
  uint64_t binary_lines = 0;    ///< lines with bytes that are not printable text
  uint64_t overlong_lines = 0;  ///< lines longer than the buffer (no '\n' for too long)
  uint64_t bytes = 0;           ///< bytes of those lines
};

class LineAssembler {
 public:
  /// A data line of the raw counts format is at most ~70 characters, of the footnav CSV
  /// (shortest round-trip doubles) at most ~240; 512 leaves room for metadata and extra
  /// columns and still resyncs within one line of garbage.
  static constexpr size_t kMaxLine = 512;

  /// Does nothing with a dropped line.
  struct IgnoreDrop {
    void operator()() const {}
  };

  /// Feeds bytes; on_line(std::string_view) is called for each complete clean line ('\r'
  /// and '\n' stripped), on_drop() for each line dropped as binary or over-long.
  template <class OnLine, class OnDrop = IgnoreDrop>
  void feed(const char* data, size_t n, OnLine&& on_line, OnDrop&& on_drop = OnDrop{}) {
    for (size_t i = 0; i < n; ++i) {
      const char c = data[i];
      if (c == '\n') {
        end_line(on_line, on_drop);
        continue;
      }
      if (overlong_) {
        ++drop_bytes_pending_;
        continue;
      }
      if (len_ == kMaxLine) {
        overlong_ = true;
        drop_bytes_pending_ += len_ + 1;
        len_ = 0;
        continue;
      }
      const auto u = static_cast<unsigned char>(c);
      if (!(u >= 0x20 && u < 0x7f) && c != '\t' && c != '\r') binary_ = true;
      buf_[len_++] = c;
    }
  }

  /// At end of input: the last line if it has no '\n' (passed on: a file's last line often
  /// has none; the parser refuses it if it is cut off).
  template <class OnLine, class OnDrop = IgnoreDrop>
  void finish(OnLine&& on_line, OnDrop&& on_drop = OnDrop{}) {
    if (len_ > 0 || overlong_) end_line(on_line, on_drop);
  }

  /// Bytes held of the current, unfinished line.
  size_t pending() const { return len_; }
  /// True when the unfinished line is clean text that is not blank nor a '#' line: a data
  /// line cut off if the input ends now.
  bool pending_is_data() const {
    if (overlong_ || binary_) return false;
    for (size_t i = 0; i < len_; ++i) {
      const char c = buf_[i];
      if (c == ' ' || c == '\t' || c == '\r') continue;
      return c != '#';
    }
    return false;
  }
  /// Lines ended so far, clean or dropped: the 1-based number of the line just passed on.
  uint64_t lines() const { return lines_; }
  const LineDrops& drops() const { return drops_; }

 private:
  template <class OnLine, class OnDrop>
  void end_line(OnLine&& on_line, OnDrop&& on_drop) {
    ++lines_;
    if (overlong_) {
      ++drops_.overlong_lines;
      drops_.bytes += drop_bytes_pending_ + 1;
      on_drop();
    } else if (binary_) {
      ++drops_.binary_lines;
      drops_.bytes += len_ + 1;
      on_drop();
    } else {
      size_t len = len_;
      while (len > 0 && buf_[len - 1] == '\r') --len;
      on_line(std::string_view(buf_, len));
    }
    len_ = 0;
    overlong_ = binary_ = false;
    drop_bytes_pending_ = 0;
  }

  char buf_[kMaxLine];
  size_t len_ = 0;
  bool overlong_ = false;
  bool binary_ = false;
  uint64_t drop_bytes_pending_ = 0;
  uint64_t lines_ = 0;
  LineDrops drops_;
};

/// Opens a serial device read-only and sets it raw at `baud` (8N1, no flow control, no
/// echo, non-blocking). Something that is not a terminal (a FIFO, a file) is opened as it
/// is. Returns the descriptor, or -1 with *error saying what failed.
int open_serial(const std::string& device, int baud, std::string* error);

/// True if `baud` is a rate termios knows (50 ... 4000000).
bool is_termios_baud(int baud);

}  // namespace footnav::app
