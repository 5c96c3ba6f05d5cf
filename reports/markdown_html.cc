#include "reports/markdown_html.h"

#include <cctype>
#include <sstream>
#include <vector>

namespace locobench::reports {
namespace {

bool IsAsciiPunctuation(char c) { return c > 0x20 && c < 0x7f && !std::isalnum(static_cast<unsigned char>(c)); }

// Text with `code` spans, backslash escapes of ASCII punctuation and the entities EscapeMarkdownCell writes, as
// CommonMark reads them.
std::string Inline(std::string_view text) {
  std::string out;
  bool in_code = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (!in_code && c == '\\' && i + 1 < text.size() && IsAsciiPunctuation(text[i + 1])) {
      out += HtmlEscape(text.substr(++i, 1));
    } else if (c == '`') {
      out += in_code ? "</code>" : "<code>";
      in_code = !in_code;
    } else if (!in_code && c == '&') {
      bool entity = false;
      for (std::string_view e : {"&lt;", "&gt;", "&amp;", "&quot;"}) {
        if (text.substr(i, e.size()) == e) {
          out += e;
          i += e.size() - 1;
          entity = true;
          break;
        }
      }
      if (!entity) out += "&amp;";
    } else {
      out += HtmlEscape(std::string_view(&c, 1));
    }
  }
  if (in_code) out += "</code>";
  return out;
}

// "| a | b \| c |" → {"a", "b | c"}.
std::vector<std::string> Cells(std::string_view line) {
  std::vector<std::string> cells;
  std::string cell;
  for (size_t i = 1; i < line.size(); ++i) {  // past the leading '|'
    if (line[i] == '\\' && i + 1 < line.size()) {
      // GFM: an escaped pipe is part of the cell (its backslash dropped); any other escape is kept for Inline and
      // protects the character after it from being read as a delimiter.
      if (line[i + 1] != '|') cell += '\\';
      cell += line[++i];
    } else if (line[i] == '|') {
      const size_t first = cell.find_first_not_of(' ');
      const size_t last = cell.find_last_not_of(' ');
      cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

bool IsTableLine(std::string_view line) { return !line.empty() && line.front() == '|'; }

}  // namespace

std::string HtmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    // clang-format off
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
    // clang-format on
  }
  return out;
}

std::string MarkdownToHtml(std::string_view markdown) {
  std::vector<std::string> lines;
  std::istringstream in{std::string(markdown)};
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string html;
  for (size_t i = 0; i < lines.size();) {
    const std::string& line = lines[i];
    if (line.empty()) {
      ++i;
    } else if (line.rfind("### ", 0) == 0) {
      html += "<h3>" + Inline(line.substr(4)) + "</h3>\n";
      ++i;
    } else if (line.rfind("## ", 0) == 0) {
      html += "<h2>" + Inline(line.substr(3)) + "</h2>\n";
      ++i;
    } else if (line.rfind("# ", 0) == 0) {
      html += "<h1>" + Inline(line.substr(2)) + "</h1>\n";
      ++i;
    } else if (line.rfind("- ", 0) == 0) {
      html += "<ul>\n";
      for (; i < lines.size() && lines[i].rfind("- ", 0) == 0; ++i) {
        html += "<li>" + Inline(lines[i].substr(2)) + "</li>\n";
      }
      html += "</ul>\n";
    } else if (IsTableLine(line) && i + 1 < lines.size() && IsTableLine(lines[i + 1])) {
      const std::vector<std::string> header = Cells(line);
      std::vector<bool> right;
      for (const std::string& rule : Cells(lines[i + 1])) right.push_back(!rule.empty() && rule.back() == ':');
      const auto cell = [&right](const char* tag, size_t c, const std::string& text) {
        const bool r = c < right.size() && right[c];
        return std::string("<") + tag + (r ? " class=\"num\"" : "") + ">" + Inline(text) + "</" + tag + ">";
      };
      html += "<table>\n<thead><tr>";
      for (size_t c = 0; c < header.size(); ++c) html += cell("th", c, header[c]);
      html += "</tr></thead>\n<tbody>\n";
      for (i += 2; i < lines.size() && IsTableLine(lines[i]); ++i) {
        const std::vector<std::string> row = Cells(lines[i]);
        html += "<tr>";
        for (size_t c = 0; c < row.size(); ++c) html += cell("td", c, row[c]);
        html += "</tr>\n";
      }
      html += "</tbody>\n</table>\n";
    } else {
      // A paragraph runs to the next blank line or block; its first line is taken whatever it starts with.
      html += "<p>" + Inline(lines[i++]);
      for (; i < lines.size() && !lines[i].empty() && !IsTableLine(lines[i]) && lines[i].front() != '#' &&
             lines[i].rfind("- ", 0) != 0;
           ++i) {
        html += '\n';  // appended piecewise: "\n" + a temporary trips a false GCC 12 -Wrestrict warning
        html += Inline(lines[i]);
      }
      html += "</p>\n";
    }
  }
  return html;
}

}  // namespace locobench::reports
