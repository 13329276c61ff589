// Internal: a CSV of numbers whose columns are found by header name (truth, trajectory).
// Column 0 of the wanted list is the time and must not decrease.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "footnav/io/error.hpp"

namespace footnav::io::detail {

struct NumericTable {
  size_t columns = 0;
  std::vector<double> values;          ///< row-major, rows x columns, in the wanted order
  std::vector<std::string> warnings;   ///< e.g. a cut-off last line that was dropped
  size_t rows() const { return columns ? values.size() / columns : 0; }
  const double* row(size_t i) const { return values.data() + i * columns; }
};

Result<NumericTable> read_named_csv(const std::string& path,
                                    const std::vector<std::string_view>& wanted);

}  // namespace footnav::io::detail
