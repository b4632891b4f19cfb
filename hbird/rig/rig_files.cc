#include "hbird/rig/rig_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "hbird/base/channels.h"
#include "hbird/base/numeric_csv.h"
#include "hbird/base/text_file.h"

namespace hbird {
namespace {

// Times must sit on the ILC grid: a log at another rate, or with dropped
// rows, would silently shift the error the law learns from. Rows past
// `rows` are checked too: a longer log is one trial, not two glued.
void CheckGrid(const NumericCsv& csv, double sample_period_s, int rows) {
  if (static_cast<int>(csv.rows()) < rows) {
    throw CsvError(fmt::format(
        "{}: expected at least {} rows (one per {} s sample), got {}",
        csv.source, rows, sample_period_s, csv.rows()));
  }
  const std::vector<double>& times = csv.Column("t_s");
  for (int n = 0; n < static_cast<int>(csv.rows()); ++n) {
    const double expected = n * sample_period_s;
    if (std::abs(times[n] - expected) > 1e-6) {
      throw CsvError(fmt::format("{}:{}: t_s: expected {} (sample {}), got {}",
                                 csv.source, csv.line_numbers[n], expected, n,
                                 times[n]));
    }
  }
}

// Column `base_rad`, or `base_deg` converted.
Eigen::VectorXd Angle(const NumericCsv& csv, const std::string& base,
                      int rows) {
  Eigen::VectorXd out(rows);
  double scale = 1.0;
  std::optional<std::size_t> j = csv.Find(base + "_rad");
  if (!j) {
    j = csv.Find(base + "_deg");
    scale = std::numbers::pi / 180.0;
  }
  const std::vector<double>& column =
      j ? csv.columns[*j] : csv.Column(base + "_rad");  // throws the message
  for (int n = 0; n < rows; ++n) out[n] = column[n] * scale;
  return out;
}

Eigen::MatrixXd Torque(const NumericCsv& csv, int rows) {
  Eigen::MatrixXd torque(rows, 3);
  for (int c = 0; c < 3; ++c) {
    const std::vector<double>& column =
        csv.Column(fmt::format("tau_{}_nm", kChannelNames[c]));
    for (int n = 0; n < rows; ++n) torque(n, c) = column[n];
  }
  return torque;
}

std::string Lower(std::string text) {
  for (char& c : text) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return text;
}

// A quantity hbird reads from a rig file: its name stem and the units it
// accepts (first the preferred one), and units a rig might use instead.
struct Quantity {
  std::string stem;
  std::vector<std::string> accepted;
  std::vector<std::string> others;
};

// No quantity may be given by two columns (in two units, or two spellings
// that differ only in case), nor by one in a unit hbird does not read:
// either would make hbird guess.
void CheckColumns(const NumericCsv& csv,
                  const std::vector<Quantity>& quantities) {
  for (const Quantity& quantity : quantities) {
    std::vector<std::string> found;
    for (const std::string& name : csv.header) {
      const std::string lower = Lower(name);
      bool known_unit = false;
      for (const auto* units : {&quantity.accepted, &quantity.others}) {
        for (const std::string& unit : *units) {
          if (lower == quantity.stem + "_" + unit) known_unit = true;
        }
      }
      if (known_unit) found.push_back(name);
    }
    const auto accepted = [&](const std::string& name) {
      for (const std::string& unit : quantity.accepted) {
        if (name == quantity.stem + "_" + unit) return true;
      }
      return false;
    };
    const std::string expected = fmt::format(
        "{}_{}{}", quantity.stem, quantity.accepted[0],
        quantity.accepted.size() > 1
            ? fmt::format(" or {}_{}", quantity.stem, quantity.accepted[1])
            : std::string());
    if (found.size() > 1) {
      throw CsvError(fmt::format(
          "{}:{}: columns '{}' and '{}' both give {}: keep one (expected "
          "{})",
          csv.source, csv.header_line, found[0].substr(0, 40),
          found[1].substr(0, 40), quantity.stem, expected));
    }
    if (found.size() == 1 && !accepted(found[0])) {
      throw CsvError(fmt::format(
          "{}:{}: column '{}': expected {} (names are case-sensitive; "
          "hbird reads these units only)",
          csv.source, csv.header_line, found[0].substr(0, 40), expected));
    }
  }
}

std::vector<Quantity> TorqueQuantities() {
  std::vector<Quantity> quantities = {{"t", {"s"}, {"ms", "us", "ns", "min"}}};
  for (int c = 0; c < 3; ++c) {
    quantities.push_back({fmt::format("tau_{}", kChannelNames[c]),
                          {"nm"},
                          {"mnm", "nmm", "knm", "ozin", "lbft"}});
  }
  return quantities;
}

std::vector<Quantity> LogQuantities() {
  std::vector<Quantity> quantities = TorqueQuantities();
  for (int c = 0; c < 3; ++c) {
    quantities.push_back(
        {kChannelNames[c], {"rad", "deg"}, {"mrad", "urad", "mdeg"}});
  }
  return quantities;
}

// A rig file's text must end with a complete row: the newline after the
// last cell is the proof that nothing was cut off after it.
NumericCsv ParseRigCsv(const std::string& text, const std::string& source,
                       const std::vector<Quantity>& quantities) {
  if (!text.empty() && text.back() != '\n') {
    const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
    throw CsvError(fmt::format(
        "{}:{}: the last line has no newline: the file was cut short "
        "(expected complete rows, each ending with a newline)",
        source, lines));
  }
  NumericCsv csv = ParseNumericCsv(text, source);
  CheckColumns(csv, quantities);
  return csv;
}

std::string ReadRigText(const std::string& path) {
  try {
    return ReadTextFile(path, kMaxNumericCsvBytes, "CSV file");
  } catch (const TextFileError& error) {
    throw CsvError(error.what());
  }
}

void CheckSamplePeriod(double sample_period_s) {
  if (!(sample_period_s > 0.0) || !std::isfinite(sample_period_s)) {
    throw CsvError(
        fmt::format("sample period must be > 0 s, got {}", sample_period_s));
  }
}

}  // namespace

RigLog ReadRigLog(const std::string& path, double sample_period_s, int rows) {
  return ParseRigLog(ReadRigText(path), path, sample_period_s, rows);
}

RigLog ParseRigLog(const std::string& text, const std::string& source,
                   double sample_period_s, int rows) {
  CheckSamplePeriod(sample_period_s);
  const NumericCsv csv = ParseRigCsv(text, source, LogQuantities());
  CheckGrid(csv, sample_period_s, rows);
  RigLog log;
  log.angles_rad.resize(rows, 3);
  for (int c = 0; c < 3; ++c) {
    log.angles_rad.col(c) = Angle(csv, kChannelNames[c], rows);
  }
  log.torque_nm = Torque(csv, rows);
  log.sha256 = csv.sha256;
  return log;
}

Eigen::MatrixXd ReadRigInput(const std::string& path, double sample_period_s,
                             int rows) {
  return ParseRigInput(ReadRigText(path), path, sample_period_s, rows);
}

Eigen::MatrixXd ParseRigInput(const std::string& text,
                              const std::string& source, double sample_period_s,
                              int rows) {
  CheckSamplePeriod(sample_period_s);
  const NumericCsv csv = ParseRigCsv(text, source, TorqueQuantities());
  CheckGrid(csv, sample_period_s, rows);
  return Torque(csv, rows);
}

std::string FormatRigLog(double sample_period_s,
                         const Eigen::MatrixXd& angles_rad,
                         const Eigen::MatrixXd& torque_nm) {
  std::string out =
      "t_s,roll_rad,pitch_rad,yaw_rad,tau_roll_nm,tau_pitch_nm,tau_yaw_nm\n";
  for (Eigen::Index n = 0; n < angles_rad.rows(); ++n) {
    out += fmt::format("{:.9g},{},{},{},{},{},{}\n", n * sample_period_s,
                       angles_rad(n, 0), angles_rad(n, 1), angles_rad(n, 2),
                       torque_nm(n, 0), torque_nm(n, 1), torque_nm(n, 2));
  }
  return out;
}

std::string FormatRigInput(double sample_period_s,
                           const Eigen::MatrixXd& torque_nm,
                           const Eigen::MatrixXd& rotor_controls_rad2ps2) {
  std::string out = "t_s,tau_roll_nm,tau_pitch_nm,tau_yaw_nm";
  for (int i = 1; i <= 4; ++i) out += fmt::format(",w{}_rad2ps2", i);
  for (int i = 1; i <= 4; ++i) out += fmt::format(",omega{}_radps", i);
  out += '\n';
  for (Eigen::Index n = 0; n < torque_nm.rows(); ++n) {
    out += fmt::format("{:.9g},{},{},{}", n * sample_period_s, torque_nm(n, 0),
                       torque_nm(n, 1), torque_nm(n, 2));
    for (int i = 0; i < 4; ++i) {
      out += fmt::format(",{}", rotor_controls_rad2ps2(n, i));
    }
    for (int i = 0; i < 4; ++i) {
      out += fmt::format(
          ",{}", std::sqrt(std::max(0.0, rotor_controls_rad2ps2(n, i))));
    }
    out += '\n';
  }
  return out;
}

}  // namespace hbird
