#include "hbird/report/replay_section.h"

#include <fmt/format.h>

#include <cctype>
#include <stdexcept>
#include <string_view>

#include "hbird/report/html_text.h"
#include "hbird/report/replay_assets.inc"
#include "hbird/report/replay_data.h"

namespace hbird {
namespace {

template <std::size_t N>
std::string JoinedPieces(const std::string_view (&pieces)[N]) {
  std::string text;
  for (std::string_view piece : pieces) text += piece;
  return text;
}

// The player's frame: canvas, controls (filled by replay_app.js; the trial
// names go in as text), legend, and the state element for tests.
constexpr const char* kReplayFrame = R"(<div id="replay-root" class="replay">
<canvas id="replay-canvas" width="960" height="540" tabindex="0" title="drag: orbit, wheel: zoom"></canvas>
<div class="replay-controls">
<button type="button" id="replay-play">Play</button>
<input type="range" id="replay-time" min="0" max="1000" step="1" value="0" aria-label="time">
<span id="replay-clock">t = 0 s</span>
<label>speed <select id="replay-speed"><option value="0.1">0.1x</option><option value="0.25">0.25x</option><option value="0.5">0.5x</option><option value="1" selected>1x</option><option value="2">2x</option><option value="4">4x</option></select></label>
<label>trial <select id="replay-trial"></select></label>
<label>ghost <select id="replay-ghost"></select></label>
<label><input type="checkbox" id="replay-reference" checked> reference attitude</label>
<label><input type="checkbox" id="replay-gust" checked> disturbance force</label>
</div>
<p class="replay-legend"><span class="swatch" style="background:#4a5a6a"></span> the chosen trial (the model's colours) &nbsp;
<span class="swatch" style="background:#303030;opacity:.45"></span> ghost: the second trial (grey) &nbsp;
<span class="swatch" style="background:#ff26d9;opacity:.45"></span> reference attitude r(t) (magenta) &nbsp;
<span class="swatch" style="background:#ff7f0e"></span> disturbance force (arrow, length to scale of the trial's largest)</p>
<pre id="replay-state" hidden></pre>
</div>
)";

constexpr const char* kReplayStyle = R"(<style>
.replay canvas{width:100%;max-width:960px;aspect-ratio:16/9;border:1px solid #ccc;background:#e8ecf0;display:block;cursor:grab}
.replay-controls{display:flex;flex-wrap:wrap;gap:.4em 1em;align-items:center;margin:.4em 0;max-width:960px}
.replay-controls input[type=range]{flex:1 1 20em}
.replay-legend{font-size:.85em;color:#444;max-width:960px}
.swatch{display:inline-block;width:1em;height:1em;vertical-align:middle;border:1px solid #888}
.time-cursor{position:absolute;top:0;bottom:0;width:2px;background:#e51e10;pointer-events:none}
figure.time-plot{position:relative}
</style>
)";

}  // namespace

bool ReplayAvailable() { return !JoinedPieces(kThreeJs).empty(); }

std::string ThreeJsAsConstant() {
  std::string code = JoinedPieces(kThreeJs);
  // Inline in the page: nothing in it may close the <script> element.
  std::string lower = code;
  for (char& c : lower)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("</script") != std::string::npos) {
    throw std::runtime_error("three.js holds </script>: cannot be inlined");
  }
  // The module ends with one `export{local as Name,...};`.
  const std::size_t at = code.rfind("export{");
  if (at == std::string::npos) {
    throw std::runtime_error("three.js: no export list at its end");
  }
  const std::size_t end = code.find('}', at);
  const std::string list = code.substr(at + 7, end - at - 7);
  std::string object = "const THREE={";
  std::size_t from = 0;
  while (from < list.size()) {
    std::size_t comma = list.find(',', from);
    if (comma == std::string::npos) comma = list.size();
    const std::string item = list.substr(from, comma - from);
    const std::size_t as = item.find(" as ");
    object += as == std::string::npos
                  ? item + ":" + item
                  : item.substr(as + 4) + ":" + item.substr(0, as);
    object += ",";
    from = comma + 1;
  }
  object += "};\n";
  return code.substr(0, at) + "\n" + object;
}

std::string ReplaySection(const ReplayData& data) {
  std::string html = "<h2 id=\"replay\">3D replay</h2>\n";
  if (!ReplayAvailable()) {
    return html +
           "<p id=\"replay-missing\">This hbird was built without three.js, "
           "so the page has no 3D replay (run scripts/setup.sh, configure "
           "and build again, then <code>hbird report DIR</code>).</p>\n";
  }
  if (!data.problem.empty()) {
    return html + "<p id=\"replay-missing\">No 3D replay: " +
           HtmlEscape(data.problem) + ".</p>\n";
  }
  html +=
      "<p>The stand as the run recorded it, drawn from the run's own model "
      "(<code>model_geometry.json</code>) and states (<code>trial_NNN.csv"
      "</code>, at the ILC sample rate, interpolated). Drag to orbit, wheel "
      "to zoom; the red line on the time plots below follows the replay "
      "(click a plot to jump).</p>\n";
  for (const std::string& note : data.notes) {
    html += "<p class=\"note\">" + HtmlEscape(note) + "</p>\n";
  }
  html += kReplayStyle;
  html += kReplayFrame;
  html += "<script type=\"application/json\" id=\"replay-data\">" +
          ScriptSafeJson(data.json) + "</script>\n";
  html +=
      "<script type=\"module\">\n/*! three.js r159 (npm three@0.159.0), "
      "inlined under its licence:\n" +
      JoinedPieces(kThreeLicence) + "*/\n" + ThreeJsAsConstant() +
      JoinedPieces(kReplayAppJs) + "\n</script>\n";
  return html;
}

}  // namespace hbird
