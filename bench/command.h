// How a subcommand plugs into the `locobench` executable. Each command lives in bench/<name>_command.{h,cc} and
// exposes one Add<Name>Command(CLI::App& root) that adds its subcommand and sets its callback.
//
// Inside a callback:
//  - bad user input: throw locobench::InputError (main prints "file: field: what is wrong" and exits 2);
//  - a non-zero exit for another reason: throw CLI::RuntimeError(code);
//  - machine-readable output goes to stdout (with --json); progress and warnings go to stderr.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "common/data_root.h"  // DataRoot(): where robots/, policies/ and suites/ are

namespace locobench::bench {

// A suite argument: a file path, or a shipped suite's name (`smoke` → DataRoot()/suites/smoke.json). Throws
// InputError naming the argument and the shipped suites when neither exists.
std::string ResolveSuiteArgument(const std::string& argument);

// The whole text as a number (std::stod's syntax); NaN when it is not one or has characters after it.
double ParseWholeNumber(const std::string& text);

// --jobs: 0 (all cores) … 1024, with a message that says so.
CLI::Validator WorkerCount();
// A seed: a whole number from 0 to 2^64 − 1, written in decimal digits (no sign: "-1" would wrap to 2^64 − 1).
CLI::Validator SeedValue();

// A finite number in [lo, hi] (CLI11's Range lets NaN through: every comparison with it is false).
CLI::Validator FiniteRange(double lo, double hi);

// --out DIR: a non-empty path (an empty one would silently mean the default).
CLI::Validator NonEmptyPath();

}  // namespace locobench::bench
