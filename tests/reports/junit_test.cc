// The gate's JUnit report (reports/junit.h), validated against the JUnit schema (tests/fixtures/junit.xsd) with
// xmllint (Debian's libxml2-utils), as a CI tool would read it.
#include "reports/junit.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "tests/bench/shell.h"
#include "tests/temp_dir.h"

namespace locobench::reports {
namespace {

using locobench::bench::testing::Shell;

const std::string kSchema = std::string(LOCOBENCH_SOURCE_DIR) + "/tests/fixtures/junit.xsd";

// xmllint's verdict on `xml` against the schema: exit code and what it printed.
locobench::bench::testing::ShellResult Validate(const std::string& xml, const std::string& label) {
  const std::string path = (locobench::testing::UniqueTempDir(label) / "junit.xml").string();
  std::ofstream(path) << xml;
  return Shell("xmllint --noout --schema '" + kSchema + "' '" + path + "'");
}

std::vector<GateCheck> SampleChecks() {
  return {
      {"no_errors", RuleKind::kNoErrors, "go1/builtin:trot/flat@0/forward", CheckResult::kPass, "0 error episodes",
       std::nullopt},
      {"success_drop=0.1", RuleKind::kSuccessDrop, "go1/<odd & \"policy\">/flat@0/fwd's", CheckResult::kFail,
       "success 1 -> 0.4\tdrop > 0.1 & p < 0.05\nline two \x01 bell", 0.3},
      {"success_drop=0.1", RuleKind::kSuccessDrop, "go1/builtin:trot/flat@0/forward", CheckResult::kNotApplicable,
       "no scored pair", std::nullopt},
      {"metric_worse:lin_vel_error_mps=0.05", RuleKind::kMetricWorse, "go1/builtin:trot/flat@0/forward",
       CheckResult::kPass, "fine", 0.01},
  };
}

TEST(Junit, EscapesEverythingXmlCannotCarryLiterally) {
  EXPECT_EQ(EscapeXml("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
  EXPECT_EQ(EscapeXml("tab\tnew\nline"), "tab&#9;new&#10;line");
  EXPECT_EQ(EscapeXml(std::string("nul\x01") + "x"), "nul\xEF\xBF\xBDx");  // U+FFFD for a forbidden control character
  EXPECT_EQ(EscapeXml("δ → µ"), "δ → µ");                                  // UTF-8 passes through
}

TEST(Junit, OneTestcasePerCheckGroupedByRule) {
  const std::string xml = JunitXml(SampleChecks());
  EXPECT_NE(xml.find("<testsuites name=\"locobench compare\" tests=\"4\" failures=\"1\" errors=\"0\" skipped=\"1\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testsuite name=\"success_drop=0.1\" tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"1\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"locobench.compare.success_drop\" name=\"go1/&lt;odd &amp; "
                     "&quot;policy&quot;&gt;/flat@0/fwd&apos;s\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<failure type=\"success_drop\" message=\"success 1 -&gt; 0.4&#9;drop &gt; 0.1 &amp; p &lt; "
                     "0.05&#10;line two \xEF\xBF\xBD bell\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<skipped message=\"no scored pair\"/>"), std::string::npos) << xml;
  // The no_errors suite comes first, as the checks do.
  EXPECT_LT(xml.find("name=\"no_errors\""), xml.find("name=\"success_drop=0.1\""));
}

TEST(Junit, ValidAgainstTheJunitSchema) {
  const auto r = Validate(JunitXml(SampleChecks()), "junit-valid");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("validates"), std::string::npos) << r.output;
  const auto empty = Validate(JunitXml({}), "junit-empty");
  EXPECT_EQ(empty.exit_code, 0) << empty.output;
}

TEST(Junit, TheSchemaRejectsWhatCiToolsWouldNot) {
  // The validation can fail: a testcase without its name, and a raw '&', are refused.
  std::string xml = JunitXml(SampleChecks());
  const std::string nameless = std::regex_replace(xml, std::regex(" name=\"go1/builtin:trot/flat@0/forward\""), "");
  EXPECT_NE(Validate(nameless, "junit-nameless").exit_code, 0);
  const std::string raw = xml.substr(0, xml.find("</testsuites>")) + "&</testsuites>\n";
  EXPECT_NE(Validate(raw, "junit-raw").exit_code, 0);
}

}  // namespace
}  // namespace locobench::reports
