// Golden output: the exact bytes of a small results.json. A change of the format (key names, order, number
// formatting, null handling) fails here and must come with a deliberate update of data/results_golden.json — and,
// if a field changes meaning or disappears, a new schema_version. To regenerate after such a change:
//   LOCOBENCH_UPDATE_GOLDEN=1 ./reports_results_golden_test
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "common/input_file.h"
#include "common/output_file.h"
#include "reports/aggregation.h"
#include "reports/results_json.h"

namespace locobench::reports {
namespace {

Results MakeTinyResults() {
  Results r;
  r.context.locobench_version = "0.1.0";
  r.context.git_commit = "abc123";
  r.context.build_type = "Release";
  r.context.bullet_version = "3.24";
  r.context.host = "h";
  r.context.cpu = "c";
  r.context.created_utc = "2026-12-13T00:00:00Z";
  r.context.jobs = 1;
  r.context.suite = {{"name", "tiny"}};
  r.context.seeds = {7};
  for (int k = 0; k < 3; ++k) {  // two episodes at difficulty 0, one (fallen) at 1: a two-point sweep
    EpisodeRow e;
    e.id = "go1/flat/seed" + std::to_string(7 + k);
    e.robot = "go1";
    e.policy = "builtin:trot";
    e.terrain_type = "flat";
    e.difficulty = k < 2 ? 0.0 : 1.0;
    e.command = Command{"forward_0.5", {{0.0, {0.5, 0.0, 0.0}}}};
    e.seed = static_cast<std::uint64_t>(7 + k);
    e.status = k == 0 ? EpisodeStatus::kCompleted : EpisodeStatus::kFell;
    e.message = k == 0 ? "" : "base touched the ground";
    e.metrics["lin_vel_error_mps"] = metrics::MetricValue::Of(k == 0 ? 0.1 : 1.0 / 3.0);
    e.metrics["success"] = metrics::MetricValue::Of(k == 0 ? 1.0 : 0.0);
    e.metrics["time_to_fall_s"] = k == 0 ? metrics::MetricValue::Missing("no fall") : metrics::MetricValue::Of(3.2);
    r.episodes.push_back(e);
  }
  FillAggregatesAndThresholds(&r);
  return r;
}

TEST(ResultsGolden, ExactBytes) {
  const std::string golden_path = std::string(LOCOBENCH_TEST_DATA_DIR) + "/results_golden.json";
  const std::string text = ResultsToJsonString(MakeTinyResults());
  if (std::getenv("LOCOBENCH_UPDATE_GOLDEN") != nullptr) WriteFileAtomically(golden_path, text);
  EXPECT_EQ(text, ReadInputFile(golden_path, "the file"));
}

}  // namespace
}  // namespace locobench::reports
