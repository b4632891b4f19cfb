// The pieces both report pages (run and sweep) are built from: the page
// frame with its style and the table-sorting script, embedded images,
// relative videos and sortable tables. Callers pass HTML they have escaped;
// these functions escape what they are given as text.
#ifndef HBIRD_REPORT_REPORT_PAGE_H_
#define HBIRD_REPORT_REPORT_PAGE_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hbird {

// <!DOCTYPE html> ... <body>, with `title` (text) as the title.
std::string PageBegin(std::string_view title);
// The sorting script and </body></html>.
std::string PageEnd();

// The PNG at `path` as a <figure> with an embedded data: URI, so the page
// needs no file beside it; empty when the file does not exist.
// `image_attributes` (HTML, escaped by the caller) go on the <img>.
std::string EmbeddedPngFigure(const std::string& path, std::string_view caption,
                              std::string_view image_attributes = "");

// A <video controls> of `file_name`, relative to the page's directory (videos
// are too large to embed).
std::string VideoFigure(const std::string& file_name);

struct TableCell {
  std::string html;                  // escaped content
  std::optional<double> sort_value;  // numeric columns sort by this
  std::string css_class;             // e.g. "bad" for a diverged row's cell
};

// A table the reader sorts by clicking any heading (numbers numerically,
// NaN last; text alphabetically). `headings` are text; `tooltips` (text,
// by column, may be shorter) say what a column holds, on hover.
std::string SortableTable(std::string_view id,
                          const std::vector<std::string>& headings,
                          const std::vector<std::vector<TableCell>>& rows,
                          const std::vector<std::string>& tooltips = {});

TableCell TextCell(std::string_view text);
TableCell NumberCell(double value);  // NaN sorts last, shows empty
TableCell EmptyCell();

}  // namespace hbird

#endif  // HBIRD_REPORT_REPORT_PAGE_H_
