// A small XML well-formedness check for the tests: balanced and properly nested elements,
// quoted attributes without duplicates, known entities, nothing after the root. Returns "" or
// a message with the byte offset of the first fault.
#pragma once

#include <cctype>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace footnav::test {

inline std::string xml_fault(std::string_view x) {
  std::vector<std::string> open;
  size_t i = 0;
  bool root_seen = false;
  auto fail = [&](const std::string& what) { return what + " at byte " + std::to_string(i); };
  auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.';
  };
  auto check_entity = [&](size_t at, size_t end) -> bool {
    const std::string_view e = x.substr(at, end - at);
    static const std::set<std::string_view> known{"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
    if (known.count(e)) return true;
    if (e.size() > 3 && e[1] == '#') {
      for (size_t k = 2; k + 1 < e.size(); ++k)
        if (!std::isdigit(static_cast<unsigned char>(e[k]))) return false;
      return true;
    }
    return false;
  };
  while (i < x.size()) {
    if (x[i] == '<') {
      if (x.substr(i, 5) == "<?xml") {
        const size_t e = x.find("?>", i);
        if (e == std::string_view::npos || i != 0) return fail("bad XML declaration");
        i = e + 2;
        continue;
      }
      if (x.substr(i, 4) == "<!--") {
        const size_t e = x.find("-->", i);
        if (e == std::string_view::npos) return fail("unclosed comment");
        i = e + 3;
        continue;
      }
      const bool closing = i + 1 < x.size() && x[i + 1] == '/';
      size_t k = i + (closing ? 2 : 1);
      const size_t name_start = k;
      while (k < x.size() && name_char(x[k])) ++k;
      const std::string name(x.substr(name_start, k - name_start));
      if (name.empty()) return fail("element without a name");
      if (closing) {
        while (k < x.size() && std::isspace(static_cast<unsigned char>(x[k]))) ++k;
        if (k >= x.size() || x[k] != '>') return fail("bad end tag");
        if (open.empty() || open.back() != name) return fail("</" + name + "> does not close the open element");
        open.pop_back();
        i = k + 1;
        continue;
      }
      if (open.empty() && root_seen) return fail("second root element");
      std::set<std::string> attrs;
      for (;;) {
        while (k < x.size() && std::isspace(static_cast<unsigned char>(x[k]))) ++k;
        if (k >= x.size()) return fail("unclosed start tag");
        if (x[k] == '>' || (x[k] == '/' && k + 1 < x.size() && x[k + 1] == '>')) break;
        const size_t a0 = k;
        while (k < x.size() && name_char(x[k])) ++k;
        if (k == a0) return fail("bad attribute name in <" + name + ">");
        const std::string an(x.substr(a0, k - a0));
        if (!attrs.insert(an).second) return fail("duplicate attribute " + an);
        if (k >= x.size() || x[k] != '=') return fail("attribute " + an + " without value");
        ++k;
        if (k >= x.size() || (x[k] != '"' && x[k] != '\'')) return fail("unquoted attribute " + an);
        const char q = x[k];
        const size_t e = x.find(q, k + 1);
        if (e == std::string_view::npos) return fail("unterminated attribute " + an);
        for (size_t p = k + 1; p < e; ++p) {
          if (x[p] == '<') return fail("'<' in attribute " + an);
          if (x[p] == '&') {
            const size_t semi = x.find(';', p);
            if (semi == std::string_view::npos || semi > e || !check_entity(p, semi + 1))
              return fail("bad entity in attribute " + an);
          }
        }
        k = e + 1;
      }
      root_seen = true;
      if (x[k] == '/') {
        i = k + 2;
      } else {
        open.push_back(name);
        i = k + 1;
      }
      continue;
    }
    if (x[i] == '&') {
      const size_t semi = x.find(';', i);
      if (semi == std::string_view::npos || !check_entity(i, semi + 1)) return fail("bad entity");
      i = semi + 1;
      continue;
    }
    if (open.empty() && !std::isspace(static_cast<unsigned char>(x[i]))) return fail("text outside the root");
    ++i;
  }
  if (!open.empty()) return "unclosed <" + open.back() + "> at the end";
  if (!root_seen) return "no root element";
  return "";
}

}  // namespace footnav::test
