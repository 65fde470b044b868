// The report page's stylesheet and scripts, inline so the page needs nothing but itself.
#include "report_html.hpp"

namespace walkmate::bench::report {

const char* page_css() {
  return R"css(
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:0 auto;max-width:1500px;padding:0 18px 40px;color:#222;background:#fff;font-size:14px}
h1{font-size:22px;margin:18px 0 4px}h2{font-size:18px;margin:28px 0 8px;border-bottom:1px solid #ddd;padding-bottom:4px}
h3{font-size:15px;margin:0 0 6px}nav a{margin-right:14px}.note{color:#666}
.totals{display:flex;flex-wrap:wrap;gap:10px;margin:12px 0}.totals div{background:#f3f5f8;border-radius:6px;padding:8px 14px}
.totals b{display:block;font-size:20px}.bad b{color:#c00000}.good b{color:#1a7f37}
table{border-collapse:collapse;margin:6px 0 14px}th,td{padding:3px 8px;border-bottom:1px solid #e6e6e6;text-align:left;white-space:nowrap}
td.n,th.n{text-align:right;font-variant-numeric:tabular-nums}
table.sortable th{cursor:pointer;user-select:none;background:#f3f5f8;position:sticky;top:0}
table.sortable th[aria-sort=ascending]::after{content:" \25B2"}table.sortable th[aria-sort=descending]::after{content:" \25BC"}
tr.failed td{background:#fff1f0}td.no{color:#c00000;font-weight:600}td.yes{color:#1a7f37}
.rates{display:grid;grid-template-columns:repeat(auto-fill,minmax(500px,1fr));gap:8px 28px}.rates table{margin:0}
.bar{display:inline-block;height:9px;background:#1a9850;vertical-align:middle;margin-left:6px}.bar.c{background:#d73027}
.wrap{overflow-x:auto}#runs-controls{margin:6px 0}#runs-controls input[type=search]{width:280px;padding:3px 6px}
section.run{border:1px solid #ddd;border-radius:8px;padding:10px 12px;margin:14px 0}
section.run.failed{border-color:#e8a0a0}.run-body{display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start}
.run-body img{max-width:460px;max-height:420px;border:1px solid #eee}
table.facts th{background:none;font-weight:500;color:#555}
svg.plots text{font-size:11px;font-family:sans-serif;fill:#333}svg.plots text.ay{text-anchor:end}svg.plots text.ax{text-anchor:middle}svg.plots text.axl{text-anchor:end}
svg.plots text.pl{font-weight:600}
)css";
}

const char* head_script() {
  return R"js(
window.reportErrors = [];
window.addEventListener('error', function (e) {
  var t = e.target;
  if (t && t !== window && (t.src || t.href)) window.reportErrors.push('failed to load ' + (t.src || t.href));
  else window.reportErrors.push(String(e.message || 'error'));
}, true);
window.addEventListener('unhandledrejection', function (e) { window.reportErrors.push('unhandled rejection: ' + e.reason); });
)js";
}

const char* body_script() {
  return R"js(
(function () {
  'use strict';
  function cellValue(row, col) {
    var c = row.cells[col];
    if (!c) return '';
    return c.hasAttribute('data-v') ? c.getAttribute('data-v') : c.textContent.trim();
  }
  function isNumeric(table, col) {
    var rows = table.tBodies[0].rows;
    for (var i = 0; i < rows.length; i++) {
      var v = cellValue(rows[i], col);
      if (v !== '' && isNaN(Number(v))) return false;
    }
    return true;
  }
  function compare(a, b, numeric) {
    if (a === '' || b === '') return a === b ? 0 : (a === '' ? 1 : -1);  // missing values last
    if (numeric) return Number(a) - Number(b);
    return a.localeCompare(b, undefined, {numeric: true});
  }
  function sortTable(table, col, descending) {
    var body = table.tBodies[0], numeric = isNumeric(table, col);
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (r1, r2) {
      var a = cellValue(r1, col), b = cellValue(r2, col);
      if (a === '' || b === '') return compare(a, b, numeric);
      var d = compare(a, b, numeric);
      return descending ? -d : d;
    });
    var frag = document.createDocumentFragment();
    rows.forEach(function (r) { frag.appendChild(r); });
    body.appendChild(frag);
    var heads = table.tHead.rows[0].cells;
    for (var i = 0; i < heads.length; i++) heads[i].removeAttribute('aria-sort');
    heads[col].setAttribute('aria-sort', descending ? 'descending' : 'ascending');
  }
  function onHeaderClick(e) {
    var th = e.currentTarget, table = th.closest('table');
    sortTable(table, th.cellIndex, th.getAttribute('aria-sort') === 'ascending');
  }
  var tables = document.querySelectorAll('table.sortable');
  for (var t = 0; t < tables.length; t++) {
    var heads = tables[t].tHead.rows[0].cells;
    for (var h = 0; h < heads.length; h++) heads[h].addEventListener('click', onHeaderClick);
  }

  var runs = document.getElementById('runs');
  var filter = document.getElementById('runs-filter'), failedOnly = document.getElementById('runs-failed');
  var shownText = document.getElementById('runs-shown');
  function visibleRuns() {
    var n = 0, rows = runs.tBodies[0].rows;
    for (var i = 0; i < rows.length; i++) if (rows[i].getClientRects().length > 0) n++;
    return n;
  }
  function applyFilter() {
    var q = filter.value.trim().toLowerCase(), rows = runs.tBodies[0].rows;
    for (var i = 0; i < rows.length; i++) {
      var show = (!q || rows[i].textContent.toLowerCase().indexOf(q) >= 0) &&
                 (!failedOnly.checked || rows[i].classList.contains('failed'));
      rows[i].style.display = show ? '' : 'none';
    }
    shownText.textContent = visibleRuns() + ' of ' + rows.length + ' runs shown';
  }
  filter.addEventListener('input', applyFilter);
  failedOnly.addEventListener('change', applyFilter);

  // Sorts every sortable table by every column both ways and checks that no row is lost and
  // that each column comes out in order; run when the page is opened with #selftest.
  function selfTest() {
    var problems = [];
    for (var t = 0; t < tables.length; t++) {
      var table = tables[t], n = table.tBodies[0].rows.length, heads = table.tHead.rows[0].cells;
      for (var c = 0; c < heads.length; c++) {
        for (var pass = 0; pass < 2; pass++) {
          heads[c].click();
          var rows = table.tBodies[0].rows, numeric = isNumeric(table, c);
          var descending = heads[c].getAttribute('aria-sort') === 'descending';
          if (rows.length !== n) problems.push(table.id + ' column ' + c + ': ' + rows.length + ' rows, expected ' + n);
          for (var i = 1; i < rows.length; i++) {
            var a = cellValue(rows[i - 1], c), b = cellValue(rows[i], c);
            if (a === '' || b === '') continue;
            var d = compare(a, b, numeric);
            if (descending ? d < 0 : d > 0) { problems.push(table.id + ' column ' + c + ' out of order at row ' + i); break; }
          }
        }
      }
    }
    return problems.length ? 'failed: ' + problems.join('; ') : 'ok';
  }

  function check() {
    var box = document.getElementById('report-check');
    if (location.hash === '#selftest') box.setAttribute('data-selftest', selfTest());
    applyFilter();
    box.setAttribute('data-rows-shown', String(visibleRuns()));
    box.setAttribute('data-errors', String(window.reportErrors.length));
    box.textContent = window.reportErrors.join('\n');
  }
  if (document.readyState === 'complete') check(); else window.addEventListener('load', check);
})();
)js";
}

}  // namespace walkmate::bench::report
