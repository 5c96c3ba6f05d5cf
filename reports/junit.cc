#include "reports/junit.h"

#include <map>

namespace locobench::reports {
namespace {

struct Counts {
  int tests = 0, failures = 0, skipped = 0;
};

// An underpowered check fails as the gate does, unless allowed; then it is skipped, with its message.
bool Fails(const GateCheck& c, bool allow_underpowered) {
  return c.result == CheckResult::kFail || (c.result == CheckResult::kUnderpowered && !allow_underpowered);
}
bool Skipped(const GateCheck& c, bool allow_underpowered) {
  return c.result == CheckResult::kNotApplicable || (c.result == CheckResult::kUnderpowered && allow_underpowered);
}

Counts Count(const std::vector<const GateCheck*>& checks, bool allow_underpowered) {
  Counts n;
  for (const GateCheck* c : checks) {
    ++n.tests;
    n.failures += Fails(*c, allow_underpowered);
    n.skipped += Skipped(*c, allow_underpowered);
  }
  return n;
}

std::string Attributes(const std::string& name, const Counts& n) {
  return " name=\"" + EscapeXml(name) + "\" tests=\"" + std::to_string(n.tests) + "\" failures=\"" +
         std::to_string(n.failures) + "\" errors=\"0\" skipped=\"" + std::to_string(n.skipped) + "\"";
}

}  // namespace

std::string EscapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      // Kept as references so that attribute values keep them (a parser normalises literal ones to spaces).
      case '\n':
        out += "&#10;";
        break;
      case '\t':
        out += "&#9;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        if (byte < 0x20) {
          out += "\xEF\xBF\xBD";  // U+FFFD: XML 1.0 has no way to write the other control characters
        } else {
          out += ch;
        }
    }
  }
  return out;
}

std::string JunitXml(const std::vector<GateCheck>& checks, bool allow_underpowered) {
  std::vector<std::string> rules;  // in the order the checks have them
  std::map<std::string, std::vector<const GateCheck*>> by_rule;
  std::vector<const GateCheck*> all;
  for (const GateCheck& c : checks) {
    if (!by_rule.count(c.rule)) rules.push_back(c.rule);
    by_rule[c.rule].push_back(&c);
    all.push_back(&c);
  }
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" +
                    Attributes("locobench compare", Count(all, allow_underpowered)) + ">\n";
  for (const std::string& rule : rules) {
    const std::vector<const GateCheck*>& cases = by_rule.at(rule);
    xml += "  <testsuite" + Attributes(rule, Count(cases, allow_underpowered)) + ">\n";
    for (const GateCheck* c : cases) {
      xml += "    <testcase classname=\"locobench.compare." + std::string(ToString(c->kind)) + "\" name=\"" +
             EscapeXml(c->subject) + "\"";
      const std::string message = EscapeXml(c->message);
      if (Fails(*c, allow_underpowered)) {
        xml += ">\n      <failure type=\"" + std::string(ToString(c->kind)) + "\" message=\"" + message + "\">" +
               message + "</failure>\n    </testcase>\n";
      } else if (Skipped(*c, allow_underpowered)) {
        xml += ">\n      <skipped message=\"" + message + "\"/>\n    </testcase>\n";
      } else {
        xml += "/>\n";
      }
    }
    xml += "  </testsuite>\n";
  }
  return xml + "</testsuites>\n";
}

}  // namespace locobench::reports
