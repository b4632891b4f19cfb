// Text made safe for where a report puts it: HTML element content and
// attribute values, relative URLs, data: URIs and POSIX shell words.
// Everything a user controls (scenario names, descriptions, YAML, paths,
// file names) goes through one of these before it reaches a page.
#ifndef HBIRD_REPORT_HTML_TEXT_H_
#define HBIRD_REPORT_HTML_TEXT_H_

#include <string>
#include <string_view>

#include "hbird/base/shell_quote.h"  // ShellQuote, for the re-run commands

namespace hbird {

// Escapes & < > " ' so the text is inert in element content and in quoted
// attribute values alike.
std::string HtmlEscape(std::string_view text);

// Percent-encodes every byte outside RFC 3986's unreserved set (and '/'),
// so a file name is one relative URL path, never a scheme or a query.
std::string UrlPathEscape(std::string_view path);

// Standard base64 (RFC 4648, with padding).
std::string Base64(std::string_view bytes);

// A number as a table shows it: 4 significant digits; NaN (no value) as an
// empty string, never "nan".
std::string FormatNumber(double value);

}  // namespace hbird

#endif  // HBIRD_REPORT_HTML_TEXT_H_
