// What results.json's context records about this build and machine.
#pragma once

#include <string>

namespace locobench::bench {

std::string Version();
std::string BuildType();
std::string BulletVersion();
// The source tree's commit ("+dirty" when it has uncommitted changes); "" when git or the tree is not there.
std::string GitCommit();
std::string HostName();
std::string CpuDescription();  // "model name × N cores"
std::string UtcNowIso8601();

}  // namespace locobench::bench
