// Errors of the file formats, as values: where (file, line, column) and what was expected.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace footnav::io {

/// One error. line and column are 1-based; 0 means "not about a particular line/column".
struct IoError {
  std::string file;     ///< path as given by the caller
  size_t line = 0;      ///< 1-based line, 0 when the error is about the whole file
  size_t column = 0;    ///< 1-based column (field number for CSV), 0 when unknown
  std::string message;  ///< what was found and what was expected

  /// "file:line:column: message", with line and column left out when 0.
  std::string to_string() const {
    std::string s = file;
    if (line != 0) {
      s += ':';
      s += std::to_string(line);
      if (column != 0) {
        s += ':';
        s += std::to_string(column);
      }
    }
    if (!s.empty()) s += ": ";
    s += message;
    return s;
  }
};

/// A value or an IoError (std::expected is C++23).
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}        // NOLINT
  Result(IoError error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  /// The value; only when ok().
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  /// The error; only when !ok().
  const IoError& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, IoError> v_;
};

/// Success or an IoError, for writers.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(IoError error) : e_(std::move(error)) {}  // NOLINT

  bool ok() const { return !e_.has_value(); }
  explicit operator bool() const { return ok(); }
  const IoError& error() const { return *e_; }

 private:
  std::optional<IoError> e_;
};

using Status = Result<void>;

}  // namespace footnav::io
