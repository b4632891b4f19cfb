#include "hbird/report/report_page.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "hbird/report/html_text.h"

namespace hbird {
namespace {

constexpr const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:1.5em auto;max-width:80em;padding:0 1em;color:#222}
h1{margin-bottom:.2em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
.description{font-size:1.1em;color:#444}
table{border-collapse:collapse;font-size:.9em}
th,td{border:1px solid #ccc;padding:.2em .5em;text-align:right}
th{background:#eee;cursor:pointer;user-select:none}
th.sorted-asc::after{content:" \25B2"}th.sorted-desc::after{content:" \25BC"}
td.text{text-align:left}td.bad{background:#fdd}td.warn{background:#ffe8c0}
td.paper{background:#eef4ff}
.wide{overflow-x:auto;max-width:100%}
td.cmd{min-width:26em;max-width:40em;white-space:normal;overflow-wrap:anywhere;font-size:.85em}
abbr.no-ratio{text-decoration:underline dotted;cursor:help}
figcaption{max-width:60em}
dl{display:grid;grid-template-columns:max-content auto;gap:.2em 1em}dt{font-weight:bold}dd{margin:0}
figure{display:inline-block;margin:.5em}img,video{max-width:100%;border:1px solid #ddd}
pre{background:#f6f6f6;padding:.8em;overflow:auto;font-size:.85em}
.warnings li{color:#8a4b00}.status-bad{color:#b00;font-weight:bold}
code{background:#f3f3f3;padding:0 .2em}
</style>)";

// Clicking a heading sorts its table's rows by that column: by data-v when
// the cell has one (numbers; NaN last either way), else by the text.
constexpr const char* kSortScript = R"(<script>
document.querySelectorAll('table.sortable').forEach(function (table) {
  var headings = table.tHead.rows[0].cells;
  Array.prototype.forEach.call(headings, function (th, column) {
    th.addEventListener('click', function () {
      var ascending = !th.classList.contains('sorted-asc');
      Array.prototype.forEach.call(headings, function (h) {
        h.classList.remove('sorted-asc', 'sorted-desc');
      });
      th.classList.add(ascending ? 'sorted-asc' : 'sorted-desc');
      var body = table.tBodies[0];
      var rows = Array.prototype.slice.call(body.rows);
      function key(row) {
        var cell = row.cells[column];
        if (cell.hasAttribute('data-v')) return parseFloat(cell.getAttribute('data-v'));
        return cell.textContent;
      }
      rows.sort(function (a, b) {
        var x = key(a), y = key(b);
        if (typeof x === 'number' || typeof y === 'number') {
          var xn = typeof x === 'number' && !isNaN(x), yn = typeof y === 'number' && !isNaN(y);
          if (!xn || !yn) return xn === yn ? 0 : (xn ? -1 : 1);
          return ascending ? x - y : y - x;
        }
        return ascending ? String(x).localeCompare(String(y)) : String(y).localeCompare(String(x));
      });
      rows.forEach(function (row) { body.appendChild(row); });
    });
  });
});
</script>)";

std::string ReadBinary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

std::string PageBegin(std::string_view title) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta "
      "charset=\"utf-8\">\n<meta name=\"viewport\" "
      "content=\"width=device-width, initial-scale=1\">\n<title>{}</title>\n{}"
      "\n</head>\n<body>\n",
      HtmlEscape(title), kStyle);
}

std::string PageEnd() {
  return fmt::format("{}\n</body>\n</html>\n", kSortScript);
}

std::string EmbeddedPngFigure(const std::string& path, std::string_view caption,
                              std::string_view image_attributes) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return "";
  const std::string name = std::filesystem::path(path).filename().string();
  return fmt::format(
      "<figure><img src=\"data:image/png;base64,{}\" alt=\"{}\" "
      "title=\"{}\"{}{}><figcaption>{} (<code>{}</code>)</figcaption>"
      "</figure>\n",
      Base64(ReadBinary(path)), HtmlEscape(caption), HtmlEscape(name),
      image_attributes.empty() ? "" : " ", image_attributes,
      HtmlEscape(caption), HtmlEscape(name));
}

std::string VideoFigure(const std::string& file_name) {
  return fmt::format(
      "<figure><video controls preload=\"metadata\" src=\"{}\"></video>"
      "<figcaption><code>{}</code></figcaption></figure>\n",
      HtmlEscape(UrlPathEscape(file_name)), HtmlEscape(file_name));
}

std::string SortableTable(std::string_view id,
                          const std::vector<std::string>& headings,
                          const std::vector<std::vector<TableCell>>& rows,
                          const std::vector<std::string>& tooltips) {
  std::string html = fmt::format(
      "<table class=\"sortable\" id=\"{}\">\n<thead><tr>", HtmlEscape(id));
  for (std::size_t i = 0; i < headings.size(); ++i) {
    const std::string tip = i < tooltips.size() && !tooltips[i].empty()
                                ? tooltips[i] + " (click to sort)"
                                : "click to sort";
    html += "<th title=\"" + HtmlEscape(tip) + "\">" + HtmlEscape(headings[i]) +
            "</th>";
  }
  html += "</tr></thead>\n<tbody>\n";
  for (const std::vector<TableCell>& row : rows) {
    html += "<tr>";
    for (const TableCell& cell : row) {
      html += "<td";
      if (!cell.css_class.empty()) html += " class=\"" + cell.css_class + "\"";
      if (cell.sort_value) {
        // Shortest exact form: sorting uses the value, not the rounding.
        const double v = *cell.sort_value;
        html += std::isnan(v) ? std::string(" data-v=\"NaN\"")
                : std::isinf(v)
                    ? fmt::format(" data-v=\"{}Infinity\"", v < 0 ? "-" : "")
                    : fmt::format(" data-v=\"{}\"", v);
      }
      html += ">" + cell.html + "</td>";
    }
    html += "</tr>\n";
  }
  return html + "</tbody>\n</table>\n";
}

TableCell TextCell(std::string_view text) {
  return {HtmlEscape(text), std::nullopt, "text"};
}

TableCell NumberCell(double value) {
  return {HtmlEscape(FormatNumber(value)), value, ""};
}

TableCell EmptyCell() { return {"", std::nullopt, ""}; }

}  // namespace hbird
