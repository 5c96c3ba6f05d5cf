// The tables of report.html made to fit the page and to be looked through: a classic script (no modules, so it runs
// from file://) that gives every table of the page's summary and episode list
//   - sorting by a click on a column's header (numbers as numbers, "3/5 = 60 % [23, 88]" by its rate, "–" last);
//   - a filter row: a choice of robot, policy and terrain where the table has those columns, and a text filter;
//   - with more than kCompactColumns columns, a compact default (the columns up to `success` and the two after it)
//     with a button that shows all columns.
// It marks what it did for people's scripts and the browser test: table[data-sortable], th[aria-sort],
// select[data-filter-column], input[data-filter-text], button[data-columns] ("compact" or "all"), and hidden rows
// and columns by style.display = "none".
#pragma once

namespace locobench::reports {

inline constexpr int kCompactColumns = 10;
extern const char kReportTablesStyle[];
extern const char kReportTablesScript[];

}  // namespace locobench::reports
