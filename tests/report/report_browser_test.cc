// report.html in a real browser (headless Chromium from Debian, no network):
// a real run with a rendered video and a real sweep, each page loaded from
// disk. A probe copy of the page (report_probe.html, beside it so relative
// paths hold) records into the DOM what loaded: every image's naturalWidth,
// every video's duration, script and resource errors, the elements user text
// could have injected, and what clicking a heading does to the row order;
// --dump-dom reads it back. The same launch takes a screenshot, in which the
// first plot's rectangle must hold about the ink of its PNG file. ctest
// label: browser.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>
#include <stdlib.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/file_text.h"
#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr int kWindowWidthPx = 1200;
constexpr int kWindowHeightPx = 4000;  // the whole page in one screenshot
// A scenario name may not hold '/' (it names a directory), so its script
// element is left open: unescaped, it would swallow the page.
constexpr const char* kHostileName =
    "<script>window.injected=1 \"quoted\" & 'co'";
constexpr const char* kHostileDescription =
    "<script>window.injected=2</script><img src=x "
    "onerror=\"window.injected=3\"><b>bold</b> & \"more\"";

// First in <head>: collect script errors and failed loads (capture phase,
// since a failed <img> or <video> does not bubble its error).
constexpr const char* kProbeHead = R"(<script>
window.probeErrors = [];
window.addEventListener('error', function (e) {
  var target = e.target && e.target !== window ? (e.target.tagName + ' ' + (e.target.currentSrc || e.target.src || '')) : '';
  window.probeErrors.push(String(e.message || 'load error') + ' ' + target);
}, true);
</script>)";

// Last in <body>: once every video has its metadata (or failed), write the
// findings as JSON into <pre id="probe">.
constexpr const char* kProbeTail = R"(<script>
window.addEventListener('load', function () {
  var videos = Array.prototype.slice.call(document.querySelectorAll('video'));
  var waits = videos.map(function (v) {
    return new Promise(function (resolve) {
      if (v.readyState >= 1 || v.error) return resolve();
      v.addEventListener('loadedmetadata', resolve);
      v.addEventListener('error', resolve);
      setTimeout(resolve, 8000);
    });
  });
  Promise.all(waits).then(function () {
    var table = document.querySelector('table.sortable');
    function firstRow() { return table.tBodies[0].rows[0].cells[0].textContent; }
    var before = firstRow();
    var heading = table.tHead.rows[0].cells[Number(document.body.dataset.sortColumn || 1)];
    heading.click();
    var ascending = firstRow();
    heading.click();
    var descending = firstRow();
    var plot = document.querySelector('figure img');  // inside its border
    var rect = plot ? plot.getBoundingClientRect() : null;
    var probe = {
      images: Array.prototype.map.call(document.images, function (i) {
        return {complete: i.complete, naturalWidth: i.naturalWidth};
      }),
      videos: videos.map(function (v) {
        return {duration: v.duration, error: v.error ? v.error.code : 0,
                width: v.videoWidth};
      }),
      errors: window.probeErrors,
      injected: window.injected || 0,
      scripts: document.scripts.length,
      bold: document.querySelectorAll('b').length,
      xImages: document.querySelectorAll('img[src="x"]').length,
      title: document.title,
      heading: document.querySelector('h1').textContent,
      description: (document.querySelector('.description') || {}).textContent || '',
      firstRow: [before, ascending, descending],
      plotRect: rect ? {x: rect.left + plot.clientLeft + window.scrollX,
                        y: rect.top + plot.clientTop + window.scrollY,
                        width: plot.clientWidth, height: plot.clientHeight} : null
    };
    var pre = document.createElement('pre');
    pre.id = 'probe';
    pre.textContent = JSON.stringify(probe);
    document.body.appendChild(pre);
  });
});
</script>)";

// Chromium from Debian (scripts/setup.sh installs it).
std::string Chromium() {
  for (const char* candidate :
       {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(candidate)) return candidate;
  }
  return "";
}

class ReportBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = temp_.path(); }

  static std::string Scenario(const std::string& file) {
    return std::string(HBIRD_SOURCE_DIR) + "/scenarios/" + file;
  }

  // Short: 3 trials of 2 s, a 10-frame video at 96 x 64, a hostile name.
  fs::path WriteRun() const {
    const fs::path dir = root_ / "run";
    const testing::ProcessResult run = testing::RunProcess(
        {HBIRD_TEST_BINARY,
         "run",
         Scenario("paper_gilc.yaml"),
         "--out",
         dir.string(),
         "-q",
         "--render",
         "--set",
         "trials=3",
         "--set",
         "timing.trial_length_s=2",
         "--set",
         std::string("name=") + Json(kHostileName).dump(),
         "--set",
         std::string("description=") + Json(kHostileDescription).dump(),
         "--set",
         "render.width_px=96",
         "--set",
         "render.height_px=64",
         "--set",
         "render.fps=5",
         "--set",
         "render.shadows=false",
         "--set",
         "render.reflections=false"});
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return dir;
  }

  // Three inertia scales, 3 trials of 2 s.
  fs::path WriteSweep() const {
    const fs::path dir = root_ / "sweep";
    const testing::ProcessResult sweep = testing::RunProcess(
        {HBIRD_TEST_BINARY, "sweep", Scenario("mismatch_inertia.yaml"), "--out",
         dir.string(), "-q", "-j", "2", "--set", "trials=3", "--set",
         "timing.trial_length_s=2", "--set",
         "sweep.grid={perturbation.inertia_scale: {linspace: [0.5, 2, 3], "
         "format: \"[{}, {}, 1]\"}}"});
    EXPECT_EQ(sweep.exit_code, 0) << sweep.output;
    return dir;
  }

  // Loads the probe copy of directory/report.html; returns the probe's JSON
  // and appends Chromium's log to `log`.
  Json Probe(const fs::path& directory, int sort_column, std::string* log,
             const char* tail = kProbeTail) const {
    std::string html = testing::FileText(directory / "report.html");
    EXPECT_FALSE(html.empty()) << directory;
    const std::size_t head = html.find("<head>");
    const std::size_t body = html.find("<body>");
    const std::size_t end = html.rfind("</body>");
    if (head == std::string::npos || body == std::string::npos ||
        end == std::string::npos) {
      return Json();
    }
    html.insert(end, tail);
    html.replace(
        body, 6,
        "<body data-sort-column=\"" + std::to_string(sort_column) + "\">");
    html.insert(head + 6, kProbeHead);
    const fs::path probe = directory / "report_probe.html";
    std::ofstream(probe, std::ios::binary) << html;
    // One launch: the DOM once the probe is done, and a screenshot.
    const testing::ProcessResult result = testing::RunProcess(ChromiumArguments(
        probe, {"--virtual-time-budget=15000", "--dump-dom",
                "--screenshot=" + (directory / "screenshot.png").string()}));
    EXPECT_EQ(result.exit_code, 0) << result.output;
    *log = result.output;
    const std::string open = "<pre id=\"probe\">";
    const std::size_t start = result.output.find(open);
    const std::size_t stop = result.output.find("</pre>", start);
    if (start == std::string::npos || stop == std::string::npos) {
      ADD_FAILURE() << "no probe output:\n" << result.output;
      return Json();
    }
    std::string text =
        result.output.substr(start + open.size(), stop - start - open.size());
    // The DOM serialiser escapes these three in text.
    for (const auto& [entity, character] :
         std::vector<std::pair<std::string, std::string>>{
             {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}}) {
      for (std::size_t at = 0;
           (at = text.find(entity, at)) != std::string::npos;
           at += character.size()) {
        text.replace(at, entity.size(), character);
      }
    }
    return Json::parse(text, nullptr, false);
  }

  std::vector<std::string> ChromiumArguments(
      const fs::path& page, const std::vector<std::string>& extra) const {
    std::vector<std::string> arguments = {
        Chromium(), "--headless=new",
        // WebGL (the replay) in software: SwiftShader through ANGLE.
        "--use-gl=angle", "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader", "--no-sandbox", "--no-first-run",
        "--disable-background-networking", "--disable-component-update",
        "--disable-sync",
        "--host-resolver-rules=MAP * ~NOTFOUND",  // no network, whatever asks
        "--hide-scrollbars", "--autoplay-policy=no-user-gesture-required",
        "--enable-logging=stderr", "--v=0",
        "--user-data-dir=" + (root_ / "profile").string(),
        "--window-size=" + std::to_string(kWindowWidthPx) + "," +
            std::to_string(kWindowHeightPx)};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    arguments.push_back("file://" + fs::absolute(page).string());
    return arguments;
  }

  // Console messages the page itself logged (Chromium logs them as CONSOLE).
  // The GL driver's performance notes about reading pixels back are the
  // probe's doing (it reads the canvas), not the page's: left out.
  static std::vector<std::string> ConsoleLines(const std::string& log) {
    std::vector<std::string> lines;
    std::size_t at = 0;
    while (at < log.size()) {
      const std::size_t end = std::min(log.find('\n', at), log.size());
      const std::string line = log.substr(at, end - at);
      const bool probe_readback =
          line.find("GL Driver Message (OpenGL, Performance") !=
              std::string::npos &&
          line.find("GPU stall due to ReadPixels") != std::string::npos;
      if (line.find(":CONSOLE") != std::string::npos && !probe_readback) {
        lines.push_back(line);
      }
      at = end + 1;
    }
    return lines;
  }

  // An RGB image decoded with libpng.
  struct Rgb {
    int width = 0, height = 0;
    std::vector<png_byte> pixels;
  };
  static Rgb ReadPng(const fs::path& path) {
    Rgb rgb;
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) {
      ADD_FAILURE() << "cannot read " << path << ": " << image.message;
      return rgb;
    }
    image.format = PNG_FORMAT_RGB;
    rgb.pixels.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, rgb.pixels.data(), 0,
                               nullptr)) {
      ADD_FAILURE() << "cannot decode " << path << ": " << image.message;
      return Rgb();
    }
    rgb.width = static_cast<int>(image.width);
    rgb.height = static_cast<int>(image.height);
    return rgb;
  }

  // Fraction of the pixels in [x0, x1) x [y0, y1) that are not near-white.
  static double Ink(const Rgb& rgb, int x0, int y0, int x1, int y1) {
    long ink = 0, total = 0;
    for (int y = std::max(0, y0); y < std::min(y1, rgb.height); ++y) {
      for (int x = std::max(0, x0); x < std::min(x1, rgb.width); ++x) {
        const png_byte* p =
            &rgb.pixels[(static_cast<std::size_t>(y) * rgb.width + x) * 3];
        ++total;
        if (p[0] < 200 || p[1] < 200 || p[2] < 200) ++ink;
      }
    }
    return total == 0 ? 0.0 : static_cast<double>(ink) / total;
  }

  // The plot as the screenshot shows it has about the ink of the PNG file
  // itself (drawn 1:1, the page is wider than the plot); a blank or broken
  // image has none.
  static void ExpectPlotOnScreen(const fs::path& directory, const Json& rect,
                                 const fs::path& plot_file) {
    ASSERT_TRUE(rect.is_object());
    const Rgb shot = ReadPng(directory / "screenshot.png");
    EXPECT_EQ(shot.width, kWindowWidthPx);
    const Rgb plot = ReadPng(plot_file);
    EXPECT_NEAR(rect["width"].get<double>(), plot.width, 1.0);
    const int x0 = static_cast<int>(std::lround(rect["x"].get<double>()));
    const int y0 = static_cast<int>(std::lround(rect["y"].get<double>()));
    const double on_screen =
        Ink(shot, x0, y0, x0 + plot.width, y0 + plot.height);
    const double in_file = Ink(plot, 0, 0, plot.width, plot.height);
    EXPECT_GT(in_file, 0.005);
    EXPECT_GT(on_screen, 0.8 * in_file);
    EXPECT_LT(on_screen, 1.25 * in_file);
    // Beside the page's 80em column, where nothing is drawn.
    EXPECT_LT(
        Ink(shot, x0 + plot.width + 40, y0, kWindowWidthPx, y0 + plot.height),
        0.001);
  }

  static void ExpectEverythingLoaded(const Json& probe, const std::string& log,
                                     std::size_t images, std::size_t videos) {
    ASSERT_TRUE(probe.is_object()) << log;
    ASSERT_EQ(probe["images"].size(), images) << probe.dump();
    for (const Json& image : probe["images"]) {
      EXPECT_TRUE(image["complete"].get<bool>());
      EXPECT_GT(image["naturalWidth"].get<int>(), 100) << probe.dump();
    }
    ASSERT_EQ(probe["videos"].size(), videos) << probe.dump();
    for (const Json& video : probe["videos"]) {
      EXPECT_EQ(video["error"], 0) << probe.dump();
      // 2 s of trial at 5 fps: 10 frames.
      ASSERT_TRUE(video["duration"].is_number()) << probe.dump();
      EXPECT_NEAR(video["duration"].get<double>(), 2.0, 0.25) << probe.dump();
      EXPECT_EQ(video["width"], 96);
    }
    EXPECT_TRUE(probe["errors"].empty()) << probe.dump();
    EXPECT_TRUE(ConsoleLines(log).empty()) << log;
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_browser_"};
  fs::path root_;
};

TEST_F(ReportBrowserTest, RunPageLoadsPlotsAndVideoWithoutInjection) {
  ASSERT_FALSE(Chromium().empty()) << "chromium missing: run scripts/setup.sh";
  const fs::path run = WriteRun();
  std::string log;
  // Column 2: error 2-norm pitch, which falls trial by trial.
  const Json probe = Probe(run, 2, &log);
  // Five plots: convergence, e_k / e_1, tracking, error, input.
  ExpectEverythingLoaded(probe, log, 5, 1);
  // The hostile name and description are text, not elements.
  EXPECT_EQ(probe["heading"], kHostileName);
  EXPECT_EQ(probe["description"], kHostileDescription);
  EXPECT_EQ(probe["injected"], 0);
  // The page's sort script, the replay's data and player, the two probes.
  EXPECT_EQ(probe["scripts"], 5);
  EXPECT_EQ(probe["bold"], 0);
  EXPECT_EQ(probe["xImages"], 0);
  // Sorting by the pitch error: ascending puts the last trial first.
  EXPECT_EQ(probe["firstRow"], Json({"1", "3", "1"}));
  ExpectPlotOnScreen(run, probe["plotRect"], run / "convergence.png");
}

// The replay's probe: once the page has loaded, it draws the last trial at
// two times and compares the canvas's pixels, reads the pose the player
// shows for trials 1 and 3 at one time, and lists every resource the page
// fetched (none: it is one file).
constexpr const char* kReplayProbeTail = R"(<script>
window.addEventListener('load', function () {
  var out = {errors: window.probeErrors, resources: [], ready: false};
  try {
    var r = window.hbirdReplay;
    var c = document.getElementById('replay-canvas');
    function pixels() {
      var off = document.createElement('canvas');
      off.width = c.width; off.height = c.height;
      var g = off.getContext('2d');
      g.drawImage(c, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    }
    function nonBackground(p) {
      var n = 0;
      for (var i = 0; i < p.length; i += 4) {
        if (Math.abs(p[i] - 232) + Math.abs(p[i + 1] - 236) + Math.abs(p[i + 2] - 240) > 24) ++n;
      }
      return n / (p.length / 4);
    }
    function changed(a, b) {
      var n = 0;
      for (var i = 0; i < a.length; i += 4) {
        if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 24) ++n;
      }
      return n / (a.length / 4);
    }
    var last = r.trials[r.trials.length - 1];
    r.selectTrial(last);
    r.seek(0.1);
    var early = pixels();
    r.seek(1.9);
    var late = pixels();
    out.nonBackground = nonBackground(late);
    out.scrubChanged = changed(early, late);
    r.setGhost(null);
    r.selectTrial(1);
    r.seek(1.9);
    out.first = r.state();
    r.selectTrial(last);
    out.last = r.state();
    out.trialSelectOptions = Array.prototype.map.call(
        document.getElementById('replay-trial').options, function (o) { return o.textContent; });
    out.cursors = document.querySelectorAll('.time-cursor').length;
    out.ready = true;
  } catch (e) {
    out.exception = String(e && e.stack || e);
  }
  out.resources = performance.getEntriesByType('resource').map(function (e) { return e.name; });
  out.injected = window.injected || 0;
  var pre = document.createElement('pre');
  pre.id = 'probe';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>)";

// qpos of `trial`'s CSV at time `t_s`, interpolated between its samples as
// the player does.
std::vector<double> QposAt(const fs::path& csv, double t_s) {
  std::ifstream in(csv);
  std::string header_line;
  std::getline(in, header_line);
  std::vector<std::string> header;
  std::stringstream names(header_line);
  for (std::string name; std::getline(names, name, ',');)
    header.push_back(name);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      row.push_back(cell.empty() ? std::nan("") : std::stod(cell));
    }
    rows.push_back(row);
  }
  std::vector<std::size_t> qpos;
  for (std::size_t j = 0; j < header.size(); ++j) {
    if (header[j].rfind("qpos_", 0) == 0) qpos.push_back(j);
  }
  for (std::size_t n = 0; n + 1 < rows.size(); ++n) {
    const double t0 = rows[n][0], t1 = rows[n + 1][0];
    if (t_s >= t0 && t_s <= t1) {
      const double f = (t_s - t0) / (t1 - t0);
      std::vector<double> q;
      for (std::size_t j : qpos)
        q.push_back(rows[n][j] + f * (rows[n + 1][j] - rows[n][j]));
      return q;
    }
  }
  return {};
}

TEST_F(ReportBrowserTest, ReplayDrawsScrubsAndShowsTheRecordedPose) {
  ASSERT_FALSE(Chromium().empty()) << "chromium missing: run scripts/setup.sh";
  const fs::path dir = root_ / "replay";
  const testing::ProcessResult run = testing::RunProcess(
      {HBIRD_TEST_BINARY, "run", Scenario("paper_gilc.yaml"), "--out",
       dir.string(), "-q", "--set", "trials=3", "--set",
       "timing.trial_length_s=2", "--set",
       std::string("name=") + Json(kHostileName).dump()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string html = testing::FileText(dir / "report.html");
  // Nothing to fetch: no URL in any src or href.
  EXPECT_THAT(html, Not(HasSubstr("src=\"http")));
  EXPECT_THAT(html, Not(HasSubstr("href=\"http")));
  std::string log;
  const Json probe = Probe(dir, 1, &log, kReplayProbeTail);
  ASSERT_TRUE(probe.is_object()) << log;
  ASSERT_TRUE(probe.value("ready", false)) << probe.dump();
  EXPECT_TRUE(probe["errors"].empty()) << probe.dump();
  EXPECT_TRUE(ConsoleLines(log).empty()) << log;
  EXPECT_TRUE(probe["resources"].empty()) << probe.dump();
  EXPECT_EQ(probe["injected"], 0);
  // The stand covers a good part of the view; moving the time moves it.
  EXPECT_GT(probe["nonBackground"].get<double>(), 0.02) << probe.dump();
  EXPECT_GT(probe["scrubChanged"].get<double>(), 0.0005) << probe.dump();
  // Both time plots carry the replay's cursor.
  EXPECT_EQ(probe["cursors"], 2);
  EXPECT_EQ(probe["trialSelectOptions"],
            Json({"trial 1", "trial 2", "trial 3"}));
  // The pose shown is the recorded one: qpos interpolated from the CSV to
  // the 16-bit storage's precision, and the body's drawn orientation is
  // that quaternion (up to sign).
  for (const auto& [key, csv] :
       std::vector<std::pair<const char*, const char*>>{
           {"first", "trial_001.csv"}, {"last", "trial_003.csv"}}) {
    const Json& state = probe[key];
    const double t = state["time"].get<double>();
    EXPECT_NEAR(t, 1.9, 1e-9);
    const std::vector<double> expected = QposAt(dir / csv, t);
    ASSERT_EQ(expected.size(), 4u);
    ASSERT_EQ(state["qpos"].size(), 4u);
    const double sign =
        state["bodyQuat"][0].get<double>() * expected[0] < 0 ? -1.0 : 1.0;
    for (std::size_t j = 0; j < 4; ++j) {
      EXPECT_NEAR(state["qpos"][j].get<double>(), expected[j], 1e-4) << key;
      EXPECT_NEAR(sign * state["bodyQuat"][j].get<double>(), expected[j], 1e-4)
          << key;
    }
  }
  // Trials 1 and 3 differ there (learning), and the player shows it.
  const std::vector<double> q1 = QposAt(dir / "trial_001.csv", 1.9);
  const std::vector<double> q3 = QposAt(dir / "trial_003.csv", 1.9);
  double recorded = 0, shown = 0;
  for (std::size_t j = 0; j < 4; ++j) {
    recorded = std::max(recorded, std::abs(q1[j] - q3[j]));
    shown = std::max(shown, std::abs(probe["first"]["qpos"][j].get<double>() -
                                     probe["last"]["qpos"][j].get<double>()));
  }
  EXPECT_GT(recorded, 1e-3);
  EXPECT_NEAR(shown, recorded, 2e-4);
}

TEST_F(ReportBrowserTest, SweepPageLoadsRobustnessMapAndSorts) {
  ASSERT_FALSE(Chromium().empty()) << "chromium missing: run scripts/setup.sh";
  const fs::path sweep = WriteSweep();
  std::string log;
  // Column 1: the inertia scale label; sorting descending puts case 2 first.
  const Json probe = Probe(sweep, 1, &log);
  ExpectEverythingLoaded(probe, log, 1, 0);
  EXPECT_EQ(probe["firstRow"], Json({"0", "0", "2"}));
  ExpectPlotOnScreen(sweep, probe["plotRect"], sweep / "robustness.png");
}

}  // namespace
}  // namespace hbird
