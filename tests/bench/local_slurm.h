// A one-node Slurm cluster on this machine for a test, started by scripts/local_slurm.sh under the test's own
// directory (munged, slurmctld, slurmd as root; slurm.conf generated there, on free ports). The constructor sets
// $SLURM_CONF for this process and its children; the destructor cancels what is left and stops the daemons.
//
// When the cluster cannot start, error() says why (not root, a package missing, a daemon that did not come up, with
// the end of its log); tests fail with it rather than skip.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "shell.h"

namespace locobench::bench::testing {

class LocalSlurm {
 public:
  explicit LocalSlurm(const std::filesystem::path& dir) : dir_(dir) {
    // munged needs every directory above its socket searchable; the test's own temporary directory is private.
    std::filesystem::permissions(dir.parent_path(),
                                 std::filesystem::perms::others_exec | std::filesystem::perms::group_exec,
                                 std::filesystem::perm_options::add);
    const ShellResult r = Shell(Script() + " start " + dir.string() + " 2");
    started_ = true;
    if (r.exit_code != 0) {
      error_ = r.output;
      return;
    }
    setenv("SLURM_CONF", (dir / "slurm.conf").c_str(), 1);
  }
  ~LocalSlurm() {
    if (started_) Shell(Script() + " stop " + dir_.string());
  }
  LocalSlurm(const LocalSlurm&) = delete;
  LocalSlurm& operator=(const LocalSlurm&) = delete;

  const std::string& error() const { return error_; }
  // The end of slurmctld's and slurmd's logs, for a failure message.
  std::string Logs() const {
    std::string logs;
    for (const char* name : {"slurmctld.log", "slurmd.log"}) {
      std::ifstream in(dir_ / name);
      std::stringstream text;
      text << in.rdbuf();
      const std::string all = text.str();
      logs += std::string("--- end of ") + name + "\n" + all.substr(all.size() > 3000 ? all.size() - 3000 : 0);
    }
    return logs;
  }

 private:
  static std::string Script() { return std::string(LOCOBENCH_SOURCE_DIR) + "/scripts/local_slurm.sh"; }

  std::filesystem::path dir_;
  bool started_ = false;
  std::string error_;
};

}  // namespace locobench::bench::testing
