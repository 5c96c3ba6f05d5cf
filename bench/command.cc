#include "bench/command.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "common/data_root.h"
#include "common/error.h"
#include "common/input_file.h"
#include "common/json_fields.h"

namespace locobench::bench {

std::string ResolveSuiteArgument(const std::string& argument) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::is_regular_file(argument, error)) return argument;
  // A FIFO or a device: say what it is.
  if (PathExists(argument, argument, "")) CheckInputFile(argument, "the suite file");
  const fs::path suites = fs::path(DataRoot()) / "suites";
  const bool bare_name = argument.find('/') == std::string::npos && fs::path(argument).extension().empty();
  if (bare_name && !argument.empty() && fs::is_regular_file(suites / (argument + ".json"), error)) {
    return (suites / (argument + ".json")).string();
  }
  std::vector<std::string> shipped;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(suites, ec)) {
    if (entry.path().extension() == ".json") shipped.push_back(entry.path().stem().string());
  }
  std::sort(shipped.begin(), shipped.end());
  std::string known;
  for (const std::string& name : shipped) known += (known.empty() ? "" : ", ") + name;
  throw InputError(argument, "",
                   "no such suite file" +
                       (bare_name && !known.empty() ? " or shipped suite (shipped: " + known + ")" : std::string()));
}

double ParseWholeNumber(const std::string& text) {
  std::size_t used = 0;
  try {
    const double x = std::stod(text, &used);
    if (used == text.size()) return x;
  } catch (const std::exception&) {
  }
  return std::nan("");
}

CLI::Validator FiniteRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& value) -> std::string {
        const double x = ParseWholeNumber(value);
        if (!(x >= lo && x <= hi)) {
          return "must be a number in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "], got '" + value + "'";
        }
        return {};
      },
      "[" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
}

CLI::Validator NonEmptyPath() {
  return CLI::Validator([](std::string& value) -> std::string { return value.empty() ? "must not be empty" : ""; },
                        "PATH");
}

CLI::Validator WorkerCount() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const double n = ParseWholeNumber(value);
        if (!(n >= 0 && n <= 1024) || n != std::floor(n)) {
          return "must be a whole number from 0 (all cores) to 1024, got '" + value + "'";
        }
        return {};
      },
      "0..1024");
}

CLI::Validator SeedValue() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value.empty() || value.size() > 20 || value.find_first_not_of("0123456789") != std::string::npos ||
            (value.size() == 20 && value > "18446744073709551615")) {
          return "must be a non-negative integer (0 to 18446744073709551615), got '" + value + "'";
        }
        return {};
      },
      "SEED");
}

}  // namespace locobench::bench
