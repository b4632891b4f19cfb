// MuJoCo's loader reports a bad MJCF in several lines (tinyxml2's error
// name, id and position, then the element, then a blank line). hbird's
// rule is one line naming the file: this makes it.
#ifndef HBIRD_PLANT_MJCF_ERROR_H_
#define HBIRD_PLANT_MJCF_ERROR_H_

#include <string>

namespace hbird {

// "FILE:LINE: cannot load MJCF: WHAT" from mj_loadXML's error text (LINE
// when the text gives one). WHAT is its first line, whitespace collapsed,
// tinyxml2's "Error=... ErrorID=... Line number=N:" boilerplate dropped,
// cut at 200 characters.
std::string OneLineMjcfError(const std::string& file, const std::string& error);

}  // namespace hbird

#endif  // HBIRD_PLANT_MJCF_ERROR_H_
