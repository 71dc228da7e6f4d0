#include "nhms/sweep/sweep_row.h"

#include <algorithm>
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

nlohmann::ordered_json SpanJson(const std::optional<TimeSpan>& span) {
  if (!span) return nullptr;
  return nlohmann::ordered_json::array({span->begin_s, span->end_s});
}

std::optional<TimeSpan> SpanFromJson(const nlohmann::ordered_json& json) {
  if (json.is_null()) return std::nullopt;
  return TimeSpan{json.at(0).get<double>(), json.at(1).get<double>()};
}

std::string CsvSpanFields(const std::optional<TimeSpan>& span) {
  return span ? CsvNumber(span->begin_s) + "," + CsvNumber(span->end_s) : std::string(",");
}

}  // namespace

nlohmann::ordered_json ToJson(const SweepRow& row) {
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  for (const auto& [name, value] : row.parameters) parameters[name] = value;
  nlohmann::ordered_json windows = nlohmann::ordered_json::object();
  nlohmann::ordered_json covered = nlohmann::ordered_json::object();
  for (const auto& [label, m] : row.windows) {
    windows[label] = nullptr;
    if (m.computed) {
      windows[label] = {{"mpa", m.mpa}, {"apa", m.apa}, {"rms", m.rms}, {"max", m.max}};
    }
    covered[label] = SpanJson(m.covered);
  }
  return {{"case", row.case_name},
          {"parameters", parameters},
          {"controller", row.controller},
          {"scenario", row.scenario},
          {"span_s", SpanJson(row.span)},
          {"windows", windows},
          {"covered_s", covered},
          {"u_max_abs", row.u_max_abs},
          {"saturated_share", row.saturated_share},
          {"stable", row.stable ? nlohmann::ordered_json(*row.stable) : nlohmann::ordered_json()},
          {"stability", row.stability},
          {"fault", row.fault}};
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
    row.span = SpanFromJson(json.at("span_s"));
    for (const auto& [label, m] : json.at("windows").items()) {
      WindowMetrics metrics = NotComputed({{label, 0, 0}}).front().second;
      metrics.covered = SpanFromJson(json.at("covered_s").at(label));
      if (!m.is_null()) {
        metrics.computed = true;
        metrics.mpa = NumberOrNan(m.at("mpa"));
        metrics.apa = NumberOrNan(m.at("apa"));
        metrics.rms = NumberOrNan(m.at("rms"));
        metrics.max = NumberOrNan(m.at("max"));
      }
      row.windows.emplace_back(label, metrics);
    }
    row.u_max_abs = NumberOrNan(json.at("u_max_abs"));
    row.saturated_share = NumberOrNan(json.at("saturated_share"));
    if (!json.at("stable").is_null()) row.stable = json.at("stable").get<bool>();
    row.stability = json.at("stability").get<std::string>();
    row.fault = json.at("fault").get<std::string>();
    return row;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": not a sweep row (" + e.what() + ")");
  }
}

std::vector<std::string> WindowLabels(const std::vector<SweepRow>& rows) {
  std::vector<std::string> labels;
  for (const SweepRow& row : rows) {
    for (const auto& window : row.windows) {
      if (std::find(labels.begin(), labels.end(), window.first) == labels.end()) {
        labels.push_back(window.first);
      }
    }
  }
  return labels;
}

std::string CsvHeader(const SweepRow& first, const std::vector<std::string>& window_labels) {
  std::string header = "case";
  for (const auto& parameter : first.parameters) header += "," + CsvField(parameter.first);
  header += ",controller,scenario,span_begin_s,span_end_s";
  for (const std::string& label : window_labels) {
    for (const char* figure : kFigures) header += "," + std::string(figure) + "_" + label;
  }
  return header + ",u_max_abs,saturated_share,stable,stability,fault\n";
}

std::string CsvLine(const SweepRow& row, const std::vector<std::string>& window_labels) {
  std::string line = CsvField(row.case_name);
  for (const auto& parameter : row.parameters) line += "," + CsvNumber(parameter.second);
  line += "," + CsvField(row.controller) + "," + CsvField(row.scenario);
  line += "," + CsvSpanFields(row.span);
  for (const std::string& label : window_labels) {
    const auto window = std::find_if(row.windows.begin(), row.windows.end(),
                                     [&](const auto& w) { return w.first == label; });
    const bool computed = window != row.windows.end() && window->second.computed;
    for (const auto figure :
         {&WindowMetrics::mpa, &WindowMetrics::apa, &WindowMetrics::rms, &WindowMetrics::max}) {
      line += "," + (computed ? CsvNumber(window->second.*figure) : std::string());
    }
  }
  line += "," + CsvNumber(row.u_max_abs) + "," + CsvNumber(row.saturated_share);
  line += std::string(",") + (!row.stable ? "" : *row.stable ? "1" : "0");
  line += "," + CsvField(row.stability) + "," + CsvField(row.fault);
  return line + "\n";
}

}  // namespace nhms
