// Internal: a structural check of a MATLAB v5 file before libmatio reads it. libmatio trusts
// the sizes a file declares and allocates them (a 1 KB file can ask for 4 GB), so every
// declared size is checked against the bytes that are really there, inside compressed
// variables too. MAT-File Format (MathWorks, 2019), ch. 1: 128-byte header, then data
// elements of an 8-byte tag (type, byte count) or a 4-byte "small element" tag, padded to
// 8 bytes; miCOMPRESSED (15) holds one zlib-compressed element; miMATRIX (14) holds
// sub-elements: array flags, dimensions, name, data.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "footnav/io/error.hpp"

namespace footnav::io::detail {

/// An error naming the byte offset of the first inconsistent element, or nothing when the
/// structure is sound. v7.3 (HDF5) files are left to libmatio.
std::optional<IoError> check_mat_structure(const std::string& path, std::string_view file);

}  // namespace footnav::io::detail
