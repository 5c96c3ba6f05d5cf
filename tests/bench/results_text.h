// Files of a results directory as text, for tests that compare two runs byte for byte.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace locobench::bench::testing {

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The text of results.json from top-level key `key` up to `next_key` (to the end when empty), exactly as written;
// "" when either is missing.
inline std::string RawSection(const std::filesystem::path& results, const std::string& key,
                              const std::string& next_key) {
  const std::string text = ReadText(results);
  const size_t begin = text.find("\"" + key + "\":");
  const size_t end = next_key.empty() ? text.size() : text.find("\"" + next_key + "\":", begin);
  return begin == std::string::npos || end == std::string::npos ? "" : text.substr(begin, end - begin);
}

}  // namespace locobench::bench::testing
