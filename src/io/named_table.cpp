#include "named_table.hpp"

#include <algorithm>
#include <cstdio>

#include "table_reader.hpp"
#include "text_scan.hpp"

namespace footnav::io::detail {

Result<NumericTable> read_named_csv(const std::string& path,
                                    const std::vector<std::string_view>& wanted) {
  auto file = read_whole_file(path);
  if (!file) return file.error();
  const std::string_view data = file.value().view();
  std::string hint = "a header line '";
  for (size_t i = 0; i < wanted.size(); ++i) {
    if (i) hint += ',';
    hint += wanted[i];
  }
  hint += "'";
  if (auto e = check_text(path, data, hint)) return *e;

  LineReader lines(data);
  Line line;
  std::vector<std::string_view> f;
  std::vector<int> index(wanted.size(), -1);
  std::vector<std::string> names;
  bool have_header = false;
  NumericTable table;
  table.columns = wanted.size();
  table.values.reserve(size_t(std::count(data.begin(), data.end(), '\n')) * wanted.size());
  int needed = 0;
  size_t header_line = 0;

  while (lines.next(line)) {
    const std::string_view t = trim(line.text);
    if (t.empty() || t.front() == '#') continue;
    split(line.text, ',', f);
    if (!have_header) {
      have_header = true;
      header_line = line.number;
      for (size_t i = 0; i < f.size(); ++i) {
        names.emplace_back(trim(f[i]));
        for (size_t k = 0; k < wanted.size(); ++k)
          if (trim(f[i]) == wanted[k] && index[k] < 0) index[k] = int(i);
      }
      for (size_t k = 0; k < wanted.size(); ++k) {
        if (index[k] < 0)
          return IoError{path, line.number, 0,
                         "missing column '" + std::string(wanted[k]) + "', expected " + hint};
        needed = std::max(needed, index[k] + 1);
      }
      continue;
    }
    // A last line without line end may be cut inside a number that still parses: dropped,
    // with one warning, whether it parses or not.
    if (!line.terminated) {
      table.warnings.push_back(
          IoError{path, line.number, 0, "line dropped: " + cut_off_line_message()}.to_string());
      continue;
    }
    if (int(f.size()) < needed) {
      const std::string what = "missing field " + std::to_string(f.size() + 1) + " (" +
                               names[f.size()] + "): found " + std::to_string(f.size()) +
                               " fields, expected " + std::to_string(needed);
      return IoError{path, line.number, line.text.size() + 1, what};
    }
    const size_t start = table.values.size();
    for (size_t k = 0; k < wanted.size(); ++k) {
      const std::string_view field = f[size_t(index[k])];
      double v;
      if (!parse_double(field, v)) {
        const std::string what = "non-numeric field " + std::to_string(index[k] + 1) + " (" +
                                 std::string(wanted[k]) + ") " + quote_field(field) +
                                 ", expected a number";
        return IoError{path, line.number, size_t(field.data() - line.text.data()) + 1, what};
      }
      table.values.push_back(v);
    }
    if (start >= table.columns) {
      const double prev = table.values[start - table.columns];
      const double now = table.values[start];
      if (now < prev) {
        char buf[128];
        std::snprintf(buf, sizeof buf,
                      "time goes backwards: %.9g s after %.9g s, expected non-decreasing time",
                      now, prev);
        return IoError{path, line.number, size_t(f[size_t(index[0])].data() - line.text.data()) + 1,
                       buf};
      }
    }
  }
  if (!have_header) return IoError{path, 0, 0, "only comments, expected " + hint};
  if (table.values.empty())
    return IoError{path, header_line, 0, "header only, expected at least one data row"};
  return table;
}

}  // namespace footnav::io::detail
