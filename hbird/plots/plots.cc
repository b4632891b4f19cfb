#include "hbird/plots/plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <ostream>

#include "hbird/output/paper_tables.h"
#include "hbird/output/run_directory.h"
#include "hbird/plots/gnuplot.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPlotFiles[] = {"convergence.png", "tracking.png",
                                      "input.png"};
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

// The first, a middle and the last trial that have time series.
std::vector<int> ChosenTrials(const RunDirectory& run) {
  if (run.trial_files.empty()) return {};
  const int first = run.trial_files.begin()->first;
  const int last = run.trial_files.rbegin()->first;
  int middle = first;
  for (const auto& [trial, path] : run.trial_files) {
    if (std::abs(trial - (first + last) / 2.0) <
        std::abs(middle - (first + last) / 2.0)) {
      middle = trial;
    }
  }
  std::vector<int> trials = {first, middle, last};
  trials.erase(std::unique(trials.begin(), trials.end()), trials.end());
  return trials;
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

constexpr const char* kTrialColours[] = {"#d62728", "#ff7f0e", "#1f77b4"};

}  // namespace

const std::array<ChannelStyle, 3> kChannelStyles = {{
    {"#d62728", 7, 0.7, 1},  // roll: small filled circle, solid
    {"#1f77b4", 4, 1.3, 2},  // pitch: open square, dashed
    {"#2ca02c", 8, 1.9, 4},  // yaw: large open triangle, dash-dot
}};

// It names no paths: gnuplot runs in a private workspace and writes each
// picture under its fixed name (kPlotFiles); every user string in it went
// through GnuplotText.
std::string RunPlotScript(const RunDirectory& run, bool time_series) {
  DataBlocks data;
  std::string plots;
  auto output = [&](const char* file) {
    return "set output " + GnuplotText(file, false) + "\n";
  };
  const std::string title =
      fmt::format("{} ({})", run.scenario.name, run.scenario.law.name);

  std::map<int, TrialRecord> records;
  for (int trial : ChosenTrials(run)) records[trial] = ReadTrial(run, trial);

  // Convergence: log scale, so only positive norms.
  plots += "set terminal pngcairo size 900,600 enhanced font 'Sans,11'\n";
  plots += output(kPlotFiles[0]);
  plots += "set title " + Label(title + ": convergence") + "\n";
  plots +=
      "set logscale y\nset format y '10^{%L}'\nset grid\nset key top "
      "right\nset xlabel 'trial'\nset ylabel 'error 2-norm (rad)'\n";
  // Events: a dotted line where each starts (and ends), between trials.
  int tag = 100;  // label numbers of their own, cleared with the others
  for (const EventSettings& event : run.scenario.events) {
    std::vector<double> edges = {event.from_trial - 0.5};
    if (event.to_trial != 0) edges.push_back(event.to_trial + 0.5);
    for (double x : edges) {
      plots += fmt::format(
          "set arrow {} from first {}, graph 0 to first {}, graph 1 nohead "
          "dt 3 lw 1.5 lc rgb 'gray30'\n",
          tag, x, x);
      plots += fmt::format(
          "set label {} {} at first {}, graph 0.02 rotate by 90 left "
          "offset -0.8,0 font ',9' tc rgb 'gray30'\n",
          tag++,
          Label(x == edges.front() ? event.name : event.name + " (ends)"), x);
    }
  }
  std::vector<std::string> curves;
  // Channels often coincide (roll and pitch of the paper's reference): each
  // has its own colour, point type and dash, drawn from the smallest filled
  // point to the largest open one, so a later curve rings an earlier one
  // instead of hiding it.
  for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
    std::string rows;
    for (const TrialMetrics& m : run.trials) {
      if (m.error_2norm[c] > 0) {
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
  // A diverged trial has no norms (NaN): a solid dark red vertical line
  // (events are dotted grey, between trials) marks where the campaign
  // stopped. Only numbers reach the script here.
  std::string diverged_marks;
  for (const TrialMetrics& m : run.trials) {
    if (!m.diverged) continue;
    diverged_marks += fmt::format(
        "set arrow from {0}, graph 0 to {0}, graph 1 nohead lw 2.5 dt 1 "
        "lc rgb '#8b0000'\n",
        m.trial);
    curves.push_back(fmt::format(
        "1/0 with lines lw 2.5 dt 1 lc rgb '#8b0000' title 'trial {} "
        "diverged'",
        m.trial));
  }
  plots += diverged_marks;
  // The paper's values (paper_tables.h) as markers, on the channel's colour,
  // where the scenario declares the table it reproduces (paper_table).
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
          Label(fmt::format("paper, {} ({})", paper->law_label,
                            paper->channel_labels[c]))));
    }
  }
  if (curves.empty()) {
    plots +=
        "set label 1 'no positive error norms to plot' at graph 0.5, "
        "graph 0.5 center\nset xrange [0:1]\nset yrange [0.1:1]\n"
        "plot 1/0 notitle\n";
  } else {
    std::string plot = "plot ";
    for (std::size_t i = 0; i < curves.size(); ++i) {
      plot += (i ? ", \\\n     " : "") + curves[i];
    }
    plots += plot + "\n";
  }
  plots +=
      "unset label\nunset arrow\nunset logscale y\nset format y '%g'\n"
      "set xrange [*:*]\nset yrange [*:*]\n";

  // Tracking and input: one panel per channel, the chosen trials overlaid.
  auto panels = [&](const char* file, const char* what, bool reference,
                    const char* unit) {
    plots += "set terminal pngcairo size 900,900 enhanced font 'Sans,10'\n";
    plots += output(file);
    plots += fmt::format("set multiplot layout 3,1 title {}\n",
                         Label(title + ": " + what));
    for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
      plots += fmt::format(
          "set title '{}'\nset xlabel 't (s)'\nset ylabel '{}'\nset grid\n"
          "set key outside right\n",
          kChannelNames[c], unit);
      std::vector<std::string> lines;
      if (reference && !records.empty()) {
        const TrialRecord& r = records.begin()->second;
        lines.push_back(fmt::format(
            "{} with lines lw 2 dt 2 lc rgb 'black' title 'reference'",
            data.Add(SeriesRows(r, r.reference_rad, static_cast<int>(c)))));
      }
      int colour = 0;
      for (const auto& [trial, r] : records) {
        const Eigen::MatrixXd& m =
            reference ? r.output_rad : r.requested_torque_nm;
        lines.push_back(
            fmt::format("{} with lines lw 1.5 lc rgb '{}' title 'trial {}'",
                        data.Add(SeriesRows(r, m, static_cast<int>(c))),
                        kTrialColours[colour++ % 3], trial));
      }
      if (lines.empty()) {
        plots += "plot 1/0 title 'no time series in this run'\n";
        continue;
      }
      std::string plot = "plot ";
      for (std::size_t i = 0; i < lines.size(); ++i) {
        plot += (i ? ", " : "") + lines[i];
      }
      plots += plot + "\n";
    }
    plots += "unset multiplot\n";
  };
  // Without time series only the convergence plot has data.
  if (!time_series) return data.text() + plots + "set output\n";
  panels(kPlotFiles[1], "tracking", true, "angle (rad)");

  // Input: its 2-norm per trial above the time series.
  plots += "set terminal pngcairo size 900,1100 enhanced font 'Sans,10'\n";
  plots += output(kPlotFiles[2]);
  plots += fmt::format("set multiplot layout 4,1 title {}\n",
                       Label(title + ": ILC input"));
  std::string norms;
  for (const TrialMetrics& m : run.trials) {
    if (std::isfinite(m.input_2norm)) {
      norms += fmt::format("{} {}\n", m.trial, m.input_2norm);
    }
  }
  plots +=
      "set title 'input 2-norm per trial'\nset xlabel 'trial'\n"
      "set ylabel 'N m'\nset grid\nset key outside right\n";
  plots += norms.empty() ? "plot 1/0 notitle\n"
                         : fmt::format(
                               "plot {} with linespoints lw 2 pt 7 "
                               "lc rgb 'black' title '||u_k||'\n",
                               data.Add(norms));
  for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
    plots += fmt::format(
        "set title '{} input (requested torque)'\nset xlabel 't (s)'\n"
        "set ylabel 'N m'\n",
        kChannelNames[c]);
    std::string plot;
    int colour = 0;
    for (const auto& [trial, r] : records) {
      plot += fmt::format(
          "{}{} with lines lw 1.5 lc rgb '{}' title 'trial {}'",
          plot.empty() ? "plot " : ", ",
          data.Add(SeriesRows(r, r.requested_torque_nm, static_cast<int>(c))),
          kTrialColours[colour++ % 3], trial);
    }
    plots += plot.empty() ? "plot 1/0 title 'no time series in this run'\n"
                          : plot + "\n";
  }
  plots += "unset multiplot\nset output\n";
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
  const std::size_t count = time_series ? std::size(kPlotFiles) : 1;
  std::vector<std::string> written;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string path = (fs::path(run_directory) / kPlotFiles[i]).string();
    workspace.InstallPng(kPlotFiles[i], path);
    written.push_back(path);
  }
  if (!time_series && notes != nullptr) {
    notes->push_back(
        "tracking.png and input.png skipped: the run has no time series "
        "(output.time_series is false)");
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
