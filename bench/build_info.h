// What results.json's context records about this build and machine.
#pragma once

#include <string>

namespace locobench::bench {

std::string Version();
std::string BuildType();
std::string BulletVersion();
// The commit this binary was built from ("+dirty" when tracked files differed from it); "" when the build had no git.
std::string GitCommit();
std::string HostName();
std::string CpuDescription();  // "model name × N cores"
std::string UtcNowIso8601();
// "locobench VERSION (commit COMMIT, BUILD_TYPE build, Bullet VERSION)": what --version prints, the same values
// results.json's context records.
std::string VersionLine();

}  // namespace locobench::bench
