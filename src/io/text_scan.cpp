#include "text_scan.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace footnav::io::detail {

FileData& FileData::operator=(FileData&& o) noexcept {
  if (this != &o) {
    unmap();
    map_ = o.map_;
    map_size_ = o.map_size_;
    released_ = o.released_;
    populated_ = o.populated_;
    copy_ = std::move(o.copy_);
    o.map_ = nullptr;
    o.map_size_ = 0;
  }
  return *this;
}

void FileData::unmap() {
  if (map_ != nullptr) ::munmap(const_cast<char*>(map_), map_size_);
  map_ = nullptr;
  map_size_ = 0;
}

void FileData::release_before(const char* upto) const {
  if (map_ == nullptr || upto < map_ || upto > map_ + map_size_) return;
  static const size_t page = size_t(::sysconf(_SC_PAGESIZE));
  const size_t end = size_t(upto - map_) / page * page;
  if (end <= released_) return;
  // A private read-only mapping: dropped pages read back from the file if touched again.
  ::madvise(const_cast<char*>(map_) + released_, end - released_, MADV_DONTNEED);
  released_ = end;
  populate_to(size_t(upto - map_) + kWindow);
}

void FileData::populate_to(size_t end) const {
#ifdef MADV_POPULATE_READ
  static const size_t page = size_t(::sysconf(_SC_PAGESIZE));
  end = std::min(map_size_, end);
  // Only whole windows (or the rest of the file) at a time: few calls.
  if (map_ == nullptr || end <= populated_ || (end < map_size_ && end - populated_ < kWindow / 2)) return;
  const size_t from = populated_ / page * page;
  // Older kernels refuse the advice (EINVAL): the pages then fault in one by one, as usual.
  ::madvise(const_cast<char*>(map_) + from, end - from, MADV_POPULATE_READ);
  populated_ = end;
#else
  (void)end;
#endif
}

Result<FileData> read_whole_file(const std::string& path, FileAccess access) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return IoError{path, 0, 0, std::string("cannot open: ") + std::strerror(errno)};
  if (S_ISDIR(st.st_mode)) return IoError{path, 0, 0, "is a folder, expected a file"};
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return IoError{path, 0, 0, std::string("cannot open: ") + std::strerror(errno)};
  FileData out;
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    const int flags = MAP_PRIVATE | (access == FileAccess::kWhole ? MAP_POPULATE : 0);
    void* m = ::mmap(nullptr, size_t(st.st_size), PROT_READ, flags, fd, 0);
    if (m != MAP_FAILED) {
      if (access == FileAccess::kStreamed) ::madvise(m, size_t(st.st_size), MADV_SEQUENTIAL);
      ::close(fd);
      out.map_ = static_cast<const char*>(m);
      out.map_size_ = size_t(st.st_size);
      if (access == FileAccess::kStreamed) out.populate_to(FileData::kWindow);
      return out;
    }
  }
  std::string data;
  data.resize(size_t(st.st_size));
  size_t done = 0;
  while (true) {
    if (done == data.size()) data.resize(data.size() + 65536);  // grows if the file did
    const ssize_t n = ::read(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      return IoError{path, 0, 0, std::string("read failed: ") + std::strerror(e)};
    }
    if (n == 0) break;
    done += size_t(n);
  }
  ::close(fd);
  data.resize(done);
  out.copy_ = std::move(data);
  return out;
}

std::string quote_field(std::string_view field) {
  std::string s = "'";
  size_t count = 0;
  for (const char c : field) {
    if (++count > 24) {
      s += "...";
      break;
    }
    if (c >= 0x20 && c < 0x7f) {
      s += c;
    } else {
      static const char* hex = "0123456789abcdef";
      s += "\\x";
      s += hex[(static_cast<unsigned char>(c) >> 4) & 0xf];
      s += hex[static_cast<unsigned char>(c) & 0xf];
    }
  }
  s += "'";
  return s;
}

bool looks_binary(std::string_view data) {
  // A NUL or many control bytes in the first 4 KiB: not a text table.
  const size_t n = std::min<size_t>(data.size(), 4096);
  size_t control = 0;
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if (c == 0) return true;
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t') ++control;
  }
  return control * 20 > n;  // over 5 %
}

}  // namespace footnav::io::detail
