// `locobench play` as a user runs it: one episode equal, bit for bit, to the same cell in a suite file; its summary,
// report and video; and clear errors for malformed arguments.
#include "bench/play_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/input_file.h"
#include "reports/episode_video.h"
#include "reports/results_json.h"
#include "shell.h"
#include "tests/temp_dir.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Locobench;

const reports::EpisodeRow& OnlyEpisode(const reports::Results& results) {
  EXPECT_EQ(results.episodes.size(), 1u);
  return results.episodes.at(0);
}

TEST(PlayTest, TheEpisodeIsTheSuiteCellsBitForBit) {
  const fs::path dir = locobench::testing::UniqueTempDir("play");
  const std::string args =
      "--robot go1 --policy builtin:trot --terrain stairs_straight:step_height_m=0.06,length_m=16,width_m=6 "
      "--command 0.4,0,0.1 --seconds 4 --seed 7";
  const testing::ShellResult played = Locobench("play " + args + " --out " + (dir / "play").string());
  ASSERT_EQ(played.exit_code, 0) << played.output;
  EXPECT_NE(played.output.find("outcome: completed"), std::string::npos) << played.output;
  EXPECT_NE(played.output.find("lin_vel_error_mps"), std::string::npos) << played.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "play" / "report.html"));

  // The same cell written as a suite file, by hand.
  const json suite = {{"schema_version", 1},
                      {"name", "play"},
                      {"robots", {"go1"}},
                      {"policies", {"builtin:trot"}},
                      {"terrains",
                       {{{"type", "stairs_straight"},
                         {"params", {{"step_height_m", 0.06}}},
                         {"length_m", 16},
                         {"width_m", 6},
                         {"difficulties", {0.0}}}}},
                      {"commands", {{{"name", "play"}, {"vx_mps", 0.4}, {"vy_mps", 0.0}, {"yaw_rate_radps", 0.1}}}},
                      {"seeds", {7}},
                      {"episode_length_s", 4},
                      {"traces", "all"}};
  std::ofstream(dir / "suite.json") << suite.dump(2);
  const testing::ShellResult ran =
      Locobench("run " + (dir / "suite.json").string() + " --quiet --out " + (dir / "suite").string());
  ASSERT_EQ(ran.exit_code, 0) << ran.output;

  const reports::Results a = reports::ReadResultsJson((dir / "play" / "results.json").string());
  const reports::Results b = reports::ReadResultsJson((dir / "suite" / "results.json").string());
  const reports::EpisodeRow& pa = OnlyEpisode(a);
  const reports::EpisodeRow& pb = OnlyEpisode(b);
  EXPECT_EQ(pa.id, pb.id);
  ASSERT_EQ(pa.metrics.size(), pb.metrics.size());
  for (const auto& [name, value] : pa.metrics) {
    ASSERT_TRUE(pb.metrics.count(name)) << name;
    EXPECT_EQ(value.value, pb.metrics.at(name).value) << name;  // exactly: the same episode
  }
  // The trace, every sample of every column, byte for byte.
  ASSERT_FALSE(pa.trace.empty());
  EXPECT_EQ(ReadInputFile((dir / "play" / pa.trace).string(), "trace"),
            ReadInputFile((dir / "suite" / pb.trace).string(), "trace"));
}

TEST(PlayTest, TheVideoDecodesAndTheRobotMoves) {
  const fs::path dir = locobench::testing::UniqueTempDir("play-video");
  const std::string video = (dir / "trot.mp4").string();
  const testing::ShellResult r = Locobench(
      "play --robot go1 --policy builtin:trot --terrain random_uniform "
      "--difficulty 0.4 --seconds 2 --out " +
      (dir / "out").string() + " --video " + video);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("video:  " + video), std::string::npos) << r.output;
  const reports::VideoInfo info = reports::InspectVideo(video);
  EXPECT_EQ(info.frames, 50);  // 2 s at 25 frames per second
  EXPECT_EQ(info.width_px, 960);
  EXPECT_EQ(info.height_px, 540);
  // Consecutive frames differ: the legs swing and the ground passes under the following camera.
  EXPECT_GT(info.mean_frame_change, 0.5);
  EXPECT_FALSE(fs::exists(video + ".partial.mp4"));
}

TEST(PlayTest, AGifDecodesToo) {
  const fs::path dir = locobench::testing::UniqueTempDir("play-gif");
  const std::string video = (dir / "trot.gif").string();
  const testing::ShellResult r = Locobench("play --robot ask1 --policy builtin:trot --seconds 1 --out " +
                                           (dir / "out").string() + " --video " + video);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const reports::VideoInfo info = reports::InspectVideo(video);
  EXPECT_EQ(info.frames, 25);
  EXPECT_EQ(info.width_px, 480);
  EXPECT_EQ(info.height_px, 270);
  EXPECT_GT(info.mean_frame_change, 0.2);
}

TEST(PlayTest, MalformedArgumentsNameTheOption) {
  testing::ShellResult r = Locobench("play --robot go1 --policy builtin:trot --command 0.4,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--command: give three numbers: vx,vy,wz"), std::string::npos) << r.output;
  r = Locobench("play --robot go1 --policy builtin:trot --terrain stairs_straight:step_height_m=high");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--terrain: step_height_m: 'high' is not a number"), std::string::npos) << r.output;
  r = Locobench("play --robot go1 --policy builtin:trot --terrain stairz");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown terrain type 'stairz'"), std::string::npos) << r.output;
  r = Locobench("play --robot go1 --policy builtin:trot --gait frequency_hz");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--gait: 'frequency_hz' is not key=value"), std::string::npos) << r.output;
  const fs::path dir = locobench::testing::UniqueTempDir("play-bad-video");
  r = Locobench("play --robot go1 --policy builtin:trot --seconds 0.5 --out " + (dir / "out").string() + " --video " +
                (dir / "x.webm").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("a video must end in .mp4, .avi or .gif"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "results.json"));  // refused before the episode ran
  r = Locobench("play --robot go1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--policy is required"), std::string::npos) << r.output;
}

// The document play runs is the suite a user would write.
TEST(PlayTest, TheSuiteDocumentTakesTheTileSizeOutOfTheParameters) {
  PlayArgs args;
  args.robot = "ask1";
  args.policy = "ask1-seed";
  args.terrain = "pyramid_stairs_up:step_height_m=0.1,length_m=10";
  args.difficulty = 0.5;
  args.gait = "frequency_hz=2.5";
  const json doc = PlaySuite(args);
  EXPECT_EQ(doc["terrains"][0]["type"], "pyramid_stairs_up");
  EXPECT_EQ(doc["terrains"][0]["length_m"], 10.0);
  EXPECT_EQ(doc["terrains"][0]["params"], json({{"step_height_m", 0.1}}));
  EXPECT_EQ(doc["terrains"][0]["difficulties"], json({0.5}));
  EXPECT_EQ(doc["gait"], json({{"frequency_hz", 2.5}}));
  EXPECT_EQ(doc["commands"][0]["vx_mps"], 0.5);
}

}  // namespace
}  // namespace locobench::bench
