// An expected-like result for the evaluation code: a value, or an error message that names the
// file, the line where it applies, and what was expected. The library never prints or exits.
#pragma once

#include <string>
#include <utility>

namespace footnav::eval {

template <class T>
struct Result {
  T value{};
  std::string error;  ///< empty when the value is valid

  bool ok() const { return error.empty(); }
  explicit operator bool() const { return ok(); }

  static Result success(T v) { return Result{std::move(v), {}}; }
  static Result failure(std::string message) { return Result{T{}, std::move(message)}; }
};

}  // namespace footnav::eval
