// The gate's checks as a JUnit XML report (`locobench compare --junit FILE`) for CI tools (Jenkins, GitLab, GitHub
// actions that read the Ant/Jenkins JUnit format; tests/fixtures/junit.xsd is the schema it is checked against):
//
//   <testsuites name="locobench compare" tests= failures= errors="0" skipped=>
//     <testsuite name=RULE tests= failures= errors="0" skipped=>        one per rule, "no_errors" first
//       <testcase classname="locobench.compare.KIND" name=CELL>       one per check
//         <failure type=KIND message=MEASURED>MEASURED</failure>     a failed check
//         <skipped message=WHY/>                                      an n/a check
//
// Text is escaped for XML (& < > " ' as entities; characters XML 1.0 forbids, such as other control characters,
// become U+FFFD), so names and messages from results.json cannot break the file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "reports/gate_rules.h"

namespace locobench::reports {

std::string JunitXml(const std::vector<GateCheck>& checks, bool allow_underpowered = false);

// Exposed for tests.
std::string EscapeXml(std::string_view text);

}  // namespace locobench::reports
