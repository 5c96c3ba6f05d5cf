// summary.md's Markdown as HTML (reports/markdown_html.h).
#include "reports/markdown_html.h"

#include <gtest/gtest.h>

namespace locobench::reports {
namespace {

TEST(MarkdownHtmlTest, HeadingsListsTablesAndParagraphs) {
  const std::string html = MarkdownToHtml(
      "# locobench results\n\n- commit: `abc`, build Release\n- host: h\n\n## Aggregates\n\n### go1\n\n"
      "| robot | a \\| b | n |\n|---|---|---:|\n| go1 | x<y | 5 |\n\nA closing\nparagraph.\n");
  EXPECT_EQ(html,
            "<h1>locobench results</h1>\n"
            "<ul>\n<li>commit: <code>abc</code>, build Release</li>\n<li>host: h</li>\n</ul>\n"
            "<h2>Aggregates</h2>\n"
            "<h3>go1</h3>\n"
            "<table>\n<thead><tr><th>robot</th><th>a | b</th><th class=\"num\">n</th></tr></thead>\n<tbody>\n"
            "<tr><td>go1</td><td>x&lt;y</td><td class=\"num\">5</td></tr>\n</tbody>\n</table>\n"
            "<p>A closing\nparagraph.</p>\n");
}

TEST(MarkdownHtmlTest, OddLinesBecomeParagraphsAndTerminate) {
  EXPECT_EQ(MarkdownToHtml("#### deep\n| lone table line\n"), "<p>#### deep</p>\n<p>| lone table line</p>\n");
  EXPECT_EQ(HtmlEscape("a&b\"'<>"), "a&amp;b&quot;&#39;&lt;&gt;");
}

}  // namespace
}  // namespace locobench::reports
