// Where locobench finds its shipped data (robots/, policies/, suites/): one rule for every command and room
// (docs/commands.md "Data root"), in this order:
//   1. $LOCOBENCH_HOME, when set;
//   2. beside the binary: the nearest of the executable's folder and its four parents that holds robots/, policies/
//      and suites/ (a build folder inside its tree, or a copied tree), else PREFIX/share/locobench for a binary in
//      PREFIX/bin (`cmake --install`);
//   3. the source tree the binary was built from, with a warning on stderr (once) naming it: the binary was moved
//      away from any data, and reads another tree's.
#pragma once

#include <string>

namespace locobench {

struct DataRootChoice {
  std::string path;
  std::string rule;  // "LOCOBENCH_HOME", "beside the binary", "install prefix", "build tree"
};

// The data root and the rule that chose it, computed once per process.
const DataRootChoice& FindDataRoot();
inline std::string DataRoot() { return FindDataRoot().path; }

// The rule for an executable at `executable` (exposed for tests): steps 2 and 3, without the environment.
DataRootChoice DataRootBeside(const std::string& executable, const std::string& build_tree);

}  // namespace locobench
