#include "hbird/fit/fit_target.h"

#include <fmt/format.h>

#include <cmath>

#include "hbird/output/paper_tables.h"

namespace hbird {
namespace {

struct TargetId {
  const char* id;
  const char* table_stem;
  int entry;  // index in the table: 0 G-ILC, 1 NO-ILC
};

constexpr TargetId kTargetIds[] = {{"table3-gilc", "table3", 0},
                                   {"table3-noilc", "table3", 1},
                                   {"table4-gilc", "table4", 0},
                                   {"table4-noilc", "table4", 1}};

// 1-sigma of the rounding of a value printed with the digits `value` has
// in shortest form (1.92: +-0.005, uniform, so 0.005 / sqrt(3)), relative.
double PrintedRoundingUncertainty(double value) {
  const std::string text = fmt::format("{}", value);
  const std::size_t point = text.find('.');
  const int decimals = point == std::string::npos
                           ? 0
                           : static_cast<int>(text.size() - point - 1);
  return 0.5 * std::pow(10.0, -decimals) / std::sqrt(3.0) / std::abs(value);
}

}  // namespace

std::string PaperTargetNames() {
  std::string names;
  for (const TargetId& t : kTargetIds) {
    names += (names.empty() ? "" : ", ") + std::string(t.id);
  }
  return names;
}

std::optional<FitTarget> PaperTarget(const std::string& id,
                                     const std::string& channel) {
  for (const TargetId& t : kTargetIds) {
    if (id != t.id) continue;
    for (const PaperTable& table : PaperTables()) {
      if (table.file_stem != t.table_stem) continue;
      const PaperTableEntry& entry = table.entries.at(t.entry);
      for (int c = 0; c < 2; ++c) {
        if (entry.channels[c] != channel) continue;
        FitTarget target;
        target.description =
            fmt::format("paper {}, {}, {}", table.title, entry.law_label,
                        entry.channel_labels[c]);
        target.channel = channel;
        target.trials = entry.trials;
        target.error_2norm_rad = entry.paper_values[c];
        for (const double value : target.error_2norm_rad) {
          target.relative_uncertainty.push_back(
              PrintedRoundingUncertainty(value));
        }
        target.uncertainty_source =
            "the rounding of the printed digits (the paper states no "
            "uncertainty)";
        return target;
      }
    }
  }
  return std::nullopt;
}

FitTarget CsvTarget(const NumericCsv& csv, const std::string& channel) {
  const std::vector<double>& trials = csv.Column("trial");
  // hbird's own trials.csv names the column with its unit.
  const std::string with_unit = "error_2norm_" + channel + "_rad";
  const std::vector<double>& norms =
      csv.Column(csv.Find(with_unit) ? with_unit : "error_2norm_" + channel);
  FitTarget target;
  target.description = csv.source;
  target.channel = channel;
  for (std::size_t row = 0; row < csv.rows(); ++row) {
    const double trial = trials[row];
    const std::string where =
        fmt::format("{}:{}", csv.source, csv.line_numbers[row]);
    if (trial < 1 || trial > 1e6 || trial != std::floor(trial) ||
        (!target.trials.empty() && trial <= target.trials.back())) {
      throw CsvError(fmt::format(
          "{}: trial: expected a whole number above the previous row's, got {}",
          where, trial));
    }
    if (!(norms[row] > 0.0)) {
      throw CsvError(
          fmt::format("{}: error_2norm_{}: expected a norm > 0 rad, "
                      "got {}",
                      where, channel, norms[row]));
    }
    target.trials.push_back(static_cast<int>(trial));
    target.error_2norm_rad.push_back(norms[row]);
  }
  if (target.trials.size() < 2) {
    throw CsvError(csv.source + ": expected at least 2 trials (rows)");
  }
  return target;
}

}  // namespace hbird
