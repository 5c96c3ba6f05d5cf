// Shared by the libFuzzer targets (fuzz/README.md): the loaders read files, so each input is written to a file in
// this process's own temporary directory first. A target calls the real loader and lets only InputError through —
// the error every bad input must become (exit 2); anything else (another exception, a crash, a sanitizer report, a
// hang) is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace locobench::fuzz {

inline const std::filesystem::path& WorkDir() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "locobench-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    return std::filesystem::path(pattern);
  }();
  return dir;
}

// The input as the file `name` in WorkDir(); returns its path.
inline std::string WriteInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path = WorkDir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();
  return path.string();
}

}  // namespace locobench::fuzz
