// Rewrites the change-indication files (golden.hpp): `make golden`, when a numeric change of
// the estimators is intended. Usage: footnav_write_golden [folder] (default: tests/golden).
// Writes nothing unless every case could be generated: the real cases need the shared
// recordings (FOOTNAV_DATA, or ../shared/datasets beside the repository).
#include <fmt/core.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "footnav/io/atomic_file.hpp"
#include "golden.hpp"
#include "test_paths.hpp"

int main(int argc, char** argv) {
  using footnav::golden::Case;
  if (argc > 2) {
    fmt::print(stderr, "usage: {} [folder]\n", argv[0]);
    return 2;
  }
  const std::string folder = argc == 2 ? argv[1] : FOOTNAV_GOLDEN_DIR;
  const std::string data_dir = footnav::test::data_dir();
  if (data_dir.empty()) {
    const char* env = std::getenv("FOOTNAV_DATA");
    fmt::print(
        stderr,
        "footnav_write_golden: shared recordings folder not found ({}): the real cases need it\n",
        env != nullptr && *env ? env : FOOTNAV_DATA_DEFAULT);
    return 1;
  }
  std::string error;
  const std::vector<std::string> uncovered = footnav::golden::uncovered_formats(data_dir, &error);
  if (!error.empty()) {
    fmt::print(stderr, "footnav_write_golden: {}\n", error);
    return 1;
  }
  for (const std::string& f : uncovered)
    fmt::print(stderr, "footnav_write_golden: no case reads format {}: add one to golden.cpp\n", f);
  if (!uncovered.empty()) return 1;

  std::vector<std::string> texts;
  for (const Case& c : footnav::golden::cases()) {
    footnav::golden::Text t = footnav::golden::generate(c, data_dir);
    if (!t.error.empty()) {
      fmt::print(stderr, "footnav_write_golden: {}\n", t.error);
      return 1;
    }
    texts.push_back(std::move(t.text));
  }
  for (size_t i = 0; i < texts.size(); ++i) {
    const std::string path = folder + "/" + footnav::golden::cases()[i].name + ".txt";
    auto w = footnav::io::AtomicFileWriter::open(path);
    if (!w) {
      fmt::print(stderr, "footnav_write_golden: {}\n", w.error().to_string());
      return 1;
    }
    w.value().write(texts[i]);
    if (auto st = w.value().commit(); !st.ok()) {
      fmt::print(stderr, "footnav_write_golden: {}\n", st.error().to_string());
      return 1;
    }
    fmt::print("{} ({} bytes)\n", path, texts[i].size());
  }
  return 0;
}
