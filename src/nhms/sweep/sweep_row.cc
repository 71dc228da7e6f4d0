#include "nhms/sweep/sweep_row.h"

#include <cmath>
#include <limits>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"

namespace nhms {
namespace {

double NumberOrNan(const nlohmann::ordered_json& json) {
  return json.is_null() ? std::numeric_limits<double>::quiet_NaN() : json.get<double>();
}

std::string CsvNumber(double x) { return FormatNumber(x, 17); }

// Quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

constexpr const char* kFigures[] = {"mpa", "apa", "rms", "max"};  // the order of CsvLine

}  // namespace

nlohmann::ordered_json ToJson(const SweepRow& row) {
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  for (const auto& [name, value] : row.parameters) parameters[name] = value;
  nlohmann::ordered_json windows = nlohmann::ordered_json::object();
  for (const auto& [label, m] : row.windows) {
    windows[label] = {{"mpa", m.mpa}, {"apa", m.apa}, {"rms", m.rms}, {"max", m.max}};
  }
  return {{"case", row.case_name},        {"parameters", parameters},
          {"controller", row.controller}, {"scenario", row.scenario},
          {"windows", windows},           {"u_max_abs", row.u_max_abs},
          {"saturated_share", row.saturated_share},
          {"stable", row.stable},         {"fault", row.fault}};
}

SweepRow SweepRowFromJson(const nlohmann::ordered_json& json, const std::string& source) {
  try {
    SweepRow row;
    row.case_name = json.at("case").get<std::string>();
    for (const auto& [name, value] : json.at("parameters").items()) {
      row.parameters.emplace_back(name, NumberOrNan(value));
    }
    row.controller = json.at("controller").get<std::string>();
    row.scenario = json.at("scenario").get<std::string>();
    for (const auto& [label, m] : json.at("windows").items()) {
      WindowMetrics metrics;
      metrics.mpa = NumberOrNan(m.at("mpa"));
      metrics.apa = NumberOrNan(m.at("apa"));
      metrics.rms = NumberOrNan(m.at("rms"));
      metrics.max = NumberOrNan(m.at("max"));
      row.windows.emplace_back(label, metrics);
    }
    row.u_max_abs = NumberOrNan(json.at("u_max_abs"));
    row.saturated_share = NumberOrNan(json.at("saturated_share"));
    row.stable = json.at("stable").get<bool>();
    row.fault = json.at("fault").get<std::string>();
    return row;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": not a sweep row (" + e.what() + ")");
  }
}

std::string CsvHeader(const SweepRow& first) {
  std::string header = "case";
  for (const auto& parameter : first.parameters) header += "," + CsvField(parameter.first);
  header += ",controller,scenario";
  for (const auto& window : first.windows) {
    for (const char* figure : kFigures) header += "," + std::string(figure) + "_" + window.first;
  }
  return header + ",u_max_abs,saturated_share,stable,fault\n";
}

std::string CsvLine(const SweepRow& row) {
  std::string line = CsvField(row.case_name);
  for (const auto& parameter : row.parameters) line += "," + CsvNumber(parameter.second);
  line += "," + CsvField(row.controller) + "," + CsvField(row.scenario);
  for (const auto& [label, m] : row.windows) {
    for (const double x : {m.mpa, m.apa, m.rms, m.max}) line += "," + CsvNumber(x);
  }
  line += "," + CsvNumber(row.u_max_abs) + "," + CsvNumber(row.saturated_share);
  line += std::string(",") + (row.stable ? "1" : "0") + "," + CsvField(row.fault);
  return line + "\n";
}

}  // namespace nhms
