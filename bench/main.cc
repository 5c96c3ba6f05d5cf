// locobench: the command line. Each subcommand lives in bench/<name>_command.cc.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "bench/build_info.h"
#include "bench/compare_command.h"
#include "bench/list_command.h"
#include "bench/merge_command.h"
#include "bench/play_command.h"
#include "bench/policy_command.h"
#include "bench/report_command.h"
#include "bench/robot_command.h"
#include "bench/run_command.h"
#include "bench/slurm_command.h"
#include "bench/terrain_command.h"
#include "bench/train_command.h"
#include "common/error.h"
#include "common/utf8.h"

int main(int argc, char** argv) {
  CLI::App app{"locobench: a benchmark for legged-robot locomotion policies in Bullet"};
  app.set_version_flag("--version", locobench::bench::VersionLine());
  app.require_subcommand(1);
  locobench::bench::AddRunCommand(app);
  locobench::bench::AddRobotCommand(app);
  locobench::bench::AddTerrainCommand(app);
  locobench::bench::AddPolicyCommand(app);
  locobench::bench::AddReportCommand(app);
  locobench::bench::AddCompareCommand(app);
  locobench::bench::AddTrainCommand(app);
  locobench::bench::AddMergeCommand(app);
  locobench::bench::AddSlurmCommand(app);
  locobench::bench::AddListCommand(app);
  locobench::bench::AddPlayCommand(app);
  // Paths and names from the command line reach results.json and --json output, which hold only UTF-8: refused here,
  // before anything is read or written. So is an empty argument: CLI11 reads `--difficulty ''` as the default, and
  // no option or positional has a meaning for "".
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument(argv[i]);
    if (argument.empty() || (argument.rfind("--", 0) == 0 && argument.find('=') == argument.size() - 1)) {
      std::cerr << "error: command line: argument " << i << " (" << argv[i]
                << ") gives an empty value; leave the option out for its default\n";
      return 2;
    }
    if (!locobench::IsUtf8(argv[i])) {
      std::cerr << "error: command line: argument " << i << " (" << argv[i]
                << ") is not valid UTF-8 (results and --json output are JSON, which holds only UTF-8)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& error) {
    return error.get_exit_code();
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    app.exit(error);  // prints the message and the usage hint
    return 2;
  } catch (const locobench::InputError& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& error) {
    // A path the user gave that cannot be made or written (--out under a regular file, no permission): bad input.
    std::cerr << "error: " << error.path1().string() << ": " << error.code().message() << " (" << error.what() << ")\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "internal error: " << error.what() << "\n";
    return 3;
  }
  return 0;
}
