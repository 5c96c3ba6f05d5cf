// summary.md and compare's Markdown rendered by a real GFM renderer (cmark-gfm, GitHub's reference implementation;
// Debian's cmark-gfm package) and by report.html's converter: names with the characters that once broke the tables
// (`|`, `\`, CR/LF, backticks, raw HTML) keep every row's cells and render as themselves.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "common/output_file.h"
#include "paired_episodes.h"
#include "reports/compare.h"
#include "reports/compare_markdown.h"
#include "reports/markdown_html.h"
#include "reports/summary_md.h"
#include "sample_results.h"

namespace locobench::reports {
namespace {

std::string Unescape(std::string s) {
  for (const auto& [entity, c] : {std::pair{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}}) {
    for (size_t at = s.find(entity); at != std::string::npos; at = s.find(entity, at + 1)) {
      s.replace(at, std::string(entity).size(), c);
    }
  }
  return s;
}

// The rows of the first table in an HTML document: each row's cell texts (entities decoded; markup inside a cell,
// such as <code>, kept so that a test sees it).
std::vector<std::vector<std::string>> TableRows(const std::string& html) {
  std::vector<std::vector<std::string>> rows;
  const size_t end = html.find("</table>");
  const std::string table = html.substr(0, end);
  const std::regex row_re("<tr>([\\s\\S]*?)</tr>"), cell_re("<t[hd][^>]*>([\\s\\S]*?)</t[hd]>");
  for (auto r = std::sregex_iterator(table.begin(), table.end(), row_re); r != std::sregex_iterator(); ++r) {
    const std::string row = (*r)[1];
    std::vector<std::string> cells;
    for (auto c = std::sregex_iterator(row.begin(), row.end(), cell_re); c != std::sregex_iterator(); ++c) {
      cells.push_back(Unescape((*c)[1]));
    }
    rows.push_back(cells);
  }
  return rows;
}

// cmark-gfm's HTML for the Markdown, or "" when the renderer is not installed.
std::string RenderGfm(const std::string& markdown, const std::string& name) {
  if (std::system("command -v cmark-gfm >/dev/null 2>&1") != 0) return "";
  const std::string dir = testing::TestOutputDir("render-" + name);
  WriteFileAtomically(dir + "/in.md", markdown);
  const std::string cmd = "cmark-gfm -e table '" + dir + "/in.md' > '" + dir + "/out.html'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(dir + "/out.html");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool RendererRequired() {
  const char* required = std::getenv("LOCOBENCH_REQUIRE_TOOLS");
  return required != nullptr && std::string(required) == "1";
}

const std::string kPolicy = "a|b\\c`d<b>e</b>&amp;\\|";  // every character that needs escaping, and an entity
const std::string kTerrain = "x\r\ny";

Results TrickyResults() {
  Results r = testing::MakeSweepResults();
  for (EpisodeRow& e : r.episodes) {
    e.policy = kPolicy;
    e.terrain_type = kTerrain;
  }
  FillAggregatesAndThresholds(&r);
  return r;
}

void ExpectTrickyAggregateRows(const std::vector<std::vector<std::string>>& rows, const std::string& renderer) {
  ASSERT_GE(rows.size(), 4u) << renderer;
  for (const std::vector<std::string>& row : rows) EXPECT_EQ(row.size(), rows[0].size()) << renderer;
  EXPECT_EQ(rows[0][1], "policy");
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][1], kPolicy) << renderer << " row " << i;
    EXPECT_EQ(rows[i][2], "x  y") << renderer << " row " << i;  // CR and LF each a space: the row stays one line
  }
}

TEST(MarkdownRender, SummaryTablesSurviveNamesWithMarkdownAndHtml) {
  const std::string md = SummaryMarkdown(TrickyResults());
  const std::string aggregates = md.substr(md.find("## Aggregates"));
  ExpectTrickyAggregateRows(TableRows(MarkdownToHtml(aggregates)), "report.html's converter");
  const std::string gfm = RenderGfm(aggregates, "summary");
  if (gfm.empty()) {
    if (RendererRequired()) FAIL() << "cmark-gfm is not installed (LOCOBENCH_REQUIRE_TOOLS=1)";
    GTEST_SKIP() << "cmark-gfm not installed: checked with report.html's converter only";
  }
  EXPECT_EQ(gfm.find("<b>"), std::string::npos) << "raw HTML passed through";
  EXPECT_EQ(gfm.find("<code>"), std::string::npos) << "a backtick opened a code span";
  ExpectTrickyAggregateRows(TableRows(gfm), "cmark-gfm");
}

TEST(MarkdownRender, CompareTablesSurviveNamesWithMarkdownAndHtml) {
  std::vector<EpisodeRow> a = testing::MakeCell(10, 0), b = testing::MakeCell(10, 6);
  for (std::vector<EpisodeRow>* side : {&a, &b}) {
    for (EpisodeRow& e : *side) e.policy = kPolicy;
  }
  const Comparison c = CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {});
  const std::string md = ComparisonMarkdown(c, {});
  const std::string success = md.substr(md.find("## Success"));
  const std::string gfm = RenderGfm(success, "compare");
  for (const std::string& html : {MarkdownToHtml(success), gfm}) {
    if (html.empty()) continue;
    const auto rows = TableRows(html);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].size(), rows[0].size());
    EXPECT_EQ(rows[1][1], kPolicy);
  }
  if (gfm.empty() && RendererRequired()) FAIL() << "cmark-gfm is not installed (LOCOBENCH_REQUIRE_TOOLS=1)";
}

}  // namespace
}  // namespace locobench::reports
