#include "hbird/plots/plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <ostream>

#include "hbird/base/time_plot_frame.h"
#include "hbird/output/paper_tables.h"
#include "hbird/output/run_directory.h"
#include "hbird/plots/gnuplot.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

// Each drawn as <stem>.png and <stem>.svg; the first only without time series.
constexpr const char* kPlotStems[] = {"convergence", "convergence_relative",
                                      "tracking", "error", "input"};
constexpr std::size_t kPlotsWithoutTimeSeries = 2;
constexpr std::size_t kMaxPlotPoints = 2000;
constexpr const char* kRunScriptName = "plots.gp";

// Enhanced-text title or label (underscores would be subscripts).
std::string Label(const std::string& text) { return GnuplotText(text, true); }

// A named inline data block ($name << EOD ... EOD).
class DataBlocks {
 public:
  std::string Add(const std::string& rows) {
    const std::string name = fmt::format("$d{}", count_++);
    text_ += name + " << EOD\n" + rows + "EOD\n";
    return name;
  }
  const std::string& text() const { return text_; }

 private:
  int count_ = 0;
  std::string text_;
};

// One picture: its commands drawn once as PNG and once as SVG (the same
// size and font), each under its fixed name. `body` leaves gnuplot's state
// as it found it, so the second drawing is the first's twin.
std::string Figure(const char* stem, int width_px, int height_px, int font_pt,
                   const std::string& body) {
  std::string text;
  for (const char* terminal : {"pngcairo", "svg"}) {
    const bool png = std::string(terminal) == "pngcairo";
    text += fmt::format(
        "set terminal {} size {},{} enhanced font 'Sans,{}'{}\nset output {}\n",
        terminal, width_px, height_px, font_pt,
        png ? "" : " background rgb 'white'",
        GnuplotText(fmt::format("{}.{}", stem, png ? "png" : "svg"), false));
    text += body + "set output\n";
  }
  return text;
}

std::string SeriesRows(const TrialRecord& record, const Eigen::MatrixXd& m,
                       int channel) {
  const std::size_t samples = static_cast<std::size_t>(record.time_s.size());
  const std::size_t stride =
      std::max<std::size_t>(1, (samples + kMaxPlotPoints - 1) / kMaxPlotPoints);
  std::string rows;
  for (std::size_t n = 0; n < samples; n += stride) {
    rows += fmt::format("{} {}\n", record.time_s(n), m(n, channel));
  }
  return rows;
}

constexpr const char* kTrialColours[] = {"#d62728", "#ff7f0e", "#1f77b4",
                                         "#2ca02c", "#9467bd", "#8c564b",
                                         "#e377c2", "#17becf"};

// "trial 5 (gust starts)" for an event's first trial, else "trial 5".
std::string TrialTitle(const RunDirectory& run, int trial) {
  std::string starts;
  for (const EventSettings& event : run.scenario.events) {
    if (event.from_trial == trial) {
      starts += (starts.empty() ? "" : ", ") + event.name;
    }
  }
  return starts.empty() ? fmt::format("trial {}", trial)
                        : fmt::format("trial {} ({} starts)", trial, starts);
}

// Dotted lines where each event starts (and ends), between trials, with the
// event's name: label and arrow numbers of their own from 100.
std::string EventMarks(const RunDirectory& run) {
  std::string marks;
  int tag = 100;
  for (const EventSettings& event : run.scenario.events) {
    std::vector<double> edges = {event.from_trial - 0.5};
    if (event.to_trial != 0) edges.push_back(event.to_trial + 0.5);
    for (double x : edges) {
      marks += fmt::format(
          "set arrow {} from first {}, graph 0 to first {}, graph 1 nohead "
          "dt 3 lw 1.5 lc rgb 'gray30'\n",
          tag, x, x);
      marks += fmt::format(
          "set label {} {} at first {}, graph 0.02 rotate by 90 left "
          "offset -0.8,0 font ',9' tc rgb 'gray30'\n",
          tag++,
          Label(x == edges.front() ? event.name : event.name + " (ends)"), x);
    }
  }
  return marks;
}

// A diverged trial has no norms (NaN): a solid dark red vertical line
// (events are dotted grey, between trials) marks where the campaign
// stopped, with a legend entry. Only numbers reach the script here.
void DivergedMarks(const RunDirectory& run, std::string* marks,
                   std::vector<std::string>* curves) {
  for (const TrialMetrics& m : run.trials) {
    if (!m.diverged) continue;
    *marks += fmt::format(
        "set arrow from {0}, graph 0 to {0}, graph 1 nohead lw 2.5 dt 1 "
        "lc rgb '#8b0000'\n",
        m.trial);
    curves->push_back(fmt::format(
        "1/0 with lines lw 2.5 dt 1 lc rgb '#8b0000' title 'trial {} "
        "diverged'",
        m.trial));
  }
}

std::string PlotCommand(const std::vector<std::string>& curves) {
  std::string plot = "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    plot += (i ? ", \\\n     " : "") + curves[i];
  }
  return plot + "\n";
}

// Common to both convergence plots: log axis, grid, the legend outside the
// data (right of the axes), the notes under the axes.
std::string ConvergenceFrame(const std::string& title, const char* ylabel,
                             const std::vector<std::string>& notes) {
  std::string frame =
      "set title " + Label(title) +
      "\nset logscale y\nset format y '10^{%L}'\nset grid\n"
      "set key outside below center horizontal Left reverse samplen 3 "
      "maxcols 3 width 2\n"
      "set xlabel 'trial'\nset ylabel " +
      GnuplotText(ylabel, true) + "\n";
  if (!notes.empty()) {
    frame += fmt::format("set tmargin {}\n", 3 + 1.2 * notes.size());
    for (std::size_t i = 0; i < notes.size(); ++i) {
      frame += fmt::format(
          "set label {} {} at screen 0.5, screen {} center font ',9' "
          "tc rgb 'gray20'\n",
          90 + i, Label(notes[i]), 0.92 - 0.03 * i);
    }
  }
  return frame;
}

constexpr const char* kConvergenceReset =
    "unset label\nunset arrow\nunset logscale y\nset format y '%g'\n"
    "set xrange [*:*]\nset yrange [*:*]\nset tmargin\nset key default\n";

}  // namespace

const std::array<ChannelStyle, 3> kChannelStyles = {{
    {"#d62728", 7, 0.7, 1},  // roll: small filled circle, solid
    {"#1f77b4", 4, 1.3, 2},  // pitch: open square, dashed
    {"#2ca02c", 8, 1.9, 4},  // yaw: large open triangle, dash-dot
}};

std::vector<std::string> RunPlotFiles(bool time_series) {
  std::vector<std::string> files;
  const std::size_t count =
      time_series ? std::size(kPlotStems) : kPlotsWithoutTimeSeries;
  for (std::size_t i = 0; i < count; ++i) {
    files.push_back(std::string(kPlotStems[i]) + ".png");
    files.push_back(std::string(kPlotStems[i]) + ".svg");
  }
  return files;
}

std::vector<int> TrackingTrials(const RunDirectory& run) {
  if (run.trial_files.empty()) return {};
  const int last = run.trial_files.rbegin()->first;
  std::vector<int> wanted;
  for (int trial : run.scenario.output.tracking_trials) {
    if (trial == kLastTrial) {
      wanted.push_back(last);
    } else if (trial == kEventTrials) {
      for (const EventSettings& event : run.scenario.events) {
        wanted.push_back(event.from_trial);
      }
    } else {
      wanted.push_back(trial);
    }
  }
  std::vector<int> trials;
  for (int trial : wanted) {
    if (run.trial_files.count(trial) != 0) trials.push_back(trial);
  }
  std::sort(trials.begin(), trials.end());
  trials.erase(std::unique(trials.begin(), trials.end()), trials.end());
  // A list naming only trials without time series still draws something.
  if (trials.empty()) trials = {run.trial_files.begin()->first, last};
  trials.erase(std::unique(trials.begin(), trials.end()), trials.end());
  return trials;
}

RoundOffTrials TrialsAtRoundOff(const RunDirectory& run,
                                const TrialRecord* first_record) {
  RoundOffTrials trials;
  for (std::size_t c = 0; c < trials.size(); ++c) {
    // The reference, when recorded, must be zero: a tracked channel whose
    // error is tiny is a result, not round-off.
    if (first_record != nullptr &&
        first_record->reference_rad.col(c).cwiseAbs().maxCoeff() != 0) {
      continue;
    }
    for (const TrialMetrics& m : run.trials) {
      if (std::isfinite(m.error_2norm[c]) &&
          m.error_2norm[c] < kRoundOffErrorRad) {
        trials[c].push_back(m.trial);
      }
    }
  }
  return trials;
}

// It names no paths: gnuplot runs in a private workspace and writes each
// picture under its fixed name (RunPlotFiles); every user string in it went
// through GnuplotText.
std::string RunPlotScript(const RunDirectory& run, bool time_series) {
  DataBlocks data;
  std::string plots;
  const std::string title =
      fmt::format("{} ({})", run.scenario.name, run.scenario.law.name);

  std::map<int, TrialRecord> records;
  if (time_series) {
    for (int trial : TrackingTrials(run))
      records[trial] = ReadTrial(run, trial);
  }
  const RoundOffTrials round_off = TrialsAtRoundOff(
      run, records.empty() ? nullptr : &records.begin()->second);
  const auto at_round_off = [&](std::size_t c, int trial) {
    return std::find(round_off[c].begin(), round_off[c].end(), trial) !=
           round_off[c].end();
  };
  std::vector<std::string> notes;
  for (std::size_t c = 0; c < round_off.size(); ++c) {
    if (round_off[c].empty()) continue;
    std::string which;
    if (round_off[c].size() == run.trials.size()) {
      which = "in every trial";
    } else {
      for (int trial : round_off[c]) {
        which += (which.empty() ? "at trial " : ", ") + std::to_string(trial);
        if (which.size() > 60) {
          which += ", ...";
          break;
        }
      }
    }
    notes.push_back(fmt::format(
        "{} not drawn {}: {}error 2-norm below {:g} rad, round-off",
        kChannelNames[c], which, records.empty() ? "" : "zero reference, ",
        kRoundOffErrorRad));
  }
  const std::string event_marks = EventMarks(run);

  // Convergence: log scale, so only positive norms. Channels often coincide
  // (roll and pitch of the paper's reference): each has its own colour,
  // point type and dash, drawn from the smallest filled point to the
  // largest open one, so a later curve rings an earlier one instead of
  // hiding it.
  std::vector<std::string> curves;
  for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
    std::string rows;
    for (const TrialMetrics& m : run.trials) {
      if (m.error_2norm[c] > 0 && !at_round_off(c, m.trial)) {
        rows += fmt::format("{} {}\n", m.trial, m.error_2norm[c]);
      }
    }
    if (rows.empty()) continue;
    const ChannelStyle& style = kChannelStyles[c];
    curves.push_back(fmt::format(
        "{} with linespoints lw 2 dt {} pt {} ps {} lc rgb '{}' title '{}'",
        data.Add(rows), style.dash_type, style.point_type, style.point_size,
        style.colour, kChannelNames[c]));
  }
  std::string diverged_marks;
  DivergedMarks(run, &diverged_marks, &curves);
  // The paper's values (paper_tables.h) as markers, on the channel's colour,
  // where the scenario declares the table it reproduces (paper_table),
  // labelled with hbird's channel name (the paper's headings say theta/phi
  // for what hbird calls pitch/roll: one name per curve and marker).
  if (const PaperTableEntry* paper =
          FindPaperEntry(run.scenario.paper_table, run.scenario.law.name)) {
    for (int c = 0; c < 2; ++c) {
      const auto channel = std::find(kChannelNames.begin(), kChannelNames.end(),
                                     paper->channels[c]);
      if (channel == kChannelNames.end()) continue;
      std::string rows;
      for (std::size_t i = 0; i < paper->trials.size(); ++i) {
        rows +=
            fmt::format("{} {}\n", paper->trials[i], paper->paper_values[c][i]);
      }
      // The paper's two columns are often equal (Table 3): the second
      // circle is larger, so both show.
      curves.push_back(fmt::format(
          "{} with points pt 6 ps {} lw 2 lc rgb '{}' title {}", data.Add(rows),
          2.2 + 1.0 * c, kChannelStyles[channel - kChannelNames.begin()].colour,
          Label(fmt::format("paper, {}: {}", paper->law_label,
                            paper->channels[c]))));
    }
  }
  std::string convergence =
      ConvergenceFrame(title + ": convergence", "error 2-norm (rad)", notes) +
      event_marks + diverged_marks;
  if (curves.empty()) {
    convergence +=
        "set label 1 'no positive error norms to plot' at graph 0.5, "
        "graph 0.5 center\nset xrange [0:1]\nset yrange [0.1:1]\n"
        "plot 1/0 notitle\n";
  } else {
    convergence += PlotCommand(curves);
  }
  plots +=
      Figure(kPlotStems[0], 1000, 600, 11, convergence + kConvergenceReset);

  // e_k / e_1: each channel's norm over its trial-1 norm (the paper's way of
  // comparing laws whose first errors differ).
  std::vector<std::string> relative;
  for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
    if (run.trials.empty()) continue;
    // No ratio over round-off: a channel whose first error is round-off
    // has no e_k / e_1.
    const double first = run.trials.front().error_2norm[c];
    if (!(first > 0) || !std::isfinite(first) ||
        at_round_off(c, run.trials.front().trial)) {
      continue;
    }
    std::string rows;
    for (const TrialMetrics& m : run.trials) {
      if (m.error_2norm[c] > 0 && !at_round_off(c, m.trial)) {
        rows += fmt::format("{} {}\n", m.trial, m.error_2norm[c] / first);
      }
    }
    const ChannelStyle& style = kChannelStyles[c];
    relative.push_back(fmt::format(
        "{} with linespoints lw 2 dt {} pt {} ps {} lc rgb '{}' title '{}'",
        data.Add(rows), style.dash_type, style.point_type, style.point_size,
        style.colour, kChannelNames[c]));
  }
  std::string relative_marks;
  DivergedMarks(run, &relative_marks, &relative);
  std::string relative_body =
      ConvergenceFrame(title + ": e_k / e_1",
                       "e_k / e_1 (error 2-norm over trial 1's)", notes) +
      event_marks + relative_marks;
  relative_body +=
      relative.empty()
          ? "set label 1 'no channel with a positive trial-1 error' at graph "
            "0.5, graph 0.5 center\nset xrange [0:1]\nset yrange [0.1:1]\n"
            "plot 1/0 notitle\n"
          : PlotCommand(relative);
  plots +=
      Figure(kPlotStems[1], 1000, 600, 11, relative_body + kConvergenceReset);

  // Without time series only the convergence plots have data.
  if (!time_series) return data.text() + plots;

  // Tracking, error and input: one panel per channel, the chosen trials
  // overlaid, each in its colour and named (an event's first trial says so).
  enum class Series { kOutput, kError, kInput };
  auto channel_panels = [&](Series series, const char* unit) {
    std::string body;
    for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
      const int channel = static_cast<int>(c);
      body += fmt::format(
          "set title '{}{}'\nset xlabel 't (s)'\nset ylabel '{}'\nset grid\n"
          "set key outside right\n",
          kChannelNames[c],
          series == Series::kInput ? " input (requested torque)" : "", unit);
      std::vector<std::string> lines;
      if (series == Series::kOutput && !records.empty()) {
        const TrialRecord& r = records.begin()->second;
        lines.push_back(fmt::format(
            "{} with lines lw 2 dt 2 lc rgb 'black' title 'reference'",
            data.Add(SeriesRows(r, r.reference_rad, channel))));
      }
      int colour = 0;
      for (const auto& [trial, r] : records) {
        const Eigen::MatrixXd values =
            series == Series::kOutput ? r.output_rad
            : series == Series::kError
                ? Eigen::MatrixXd(r.reference_rad - r.output_rad)
                : r.requested_torque_nm;
        lines.push_back(
            fmt::format("{} with lines lw 1.5 lc rgb '{}' title {}",
                        data.Add(SeriesRows(r, values, channel)),
                        kTrialColours[colour++ % std::size(kTrialColours)],
                        Label(TrialTitle(run, trial))));
      }
      body += lines.empty() ? "plot 1/0 title 'no time series in this run'\n"
                            : PlotCommand(lines);
    }
    return body;
  };
  auto multiplot = [&](int rows, const char* what, const std::string& body) {
    return fmt::format("set multiplot layout {},1 title {}\n", rows,
                       Label(title + ": " + what)) +
           body + "unset multiplot\n";
  };
  // The time plots' axis at fixed fractions of the width over the trial's
  // whole time (base/time_plot_frame.h): the report's replay draws its time
  // cursor there.
  std::string time_frame, time_frame_reset;
  if (!records.empty()) {
    const Eigen::VectorXd& t = records.begin()->second.time_s;
    time_frame = fmt::format(
        "set lmargin at screen {}\nset rmargin at screen {}\n"
        "set xrange [{}:{}]\n",
        kTimeAxisLeftFraction, kTimeAxisRightFraction, t(0), t(t.size() - 1));
    time_frame_reset = "set lmargin\nset rmargin\nset xrange [*:*]\n";
  }
  plots +=
      Figure(kPlotStems[2], 1000, 900, 10,
             time_frame +
                 multiplot(3, "tracking",
                           channel_panels(Series::kOutput, "angle (rad)")) +
                 time_frame_reset);
  plots += Figure(kPlotStems[3], 1000, 900, 10,
                  time_frame +
                      multiplot(3, "tracking error r - y",
                                channel_panels(Series::kError, "r - y (rad)")) +
                      time_frame_reset);

  // Input: its 2-norm per trial above the time series.
  std::string norms;
  for (const TrialMetrics& m : run.trials) {
    if (std::isfinite(m.input_2norm)) {
      norms += fmt::format("{} {}\n", m.trial, m.input_2norm);
    }
  }
  std::string input =
      "set title 'input 2-norm per trial'\nset xlabel 'trial'\n"
      "set ylabel 'N m'\nset grid\nset key outside right\n";
  input += norms.empty() ? "plot 1/0 notitle\n"
                         : fmt::format(
                               "plot {} with linespoints lw 2 pt 7 "
                               "lc rgb 'black' title '||u_k|| (N m)'\n",
                               data.Add(norms));
  input += channel_panels(Series::kInput, "N m");
  plots +=
      Figure(kPlotStems[4], 1000, 1100, 10, multiplot(4, "ILC input", input));
  return data.text() + plots;
}

std::vector<std::string> WriteRunPlots(const std::string& run_directory,
                                       std::vector<std::string>* notes,
                                       const LawRegistry* laws) {
  const RunDirectory run = ReadRunDirectory(run_directory, {}, laws);
  const bool time_series = !run.trial_files.empty();
  const PlotWorkspace workspace(run_directory);
  workspace.Write(kRunScriptName, RunPlotScript(run, time_series));
  workspace.RunGnuplot(kRunScriptName);
  // Every picture checked before any is put in place.
  std::vector<std::string> written;
  for (const std::string& file : RunPlotFiles(time_series)) {
    const std::string path = (fs::path(run_directory) / file).string();
    if (fs::path(file).extension() == ".svg") {
      workspace.InstallSvg(file, path);
    } else {
      workspace.InstallPng(file, path);
    }
    written.push_back(path);
  }
  if (!time_series && notes != nullptr) {
    notes->push_back(
        "tracking.png and input.png skipped, error.png too (and their "
        "SVGs): the run has no time series (output.time_series is false)");
  }
  return written;
}

void WriteRunPlotsOrWarn(const std::string& run_directory, std::ostream& err,
                         const LawRegistry* laws) {
  try {
    std::vector<std::string> notes;
    WriteRunPlots(run_directory, &notes, laws);
    for (const std::string& note : notes)
      err << "hbird: note: " << note << "\n";
  } catch (const std::exception& error) {
    err << "hbird: warning: plots: " << error.what() << "\n";
  }
}

}  // namespace hbird
