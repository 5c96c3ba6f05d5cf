// docs/architecture.md's one-way dependencies, checked on the sources (as MuJoCo checks its engine with a grep): Bullet
// only in sim/, metrics/ and reports/ never see Bullet or policies, robots/ and terrains/ never see sim/, the episode
// engine never sees reports/ or bench/, and the trainer never sees bench/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Includes of each source file of a room, as written.
std::map<std::string, std::vector<std::string>> IncludesOfRoom(const std::string& room) {
  std::map<std::string, std::vector<std::string>> out;
  const fs::path dir = fs::path(LOCOBENCH_SOURCE_DIR) / room;
  const std::regex include(R"re(^\s*#\s*include\s*[<"]([^>"]+)[>"])re");
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    std::ifstream file(entry.path());
    std::string line;
    while (std::getline(file, line)) {
      std::smatch match;
      if (std::regex_search(line, match, include)) out[entry.path().string()].push_back(match[1].str());
    }
  }
  return out;
}

bool IsBullet(const std::string& header) {
  return header.rfind("Bullet", 0) == 0 || header.rfind("LinearMath", 0) == 0 || header.rfind("bt", 0) == 0;
}

void ExpectNoInclude(const std::string& room, const std::function<bool(const std::string&)>& forbidden,
                     const std::string& why) {
  for (const auto& [file, includes] : IncludesOfRoom(room)) {
    for (const std::string& header : includes) EXPECT_FALSE(forbidden(header)) << file << " includes " << header << ": " << why;
  }
}

TEST(RoomDependenciesTest, BulletStaysInSim) {
  for (const std::string room : {"common", "robots", "terrains", "policies", "metrics", "episodes", "reports", "train",
                                 "bench"}) {
    ExpectNoInclude(room, IsBullet, "Bullet belongs to sim/ only");
  }
}

TEST(RoomDependenciesTest, SimsPublicHeadersHideBullet) {
  // bench/ includes sim/world.h and sim/heightfield_ground.h; only sim's .cc files (and its *_bullet.h and
  // multibody_builder.h internals) may include Bullet.
  for (const auto& [file, includes] : IncludesOfRoom("sim")) {
    const std::string name = fs::path(file).filename().string();
    if (name == "world.h" || name == "heightfield_ground.h") {
      for (const auto& header : includes) EXPECT_FALSE(IsBullet(header)) << file << " includes " << header;
    }
  }
}

TEST(RoomDependenciesTest, MetricsAndReportsAreSimulationFree) {
  auto sim_or_policies = [](const std::string& h) {
    return h.rfind("sim/", 0) == 0 || h.rfind("policies/", 0) == 0 || h.rfind("bench/", 0) == 0;
  };
  ExpectNoInclude("metrics", sim_or_policies, "metrics are pure functions of a recorded episode");
  ExpectNoInclude("reports", sim_or_policies, "reports read results, never the live simulation");
}

TEST(RoomDependenciesTest, LowerRoomsDoNotReachUp) {
  auto upper = [](const std::string& h) {
    return h.rfind("sim/", 0) == 0 || h.rfind("bench/", 0) == 0 || h.rfind("policies/", 0) == 0 ||
           h.rfind("metrics/", 0) == 0 || h.rfind("reports/", 0) == 0;
  };
  ExpectNoInclude("robots", upper, "robots/ is below every other room");
  ExpectNoInclude("terrains", upper, "terrains/ is below every other room");
  ExpectNoInclude("policies", [](const std::string& h) { return h.rfind("sim/", 0) == 0 || h.rfind("bench/", 0) == 0; },
                  "policies never use the simulator");
}

TEST(RoomDependenciesTest, TheEpisodeEngineServesBenchAndTrainButUsesNeither) {
  auto above = [](const std::string& h) {
    return h.rfind("reports/", 0) == 0 || h.rfind("bench/", 0) == 0 || h.rfind("train/", 0) == 0;
  };
  ExpectNoInclude("episodes", above, "episodes/ is below bench/ and train/, and reports read what it records");
  if (fs::exists(fs::path(LOCOBENCH_SOURCE_DIR) / "train")) {
    ExpectNoInclude("train", [](const std::string& h) { return h.rfind("bench/", 0) == 0; },
                    "the trainer steps the episode engine, never the command line");
  }
}

TEST(RoomDependenciesTest, CommonUsesNoOtherRoom) {
  auto room = [](const std::string& h) {
    for (const char* r : {"robots/", "terrains/", "sim/", "policies/", "metrics/", "episodes/", "reports/", "bench/"}) {
      if (h.rfind(r, 0) == 0) return true;
    }
    return false;
  };
  ExpectNoInclude("common", room, "common/ is below every room");
}

}  // namespace
