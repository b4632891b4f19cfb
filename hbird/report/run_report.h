// report.html of a run directory: one self-contained page a person opens.
// Read from the files `hbird run` wrote (summary.json, scenario.yaml, the
// PNG plots, the MP4 videos), so `hbird report` can rebuild it any time.
// Plots are embedded as data: URIs (the page survives being copied or
// mailed on its own); videos are referenced relatively (they are megabytes).
// No wall time or date goes in: the same run gives the same page, byte for
// byte.
#ifndef HBIRD_REPORT_RUN_REPORT_H_
#define HBIRD_REPORT_RUN_REPORT_H_

#include <nlohmann/json.hpp>
#include <string>

#include "hbird/report/paper_reference.h"

namespace hbird {

// "roll 0.1234, pitch 0.1234, yaw <dash>": the last trial's error 2-norm
// over the first's per channel; a dash whose tooltip says why where the
// first is round-off (base/round_off.h) or either is missing. HTML.
std::string ChannelRatiosHtml(const nlohmann::json& trials);

// The page's HTML. Throws ReportInputError if `directory` is not a run
// directory or its summary.json is malformed.
std::string RunReportHtml(const std::string& directory,
                          const PaperReferenceLookup& paper = {});

// Writes directory/report.html atomically and returns its path. Throws
// ReportInputError, or OutputError if the file cannot be written.
std::string WriteRunReport(const std::string& directory,
                           const PaperReferenceLookup& paper = {});

}  // namespace hbird

#endif  // HBIRD_REPORT_RUN_REPORT_H_
