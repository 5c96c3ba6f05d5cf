#include "reports/results_json.h"

#include <gtest/gtest.h>

#include <functional>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "common/input_file.h"
#include "common/output_file.h"
#include "json_schema_subset.h"
#include "sample_results.h"

namespace locobench::reports {
namespace {

using nlohmann::json;

json LoadSchema() {
  return json::parse(ReadInputFile(std::string(LOCOBENCH_SOURCE_DIR) + "/docs/results-schema.json", "the file"));
}

TEST(ResultsJson, WrittenFileValidatesAgainstTheShippedSchema) {
  const Results results = testing::MakeSweepResults();
  const std::string path = testing::TestOutputDir("schema") + "/results.json";
  WriteResultsJson(results, path);
  const json instance = json::parse(ReadInputFile(path, "the file"));

  testing::SchemaSubsetValidator validator(LoadSchema());
  const std::vector<std::string> errors = validator.Validate(instance);
  for (const std::string& e : errors) ADD_FAILURE() << e;
  EXPECT_TRUE(errors.empty());

  // A complete implementation as a second opinion, when this machine has one (python3-jsonschema).
  if (std::system("python3 -c 'import jsonschema' >/dev/null 2>&1") == 0) {
    const std::string cmd = "python3 -c 'import json,sys,jsonschema; s=json.load(open(sys.argv[1])); "
                            "jsonschema.Draft202012Validator.check_schema(s); "
                            "jsonschema.Draft202012Validator(s).validate(json.load(open(sys.argv[2])))' '" +
                            std::string(LOCOBENCH_SOURCE_DIR) + "/docs/results-schema.json' '" + path + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  } else {
    GTEST_LOG_(INFO) << "python3 jsonschema not installed: validated with the built-in subset validator only";
  }
}

TEST(ResultsJson, SchemaRejectsBrokenFiles) {
  // The schema test above is only worth something if the schema catches mistakes.
  json instance = json::parse(ResultsToJsonString(testing::MakeSweepResults()));
  testing::SchemaSubsetValidator validator(LoadSchema());
  json bad_status = instance;
  bad_status["episodes"][0]["status"] = "crashed";
  EXPECT_FALSE(validator.Validate(bad_status).empty());
  json string_metric = instance;
  string_metric["episodes"][0]["metrics"]["distance_m"] = "1.0";
  EXPECT_FALSE(validator.Validate(string_metric).empty());
  json missing_context = instance;
  missing_context.erase("context");
  EXPECT_FALSE(validator.Validate(missing_context).empty());
  json bad_rate = instance;
  bad_rate["aggregates"][0]["success_rate"]["value"] = 1.5;
  EXPECT_FALSE(validator.Validate(bad_rate).empty());
  json bad_name = instance;
  bad_name["episodes"][0]["metrics"]["Distance"] = 1.0;
  EXPECT_FALSE(validator.Validate(bad_name).empty());
}

TEST(ResultsJson, RoundTripKeepsEveryFieldAndTheBytes) {
  const Results a = testing::MakeSweepResults();
  const std::string path = testing::TestOutputDir("roundtrip") + "/results.json";
  WriteResultsJson(a, path);
  const Results b = ReadResultsJson(path);

  EXPECT_EQ(b.schema_version, 1);
  EXPECT_EQ(b.context.git_commit, a.context.git_commit);
  EXPECT_EQ(b.context.seeds, a.context.seeds);
  EXPECT_EQ(b.context.suite, a.context.suite);
  EXPECT_EQ(b.context.jobs, 2);
  ASSERT_EQ(b.episodes.size(), a.episodes.size());
  for (size_t i = 0; i < a.episodes.size(); ++i) {
    const EpisodeRow &ea = a.episodes[i], &eb = b.episodes[i];
    EXPECT_EQ(eb.id, ea.id);
    EXPECT_EQ(eb.status, ea.status);
    EXPECT_EQ(eb.message, ea.message);
    EXPECT_EQ(eb.seed, ea.seed);
    EXPECT_EQ(eb.difficulty, ea.difficulty);
    EXPECT_EQ(eb.trace, ea.trace);
    EXPECT_EQ(eb.command.name, ea.command.name);
    ASSERT_EQ(eb.command.segments.size(), ea.command.segments.size());
    EXPECT_EQ(eb.command.segments[1].command.yaw_rate_radps, ea.command.segments[1].command.yaw_rate_radps);
    ASSERT_EQ(eb.metrics.size(), ea.metrics.size()) << ea.id;
    for (const auto& [name, va] : ea.metrics) {
      const metrics::MetricValue& vb = eb.metrics.at(name);
      if (va.value && std::isfinite(*va.value)) {
        ASSERT_TRUE(vb.value.has_value()) << name;
        EXPECT_EQ(*vb.value, *va.value) << name << ": doubles must round-trip exactly";
      } else {
        EXPECT_FALSE(vb.value.has_value()) << name;
        EXPECT_FALSE(vb.status.empty()) << name;
      }
    }
  }
  ASSERT_EQ(b.aggregates.size(), a.aggregates.size());
  EXPECT_EQ(b.aggregates[1].success_rate.successes, a.aggregates[1].success_rate.successes);
  EXPECT_EQ(*b.aggregates[1].success_rate.lower, *a.aggregates[1].success_rate.lower);
  EXPECT_EQ(*b.aggregates[0].metrics.at("lin_vel_error_mps").ci_high, *a.aggregates[0].metrics.at("lin_vel_error_mps").ci_high);
  EXPECT_EQ(b.aggregates[2].status_counts.at("error"), 1);
  ASSERT_EQ(b.thresholds.size(), 1u);
  EXPECT_EQ(b.thresholds[0].threshold.status, a.thresholds[0].threshold.status);
  EXPECT_EQ(*b.thresholds[0].threshold.difficulty, *a.thresholds[0].threshold.difficulty);

  // Written again from what was read: the same bytes.
  EXPECT_EQ(ResultsToJsonString(b), ReadInputFile(path, "the file"));
}

// Sweep points on episodes and aggregates, and a sweep curve's threshold (axis, at_difficulty, value), read back as
// written; the file validates.
TEST(ResultsJson, SweepPointsAndSweepThresholdsRoundTrip) {
  Results a = testing::MakeSweepResults();
  for (EpisodeRow& e : a.episodes) {
    e.sweep = {"friction", 1.0 - e.difficulty};
    e.difficulty = 0.5;
  }
  FillAggregatesAndThresholds(&a);
  ASSERT_EQ(a.thresholds.size(), 1u);
  ASSERT_EQ(a.thresholds[0].axis, "friction");
  const std::string path = testing::TestOutputDir("sweep-roundtrip") + "/results.json";
  WriteResultsJson(a, path);
  const json written = json::parse(ReadInputFile(path, "the file"));
  EXPECT_EQ(written["episodes"][0]["sweep"], json({{"parameter", "friction"}, {"value", 1.0}}));
  EXPECT_EQ(written["thresholds"][0]["axis"], "friction");
  EXPECT_EQ(written["thresholds"][0]["at_difficulty"], 0.5);
  EXPECT_FALSE(written["thresholds"][0].contains("difficulty"));  // a sweep's crossing is a value, not a difficulty
  EXPECT_NEAR(written["thresholds"][0]["value"].get<double>(), 0.5, 1e-12);
  const Results b = ReadResultsJson(path);
  EXPECT_EQ(b.episodes[5].sweep, a.episodes[5].sweep);
  EXPECT_EQ(b.aggregates[1].key, a.aggregates[1].key);
  EXPECT_EQ(b.thresholds[0].axis, "friction");
  EXPECT_EQ(b.thresholds[0].at_difficulty, 0.5);
  EXPECT_EQ(b.thresholds[0].threshold.difficulty, a.thresholds[0].threshold.difficulty);
  EXPECT_EQ(ResultsToJsonString(b), ReadInputFile(path, "the file"));

  testing::SchemaSubsetValidator validator(LoadSchema());
  const auto errors = validator.Validate(written);
  EXPECT_TRUE(errors.empty()) << (errors.empty() ? "" : errors.front());
}

TEST(ResultsJson, NonFiniteNumbersAreNullWithAStatus) {
  const Results r = testing::MakeSweepResults();
  const std::string text = ResultsToJsonString(r);
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("Infinity"), std::string::npos);
  EXPECT_EQ(text.find("inf,"), std::string::npos);
  const json j = json::parse(text);
  const json* diverged = nullptr;
  for (const json& e : j["episodes"]) {
    if (e["status"] == "diverged") diverged = &e;
  }
  ASSERT_NE(diverged, nullptr);
  EXPECT_TRUE((*diverged)["metrics"]["mech_power_w"].is_null());
  EXPECT_EQ((*diverged)["metric_status"]["mech_power_w"], "non-finite result");
  EXPECT_TRUE((*diverged)["metrics"]["torque_peak_nm"].is_null());
  // A metric missing for a reason carries that reason.
  EXPECT_TRUE(j["episodes"][0]["metrics"]["time_to_fall_s"].is_null());
  EXPECT_EQ(j["episodes"][0]["metric_status"]["time_to_fall_s"], "no fall");
  // Finite values have no status entry.
  EXPECT_FALSE(j["episodes"][0]["metric_status"].contains("lin_vel_error_mps"));
}

TEST(ResultsJson, ReaderIgnoresUnknownFieldsAndToleratesOptionalOnes) {
  json j = json::parse(ResultsToJsonString(testing::MakeSweepResults()));
  j["future_top_level"] = {{"x", 1}};
  j["episodes"][0]["new_field"] = "from schema 1.1";
  j["context"]["gpu"] = "none";
  j.erase("aggregates");
  j.erase("thresholds");
  j["episodes"][0].erase("message");
  const Results r = ResultsFromJsonString(j.dump(), "results.json");
  EXPECT_EQ(r.episodes.size(), 14u);
  EXPECT_TRUE(r.aggregates.empty());
  EXPECT_EQ(r.episodes[0].message, "");
}

// The reader's error for `j`, as "file: field: what".
std::string ReadError(const json& j) {
  try {
    ResultsFromJsonString(j.dump(), "results.json");
  } catch (const InputError& e) {
    return e.field() + " | " + e.what();
  }
  return "no error";
}

TEST(ResultsJson, ReaderErrorsNameTheField) {
  const json good = json::parse(ResultsToJsonString(testing::MakeSweepResults()));
  json j = good;
  j["episodes"][3]["status"] = "crashed";
  EXPECT_NE(ReadError(j).find("episodes[3].status | "), std::string::npos) << ReadError(j);
  EXPECT_NE(ReadError(j).find("must be one of completed, fell, left_terrain, diverged, error"), std::string::npos);
  j = good;
  j["episodes"][0].erase("robot");
  EXPECT_NE(ReadError(j).find("episodes[0].robot | "), std::string::npos) << ReadError(j);
  j = good;
  j["episodes"][1]["metrics"]["distance_m"] = "far";
  EXPECT_NE(ReadError(j).find("episodes[1].metrics.distance_m | "), std::string::npos) << ReadError(j);
  j = good;
  j["aggregates"][0]["success_rate"]["n"] = 2.5;
  EXPECT_NE(ReadError(j).find("aggregates[0].success_rate.n | "), std::string::npos) << ReadError(j);
  j = good;
  j["schema_version"] = 2;
  EXPECT_NE(ReadError(j).find("schema_version | "), std::string::npos) << ReadError(j);
  EXPECT_NE(ReadError(json::array()).find("must be an object"), std::string::npos);
  try {
    ResultsFromJsonString("{ not json", "dir/results.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "dir/results.json");
  }
  EXPECT_THROW(ReadResultsJson("/nonexistent/results.json"), InputError);
}

// Results that break their documented ranges are refused (report and compare exit 2), naming the field.
TEST(ResultsJson, ValuesOutsideTheirRangesAndRepeatedIdsAreRefused) {
  const json good = json::parse(ResultsToJsonString(testing::MakeSweepResults()));
  const std::string repeated = good["episodes"][1]["id"];
  const struct {
    std::function<void(json&)> edit;
    std::string expected;  // "field | what"
  } cases[] = {
      {[](json& j) { j["episodes"][0]["metrics"]["success"] = 1.5; },
       "episodes[0].metrics.success | results.json: episodes[0].metrics.success: 1.5 is outside the metric's range "
       "[0, 1]"},
      {[](json& j) { j["episodes"][2]["metrics"]["lin_vel_error_mps"] = -0.1; },
       "-0.1 is outside the metric's range [0, inf]"},
      {[](json& j) { j["episodes"][4]["id"] = j["episodes"][1]["id"]; },
       "episodes[4].id | results.json: episodes[4].id: '" + repeated + "' is listed twice"},
      {[](json& j) { j["aggregates"][1]["status_counts"]["fell"] = -1; }, "aggregates[1].status_counts.fell | "},
      {[](json& j) { j["aggregates"][0]["success_rate"]["value"] = 1.2; },
       "aggregates[0].success_rate.value: must be in [0, 1], got 1.2"},
      {[](json& j) { j["aggregates"][0]["success_rate"]["successes"] = 9; },
       "aggregates[0].success_rate.successes: is more than n"},
      {[](json& j) { j["aggregates"][0]["n_episodes"] = 0; }, "aggregates[0].n_episodes | "},
  };
  for (const auto& c : cases) {
    json j = good;
    c.edit(j);
    EXPECT_NE(ReadError(j).find(c.expected), std::string::npos) << ReadError(j);
  }
  // Large values inside a range still read (the gate judges them: gate_rules_test.cc).
  json j = good;
  j["episodes"][0]["metrics"]["lin_vel_error_mps"] = 1e308;
  EXPECT_EQ(ReadError(j), "no error");
}

TEST(ResultsJson, ShardAndMergeContextRoundTripAndValidate) {
  Results shard = testing::MakeSweepResults();
  shard.context.shard = ShardInfo{2, 3, "0123456789abcdef", 40, {}};
  for (size_t k = 0; k < shard.episodes.size(); ++k) shard.context.shard->positions.push_back(3 * k + 1);
  Results merged = testing::MakeSweepResults();
  merged.context.merged_from = {{1, "a", "2026-12-16T10:00:00Z", 2}, {2, "b", "2026-12-16T10:01:00Z", 4}};
  testing::SchemaSubsetValidator validator(LoadSchema());
  for (const Results& results : {shard, merged}) {
    const std::string text = ResultsToJsonString(results);
    const Results back = ResultsFromJsonString(text, "results.json");
    EXPECT_EQ(ResultsToJsonString(back), text);
    const auto errors = validator.Validate(json::parse(text));
    EXPECT_TRUE(errors.empty()) << errors.front();
  }
  const Results back = ResultsFromJsonString(ResultsToJsonString(shard), "results.json");
  ASSERT_TRUE(back.context.shard);
  EXPECT_EQ(back.context.shard->index, 2);
  EXPECT_EQ(back.context.shard->count, 3);
  EXPECT_EQ(back.context.shard->suite_hash, "0123456789abcdef");
  EXPECT_EQ(back.context.shard->positions, shard.context.shard->positions);
  EXPECT_TRUE(back.context.merged_from.empty());
  // A shard whose context is missing a field names it.
  json j = json::parse(ResultsToJsonString(shard));
  j["context"]["shard"].erase("suite_hash");
  EXPECT_NE(ReadError(j).find("context.shard.suite_hash | "), std::string::npos) << ReadError(j);
}

TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemporary) {
  const std::string dir = testing::TestOutputDir("atomic");
  const std::string path = dir + "/sub/results.json";
  WriteFileAtomically(path, "first");
  WriteFileAtomically(path, "second");
  EXPECT_EQ(ReadInputFile(path, "the file"), "second");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/sub")) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "results.json");
  }
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace locobench::reports
