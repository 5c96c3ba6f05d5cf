#include "bench/build_info.h"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <thread>

#include "bench/command.h"
#include "build_commit.h"

#ifndef LOCOBENCH_VERSION
#define LOCOBENCH_VERSION "0"
#endif
#ifndef LOCOBENCH_BUILD_TYPE
#define LOCOBENCH_BUILD_TYPE ""
#endif
#ifndef LOCOBENCH_BULLET_VERSION
#define LOCOBENCH_BULLET_VERSION ""
#endif

namespace locobench::bench {

std::string Version() { return LOCOBENCH_VERSION; }
std::string BuildType() { return LOCOBENCH_BUILD_TYPE; }
std::string BulletVersion() { return LOCOBENCH_BULLET_VERSION; }

std::string GitCommit() { return LOCOBENCH_GIT_COMMIT; }

std::string VersionLine() {
  const std::string commit = GitCommit().empty() ? "unknown" : GitCommit();
  return "locobench " + Version() + " (commit " + commit + ", " + BuildType() + " build, Bullet " + BulletVersion() + ")";
}

std::string HostName() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0) return "";
  return name.data();
}

std::string CpuDescription() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return model + " x " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

std::string UtcNowIso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::array<char, 32> text{};
  std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text.data();
}

}  // namespace locobench::bench
