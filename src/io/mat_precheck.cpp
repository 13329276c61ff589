#include "mat_precheck.hpp"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace footnav::io::detail {

namespace {

constexpr uint32_t kMiInt8 = 1, kMiInt32 = 5, kMiUint32 = 6, kMiMatrix = 14, kMiCompressed = 15;
constexpr size_t kMaxInflated = size_t(1) << 29;  // 512 MiB: far above any recording
constexpr int kMaxDepth = 16;                     // cells in structs in cells...

struct Checker {
  const std::string& path;
  bool swap = false;

  uint32_t u32(const char* p) const {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return swap ? __builtin_bswap32(v) : v;
  }
  IoError error(size_t offset, const std::string& what) const {
    return IoError{path, 0, 0, "corrupt MATLAB file at byte " + std::to_string(offset) + ": " + what};
  }

  /// The elements in [data, data + n); base: file offset of data, for messages.
  std::optional<IoError> elements(std::string_view data, size_t base, int depth, bool in_matrix) const {
    if (depth > kMaxDepth) return error(base, "variables nested too deep");
    size_t at = 0;
    int index = 0;  // sub-element number inside a matrix: 0 flags, 1 dimensions, 2 name
    while (at + 4 <= data.size()) {
      const uint32_t tag = u32(data.data() + at);
      if ((tag >> 16) != 0) {  // small element: 2-byte count, 2-byte type, 4 bytes of data
        if (!in_matrix) return error(base + at, "data outside a variable (expected miMATRIX or miCOMPRESSED)");
        if ((tag >> 16) > 4) return error(base + at, "small element of more than 4 bytes");
        if (in_matrix && index < 2) return error(base + at, "array flags or dimensions missing");
        if (in_matrix && index == 2 && (tag & 0xffff) != kMiInt8)
          return error(base + at, "variable name is not miINT8 text");
        ++index;
        at += 8;
        continue;
      }
      if (at + 8 > data.size()) return error(base + at, "element tag cut off");
      const uint32_t type = tag;
      // Outside a variable only variables may follow: libmatio reads the parts of an empty
      // miMATRIX from whatever comes after it, dimensions of any size included.
      if (!in_matrix && type != kMiMatrix && type != kMiCompressed)
        return error(base + at, "element of type " + std::to_string(type) +
                                    " outside a variable (expected miMATRIX or miCOMPRESSED)");
      const uint64_t nbytes = u32(data.data() + at + 4);
      const size_t left = data.size() - at - 8;
      if (nbytes > left)
        return error(base + at, "element declares " + std::to_string(nbytes) + " bytes, only " +
                                    std::to_string(left) + " follow");
      const std::string_view body = data.substr(at + 8, size_t(nbytes));
      if (type == kMiCompressed) {
        std::vector<char> out;
        if (auto e = inflate_all(body, base + at, out)) return e;
        if (auto e = elements(std::string_view(out.data(), out.size()), base + at, depth + 1, false))
          return e;
        at += 8 + size_t(nbytes);  // compressed elements are not padded
        continue;
      }
      if (in_matrix && index == 0 && (type != kMiUint32 || nbytes != 8))
        return error(base + at, "array flags are not 8 bytes of miUINT32");
      if (in_matrix && index == 1) {
        // Dimensions: miINT32, at least two; at least one byte per element must follow.
        if (type != kMiInt32 || nbytes < 8 || nbytes % 4 != 0)
          return error(base + at, "dimensions are not two or more miINT32 values");
        uint64_t product = 1;
        for (size_t k = 0; k + 4 <= body.size(); k += 4) {
          product *= u32(body.data() + k);
          if (product > data.size())
            return error(base + at, "dimensions need more elements than the variable has bytes");
        }
      }
      if (in_matrix && index == 2 && type != kMiInt8)
        return error(base + at, "variable name is not miINT8 text");
      if (type == kMiMatrix) {
        if (auto e = elements(body, base + at + 8, depth + 1, true)) return e;
      }
      ++index;
      at += 8 + size_t((nbytes + 7) / 8 * 8);
    }
    // A variable that ends before its dimensions or name: libmatio would read them from
    // whatever follows (an empty miMATRIX, 0 bytes, is a legal placeholder).
    if (in_matrix && !data.empty() && index < 3)
      return error(base, "variable ends before its array flags, dimensions and name");
    return std::nullopt;
  }

  std::optional<IoError> inflate_all(std::string_view in, size_t offset, std::vector<char>& out) const {
    z_stream z{};
    if (inflateInit(&z) != Z_OK) return error(offset, "zlib cannot start");
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    z.avail_in = uInt(in.size());
    int rc = Z_OK;
    while (rc == Z_OK) {
      if (out.size() >= kMaxInflated) {
        inflateEnd(&z);
        return error(offset, "compressed variable inflates beyond 512 MiB");
      }
      const size_t have = out.size();
      out.resize(have + std::max<size_t>(65536, in.size() * 4));
      z.next_out = reinterpret_cast<Bytef*>(out.data() + have);
      z.avail_out = uInt(out.size() - have);
      rc = inflate(&z, Z_NO_FLUSH);
      out.resize(out.size() - z.avail_out);
      if (rc == Z_BUF_ERROR && z.avail_in > 0) rc = Z_OK;  // needs more room
    }
    inflateEnd(&z);
    if (rc != Z_STREAM_END) return error(offset, "compressed variable is damaged (zlib)");
    return std::nullopt;
  }
};

}  // namespace

std::optional<IoError> check_mat_structure(const std::string& path, std::string_view file) {
  if (file.size() < 128) return IoError{path, 0, 0, "MATLAB file shorter than its 128-byte header"};
  const char* h = file.data();
  Checker c{path};
  if (h[126] == 'I' && h[127] == 'M') {
    c.swap = false;
  } else if (h[126] == 'M' && h[127] == 'I') {
    c.swap = true;
  } else {
    return IoError{path, 0, 0, "MATLAB header without its endian mark 'IM', expected a v5 .mat file"};
  }
  uint16_t version;
  std::memcpy(&version, h + 124, 2);
  if (c.swap) version = __builtin_bswap16(version);
  if (version == 0x0200) return std::nullopt;  // v7.3: HDF5, libmatio checks it
  return c.elements(file.substr(128), 128, 0, false);
}

}  // namespace footnav::io::detail
