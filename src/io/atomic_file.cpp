// POSIX implementation of AtomicFileWriter: mkstemp in the target's folder, write(2) in
// 1 MiB blocks, fsync, close, rename(2). rename is atomic within one file system, which is
// why the temporary lives beside the target rather than in /tmp.
#include "footnav/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <charconv>
#include <cstring>
#include <vector>

namespace footnav::io {

namespace {

std::string errno_text(int e) { return std::strerror(e); }

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

Result<AtomicFileWriter> AtomicFileWriter::open(const std::string& path) {
  if (path.empty()) return IoError{path, 0, 0, "cannot write: empty output path"};
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    return IoError{path, 0, 0, "cannot write: the output path is a folder, expected a file name"};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // A device or pipe (/dev/stdout, /dev/null, /dev/full): written in place. Renaming a
    // temporary over it would replace the device with a plain file (and, run as root,
    // break /dev for every other program); all-or-nothing has no meaning there anyway.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return IoError{path, 0, 0, "cannot write: " + errno_text(errno)};
    return AtomicFileWriter(path, std::string(), fd);
  }
  const std::string folder = folder_of(path);
  if (::stat(folder.c_str(), &st) != 0)
    return IoError{path, 0, 0, "cannot write: folder '" + folder + "' does not exist"};
  if (!S_ISDIR(st.st_mode))
    return IoError{path, 0, 0, "cannot write: '" + folder + "' is not a folder"};

  std::string temp = path + ".tmpXXXXXX";
  std::vector<char> name(temp.begin(), temp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    const int e = errno;
    return IoError{path, 0, 0,
                   "cannot create a temporary file in '" + folder + "': " + errno_text(e)};
  }
  // mkstemp makes the file 0600; give the output the usual 0666 & ~umask.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  return AtomicFileWriter(path, std::string(name.data()), fd);
}

Result<AtomicFileWriter> AtomicFileWriter::standard_output() {
  // A copy of the descriptor: commit() closes it, standard output stays open.
  const int fd = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 0);
  if (fd < 0) return IoError{"standard output", 0, 0, "cannot write: " + errno_text(errno)};
  return AtomicFileWriter("standard output", std::string(), fd);
}

AtomicFileWriter::AtomicFileWriter(std::string path, std::string temp_path, int fd)
    : path_(std::move(path)),
      temp_path_(std::move(temp_path)),
      fd_(fd),
      buf_(new char[kBufferSize]) {}

AtomicFileWriter::AtomicFileWriter(AtomicFileWriter&& o) noexcept
    : path_(std::move(o.path_)),
      temp_path_(std::move(o.temp_path_)),
      fd_(o.fd_),
      buf_(std::move(o.buf_)),
      pos_(o.pos_),
      written_(o.written_),
      error_(std::move(o.error_)) {
  o.fd_ = -1;
  o.temp_path_.clear();
  o.pos_ = 0;
}

AtomicFileWriter& AtomicFileWriter::operator=(AtomicFileWriter&& o) noexcept {
  if (this != &o) {
    discard();
    path_ = std::move(o.path_);
    temp_path_ = std::move(o.temp_path_);
    fd_ = o.fd_;
    buf_ = std::move(o.buf_);
    pos_ = o.pos_;
    written_ = o.written_;
    error_ = std::move(o.error_);
    o.fd_ = -1;
    o.temp_path_.clear();
    o.pos_ = 0;
  }
  return *this;
}

AtomicFileWriter::~AtomicFileWriter() { discard(); }

void AtomicFileWriter::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_path_.empty()) ::unlink(temp_path_.c_str());
  temp_path_.clear();
}

void AtomicFileWriter::fail(std::string message) {
  if (!error_) error_ = IoError{path_, 0, 0, std::move(message)};
}

void AtomicFileWriter::flush_buffer() {
  if (error_ || fd_ < 0) {
    pos_ = 0;  // already failed: drop the bytes, commit() reports the first error
    return;
  }
  size_t done = 0;
  while (done < pos_) {
    const ssize_t n = ::write(fd_, buf_.get() + done, pos_ - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed: " + errno_text(errno));
      break;
    }
    done += size_t(n);
  }
  if (!error_ && !temp_path_.empty()) {
    // Start writing this block back now (asynchronous): the fsync of commit() then has little
    // left to wait for, instead of the whole file at once.
    ::sync_file_range(fd_, off_t(written_), off_t(done), SYNC_FILE_RANGE_WRITE);
  }
  written_ += done;
  pos_ = 0;
}

void AtomicFileWriter::write(std::string_view text) {
  while (!text.empty()) {
    if (pos_ == kBufferSize) flush_buffer();
    const size_t n = std::min(text.size(), kBufferSize - pos_);
    std::memcpy(buf_.get() + pos_, text.data(), n);
    pos_ += n;
    text.remove_prefix(n);
  }
}

void AtomicFileWriter::write_double(double v) {
  char* p = reserve(64);
  const auto r = std::to_chars(p, p + 64, v);
  pos_ += size_t(r.ptr - p);
}

void AtomicFileWriter::write_fixed(double v, int digits) {
  static constexpr double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  if (digits < 0) digits = 0;
  // Fast path: scale to an integer and print that with the point put in; exact to the last
  // digit but for ties (to_chars' fixed form is several times slower, trajectories are big).
  if (digits <= 9 && std::abs(v) < 9e15 / kPow10[digits]) {
    const double scaled = std::round(v * kPow10[digits]);
    int64_t n = int64_t(scaled);
    char* p = reserve(48);
    char* q = p;
    if (n < 0) {
      *q++ = '-';
      n = -n;
    }
    char digits_buf[24];
    const auto r = std::to_chars(digits_buf, digits_buf + 24, n);
    size_t len = size_t(r.ptr - digits_buf);
    const size_t d = size_t(digits);
    if (len <= d) {  // 0.00ddd: pad with zeros
      *q++ = '0';
      if (d > 0) *q++ = '.';
      for (size_t i = len; i < d; ++i) *q++ = '0';
      std::memcpy(q, digits_buf, len);
      q += len;
    } else {
      std::memcpy(q, digits_buf, len - d);
      q += len - d;
      if (d > 0) {
        *q++ = '.';
        std::memcpy(q, digits_buf + len - d, d);
        q += d;
      }
    }
    pos_ += size_t(q - p);
    return;
  }
  if (!std::isfinite(v) || std::abs(v) >= 1e15) return write_double(v);
  char* p = reserve(64);
  const auto r = std::to_chars(p, p + 64, v, std::chars_format::fixed, digits);
  pos_ += size_t(r.ptr - p);
}

void AtomicFileWriter::write_int(int64_t v) {
  char* p = reserve(24);
  const auto r = std::to_chars(p, p + 24, v);
  pos_ += size_t(r.ptr - p);
}

void AtomicFileWriter::write_uint(uint64_t v) {
  char* p = reserve(24);
  const auto r = std::to_chars(p, p + 24, v);
  pos_ += size_t(r.ptr - p);
}

Status AtomicFileWriter::commit() {
  if (fd_ < 0 && !error_) fail("commit on a writer that was already committed or moved from");
  flush_buffer();
  const bool in_place = temp_path_.empty();
  // fsync of a device or pipe may be unsupported (EINVAL): only a file's sync is checked.
  if (!error_ && !in_place && ::fsync(fd_) != 0) fail("fsync failed: " + errno_text(errno));
  if (fd_ >= 0) {
    // close can report a deferred write error (NFS, quota): check it.
    if (::close(fd_) != 0 && !error_) fail("close failed: " + errno_text(errno));
    fd_ = -1;
  }
  if (!error_ && !in_place && ::rename(temp_path_.c_str(), path_.c_str()) != 0)
    fail("cannot rename the temporary file onto the output: " + errno_text(errno));
  if (error_) {
    discard();
    return *error_;
  }
  temp_path_.clear();  // renamed: nothing left to remove
  return {};
}

}  // namespace footnav::io
