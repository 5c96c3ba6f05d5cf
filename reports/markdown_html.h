// The Markdown that summary.md is written in, as HTML, so that report.html shows the same tables as summary.md from
// the one function that writes them (SummaryMarkdown). Covers what that function emits: `#`/`##`/`###` headings, `- `
// lists, pipe tables (with `---:` right alignment and `\|` in cells), paragraphs and `code` spans.
#pragma once

#include <string>
#include <string_view>

namespace locobench::reports {

// &, <, >, " and ' as entities.
std::string HtmlEscape(std::string_view text);

std::string MarkdownToHtml(std::string_view markdown);

}  // namespace locobench::reports
