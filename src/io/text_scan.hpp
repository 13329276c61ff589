// Internal: the pieces every text reader shares. Files are read whole (recordings are tens
// of MB at most) and scanned in place with string_view and std::from_chars: no iostreams,
// no allocation per field.
#pragma once

#include <charconv>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "footnav/io/error.hpp"

namespace footnav::io::detail {

/// kWhole: the file is mapped and paged in at once (fastest for a file read whole);
/// kStreamed: paged in as it is scanned and given back behind the scan (release_before).
enum class FileAccess { kWhole, kStreamed };

/// kStreamed for a reader that hands its samples on as it goes (a chunk function given).
inline FileAccess access_for(const void* stream) {
  return stream != nullptr ? FileAccess::kStreamed : FileAccess::kWhole;
}

/// A file's bytes, mapped read-only (no copy, no zero-fill: page faults are what a
/// 36 MB read costs most) or, for files that cannot be mapped, read into a string.
class FileData {
 public:
  FileData() = default;
  FileData(FileData&& o) noexcept { *this = std::move(o); }
  FileData& operator=(FileData&& o) noexcept;
  FileData(const FileData&) = delete;
  FileData& operator=(const FileData&) = delete;
  ~FileData() { unmap(); }

  std::string_view view() const { return map_ ? std::string_view(map_, map_size_) : copy_; }

  /// Streamed reading: gives the mapped pages wholly before `upto` (a pointer into view())
  /// back to the system, so the resident memory of a long scan stays bounded, and maps the
  /// next window after it in one call (a page fault per page costs more than the parse on a
  /// virtual machine). A no-op for a file read into memory.
  void release_before(const char* upto) const;

  /// Bytes mapped ahead of the scan at a time, streamed.
  static constexpr size_t kWindow = size_t(8) << 20;

 private:
  friend Result<FileData> read_whole_file(const std::string& path, FileAccess access);
  void unmap();
  const char* map_ = nullptr;
  size_t map_size_ = 0;
  mutable size_t released_ = 0;   ///< bytes at the start already given back
  mutable size_t populated_ = 0;  ///< bytes at the start already mapped in (streamed)
  void populate_to(size_t end) const;
  std::string copy_;
};

/// The whole file, or an error naming why not (missing, a folder, unreadable).
Result<FileData> read_whole_file(const std::string& path, FileAccess access = FileAccess::kWhole);

/// One line without its '\n' or "\r\n".
struct Line {
  std::string_view text;
  size_t number = 0;         ///< 1-based
  bool terminated = true;    ///< false for a last line without '\n' (maybe cut off mid-write)
};

class LineReader {
 public:
  explicit LineReader(std::string_view data) : data_(data) {}
  bool next(Line& line) {
    if (pos_ >= data_.size()) return false;
    const char* begin = data_.data() + pos_;
    const void* nl = std::memchr(begin, '\n', data_.size() - pos_);
    size_t len;
    if (nl != nullptr) {
      len = size_t(static_cast<const char*>(nl) - begin);
      pos_ += len + 1;
      line.terminated = true;
    } else {
      len = data_.size() - pos_;
      pos_ = data_.size();
      line.terminated = false;
    }
    if (len > 0 && begin[len - 1] == '\r') --len;
    line.text = std::string_view(begin, len);
    line.number = ++number_;
    return true;
  }

 private:
  std::string_view data_;
  size_t pos_ = 0;
  size_t number_ = 0;
};

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

inline bool is_blank(std::string_view s) { return trim(s).empty(); }

/// Splits on one delimiter character; fields keep their spaces (parse_double trims). At most
/// max_fields fields: the last one then holds the rest of the line.
inline void split(std::string_view line, char delim, std::vector<std::string_view>& out,
                  size_t max_fields = size_t(-1)) {
  out.clear();
  size_t start = 0;
  while (true) {
    if (out.size() + 1 >= max_fields) {
      out.push_back(line.substr(start));
      return;
    }
    const void* p = std::memchr(line.data() + start, delim, line.size() - start);
    if (p == nullptr) {
      out.push_back(line.substr(start));
      return;
    }
    const size_t at = size_t(static_cast<const char*>(p) - line.data());
    out.push_back(line.substr(start, at - start));
    start = at + 1;
  }
}

/// Splits on runs of spaces and tabs (fixed-width text tables); at most max_fields fields.
inline void split_ws(std::string_view line, std::vector<std::string_view>& out,
                     size_t max_fields = size_t(-1)) {
  out.clear();
  size_t i = 0;
  const size_t n = line.size();
  while (i < n && out.size() < max_fields) {
    while (i < n && is_space(line[i])) ++i;
    if (i >= n) break;
    const size_t start = i;
    while (i < n && !is_space(line[i])) ++i;
    out.push_back(line.substr(start, i - start));
  }
}

/// A decimal number, "nan"/"inf" in any case with an optional sign (from_chars takes no '+').
inline bool parse_double(std::string_view field, double& out) {
  const char* b = field.data();
  const char* e = b + field.size();
  while (b < e && is_space(*b)) ++b;
  while (e > b && is_space(e[-1])) --e;
  if (b < e && *b == '+') ++b;
  if (b == e) return false;
  const auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

/// Text for an error message: the field as found, shortened and made printable.
std::string quote_field(std::string_view field);

/// The file name for messages about binary content: true if the data is not text.
bool looks_binary(std::string_view data);

}  // namespace footnav::io::detail
