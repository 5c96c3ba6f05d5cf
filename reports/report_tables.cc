#include "reports/report_tables.h"

namespace locobench::reports {

const char kReportTablesStyle[] = R"css(
.table-tools { display: flex; flex-wrap: wrap; gap: 8px; align-items: center; margin: 8px 0 0; font-size: 13px; }
.table-tools select, .table-tools input, .table-tools button { font-size: 13px; }
.table-box { max-width: 100%; overflow-x: auto; }
th[data-sort-index] { cursor: pointer; white-space: normal; overflow-wrap: anywhere; min-width: 3em; }
th[aria-sort=ascending]::after { content: " \25B2"; }
th[aria-sort=descending]::after { content: " \25BC"; }
)css";

// kCompactColumns is passed in by the page (html_report.cc), so the number lives in one place.
const char kReportTablesScript[] = R"js(
(function () {
  'use strict';
  const compactLimit = +document.body.dataset.compactColumns || 10;
  const filterColumns = ['robot', 'policy', 'terrain'];
  // "3/5 = 60 % [23, 88]" sorts by its rate, "0.5 (step_height_m 0.14)" by its number, "–" and text after numbers.
  function sortKey(text) {
    const rate = /= (-?[\d.]+) %/.exec(text);
    if (rate) return { number: +rate[1] };
    const number = /^-?\d*\.?\d+(e[-+]?\d+)?/i.exec(text.trim());
    if (number) return { number: +number[0] };
    return { text: text.trim() === '–' ? '\uffff' : text.trim().toLowerCase() };
  }
  function compare(a, b) {
    if ('number' in a && 'number' in b) return a.number - b.number;
    if ('number' in a) return -1;
    if ('number' in b) return 1;
    return a.text < b.text ? -1 : a.text > b.text ? 1 : 0;
  }
  function setup(table) {
    const head = table.tHead && table.tHead.rows[0];
    const body = table.tBodies[0];
    if (!head || !body) return;
    table.dataset.sortable = '1';
    const headers = Array.from(head.cells).map(function (th) { return th.textContent.trim(); });
    const box = document.createElement('div');
    box.className = 'table-box';
    const tools = document.createElement('div');
    tools.className = 'table-tools';
    table.parentNode.insertBefore(tools, table);
    table.parentNode.insertBefore(box, table);
    box.appendChild(table);

    const rows = Array.from(body.rows);
    const choices = [];
    filterColumns.forEach(function (name) {
      const column = headers.indexOf(name);
      if (column < 0) return;
      const values = Array.from(new Set(rows.map(function (r) { return r.cells[column].textContent.trim(); }))).sort();
      if (values.length < 2) return;
      const select = document.createElement('select');
      select.dataset.filterColumn = name;
      select.setAttribute('aria-label', 'only this ' + name);
      select.add(new Option('every ' + name, ''));
      values.forEach(function (v) { select.add(new Option(v, v)); });
      tools.appendChild(select);
      choices.push({ column: column, select: select });
    });
    const text = document.createElement('input');
    text.type = 'search';
    text.placeholder = 'filter rows';
    text.dataset.filterText = '1';
    text.setAttribute('aria-label', 'filter rows by text');
    tools.appendChild(text);
    const count = document.createElement('span');
    tools.appendChild(count);
    function filter() {
      const needle = text.value.trim().toLowerCase();
      let shown = 0;
      rows.forEach(function (r) {
        const keep = choices.every(function (c) {
          return !c.select.value || r.cells[c.column].textContent.trim() === c.select.value;
        }) && (!needle || r.textContent.toLowerCase().indexOf(needle) >= 0);
        r.style.display = keep ? '' : 'none';
        shown += keep;
      });
      count.textContent = shown + ' of ' + rows.length + ' rows';
    }
    choices.forEach(function (c) { c.select.addEventListener('change', filter); });
    text.addEventListener('input', filter);
    filter();

    Array.from(head.cells).forEach(function (th, column) {
      th.dataset.sortIndex = String(column);
      th.title = 'sort by ' + headers[column];
      th.addEventListener('click', function () {
        const ascending = th.getAttribute('aria-sort') !== 'ascending';
        Array.from(head.cells).forEach(function (other) { other.removeAttribute('aria-sort'); });
        th.setAttribute('aria-sort', ascending ? 'ascending' : 'descending');
        const keyed = rows.map(function (r, i) { return { row: r, key: sortKey(r.cells[column].textContent), i: i }; });
        keyed.sort(function (a, b) { return (ascending ? 1 : -1) * compare(a.key, b.key) || a.i - b.i; });
        keyed.forEach(function (k) { body.appendChild(k.row); });
      });
    });

    if (headers.length > compactLimit) {
      const success = headers.indexOf('success');
      const last = success >= 0 ? success + 2 : compactLimit - 1;
      const button = document.createElement('button');
      button.type = 'button';
      function columns(all) {
        button.dataset.columns = all ? 'all' : 'compact';
        button.textContent = all ? 'fewer columns' : 'all ' + headers.length + ' columns';
        Array.from(table.rows).forEach(function (r) {
          Array.from(r.cells).forEach(function (cell, c) { cell.style.display = all || c <= last ? '' : 'none'; });
        });
      }
      button.addEventListener('click', function () { columns(button.dataset.columns !== 'all'); });
      tools.appendChild(button);
      columns(false);
    }
  }
  document.querySelectorAll('#summary table, table.episode-list').forEach(setup);
})();
)js";

}  // namespace locobench::reports
