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

namespace locobench::bench {

// Directory that holds robots/, suites/ and policies/ (the source tree, or $LOCOBENCH_HOME when set).
std::string DataRoot();

}  // namespace locobench::bench
