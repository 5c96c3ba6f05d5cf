#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "common/input_file.h"
#include "common/output_file.h"
#include "reports/gzip.h"
#include "reports/summary_md.h"
#include "reports/trace.h"
#include "sample_results.h"

namespace locobench::reports {
namespace {

TEST(SummaryMarkdown, AggregateTableAndThresholds) {
  const Results r = testing::MakeSweepResults();
  const std::string md = SummaryMarkdown(r);
  EXPECT_NE(
      md.find("| robot | policy | terrain | difficulty | command | n | ended early | success | lin_vel_error_mps |"),
      std::string::npos);
  // One row per aggregate, header and separator lines: 3 cells → 3 rows starting with "| go1 |" in the table.
  size_t rows = 0;
  for (size_t pos = md.find("| go1 | builtin:trot | stairs |"); pos != std::string::npos;
       pos = md.find("| go1 | builtin:trot | stairs |", pos + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, 3u + 1u);  // three aggregate rows, one threshold row
  EXPECT_NE(md.find("4/4 = 100 %"), std::string::npos) << md;
  EXPECT_NE(md.find("2/4 = 50 %"), std::string::npos);
  EXPECT_NE(md.find("0/5 = 0 %"), std::string::npos);  // the error episode is not counted
  EXPECT_NE(md.find("fell 4, diverged 1, error 1"), std::string::npos);
  EXPECT_NE(md.find("crossed"), std::string::npos);
  EXPECT_EQ(md.find("nan"), std::string::npos);
  const std::string path = testing::TestOutputDir("summary") + "/summary.md";
  WriteSummaryMarkdown(r, path);
  EXPECT_EQ(ReadInputFile(path, "the file"), md);
}

TEST(Outcome, StatusAndSuccessInWords) {
  EpisodeRow row;
  row.metrics["success"] = metrics::MetricValue::Of(1.0);
  EXPECT_EQ(Outcome(row), "completed, successful");
  row.metrics["success"] = metrics::MetricValue::Of(0.0);
  row.metrics["progress_ratio"] = metrics::MetricValue::Of(0.664);
  EXPECT_EQ(Outcome(row), "completed, not successful (progress 0.66)");
  row.status = EpisodeStatus::kFell;
  row.message = "FL_thigh touched the ground";
  row.metrics["time_to_fall_s"] = metrics::MetricValue::Of(7.3);
  EXPECT_EQ(Outcome(row), "fell at 7.30 s: FL_thigh touched the ground");
  row.status = EpisodeStatus::kLeftTerrain;
  row.message.clear();
  EXPECT_EQ(Outcome(row), "left the terrain");
  row.status = EpisodeStatus::kError;
  row.message = "policy failed";
  EXPECT_EQ(Outcome(row), "error: policy failed");
}

TEST(SummaryMarkdown, SignificantDigits) {
  EXPECT_EQ(FormatSignificant(0.123456), "0.123");
  EXPECT_EQ(FormatSignificant(12.3456), "12.3");
  EXPECT_EQ(FormatSignificant(0.0), "0.00");
  EXPECT_EQ(FormatSignificant(123456.0), "1.23e+05");
  EXPECT_EQ(FormatSignificant(std::nan("")), "–");
}

TEST(Trace, ColumnsFromAnEpisodeRecord) {
  const metrics::EpisodeRecord rec = testing::MakeWalkingRecord();
  const Trace t = MakeTrace(rec);
  ASSERT_EQ(t.rows.size(), rec.samples.size());
  for (const char* c : {"time_s", "cmd_vx_mps", "vx_mps", "yaw_rate_radps", "p_WB_x_m", "FL_z_m", "RR_terrain_m",
                        "FL_force_N", "FL_desired_contact", "FL_hip_q_rad", "RR_calf_tau_nm"}) {
    EXPECT_TRUE(t.Has(c)) << c;
  }
  EXPECT_EQ(t.columns.size(), 15u + 4u * 8u + 12u * 3u);
  EXPECT_DOUBLE_EQ(t.Column("time_s")[9], rec.samples[9].state.time_s);
  EXPECT_DOUBLE_EQ(t.Column("FL_z_m")[9], rec.samples[9].state.p_WF[0].z());
  // The sole is the bottom of the foot sphere: in stance it sits on the ground under it.
  EXPECT_DOUBLE_EQ(t.Column("FL_sole_z_m")[9], rec.samples[9].state.p_WF[0].z() - rec.foot_radius_m[0]);
  EXPECT_DOUBLE_EQ(t.Column("FL_sole_ground_m")[9], rec.samples[9].sole_ground_height_m[0]);
  EXPECT_NEAR(t.Column("FL_sole_z_m")[1], t.Column("FL_sole_ground_m")[1], 1e-12);  // FL is in stance at 0.04 s
  EXPECT_DOUBLE_EQ(t.Column("cmd_yaw_rate_radps").back(), 0.4);
}

TEST(Trace, CsvRoundTripWithBlankNonFinite) {
  metrics::EpisodeRecord rec = testing::MakeWalkingRecord(0.05, 2.0);
  for (metrics::EpisodeSample& s : rec.samples) s.desired_contact[1] = std::nan("");
  const Trace a = MakeTrace(rec);
  const std::string path = testing::TestOutputDir("trace") + "/trace.csv";
  WriteTraceCsv(a, path);
  const std::string csv = ReadInputFile(path, "the file");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_NE(csv.find(",,"), std::string::npos);  // the blank FR_desired_contact
  const Trace b = ReadTraceCsv(path);
  ASSERT_EQ(b.columns, a.columns);
  ASSERT_EQ(b.rows.size(), a.rows.size());
  const int fr = a.ColumnIndex("FR_desired_contact");
  for (size_t i = 0; i < a.rows.size(); ++i) {
    for (size_t c = 0; c < a.columns.size(); ++c) {
      if (static_cast<int>(c) == fr) {
        EXPECT_TRUE(std::isnan(b.rows[i][c]));
      } else {
        // The shortest text of the nearest float reads back as that float.
        EXPECT_EQ(static_cast<float>(b.rows[i][c]), static_cast<float>(a.rows[i][c])) << a.columns[c];
      }
    }
  }
}

// A ".gz" path is written as gzip and read back (the reader tells gzip by its magic bytes, not the name); a truncated
// stream is an error naming the file.
TEST(Trace, GzipRoundTripAndTruncatedStream) {
  const Trace a = MakeTrace(testing::MakeWalkingRecord(0.05, 2.0));
  const std::string dir = testing::TestOutputDir("trace_gz");
  WriteTraceCsv(a, dir + "/trace.csv.gz");
  const std::string bytes = ReadInputFile(dir + "/trace.csv.gz", "the file");
  ASSERT_TRUE(IsGzip(bytes));
  EXPECT_EQ(GzipDecompress(bytes, "t"), TraceToCsv(a));
  EXPECT_LT(bytes.size(), TraceToCsv(a).size() / 2);
  const Trace b = ReadTraceCsv(dir + "/trace.csv.gz");
  EXPECT_EQ(b.columns, a.columns);
  EXPECT_EQ(b.rows.size(), a.rows.size());
  EXPECT_EQ(TraceToCsv(b), TraceToCsv(a));

  WriteFileAtomically(dir + "/cut.csv.gz", bytes.substr(0, bytes.size() / 2));
  try {
    ReadTraceCsv(dir + "/cut.csv.gz");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir + "/cut.csv.gz");
    EXPECT_NE(std::string(e.what()).find("corrupt or truncated gzip data"), std::string::npos) << e.what();
  }
}

TEST(Trace, MalformedCsvNamesTheLine) {
  try {
    TraceFromCsv("time_s,x\n0.0,1\n0.02\n", "t.csv");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "line 3");
  }
  try {
    TraceFromCsv("time_s,x\n0.0,abc\n", "t.csv");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "line 2, column x");
  }
}

}  // namespace
}  // namespace locobench::reports
