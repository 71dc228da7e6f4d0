#include "nhms/identification/identification_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace nhms {
namespace {

std::string G(double x, int digits = 4) {
  if (std::isinf(x)) return "inf";
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return text;
}

void NrmseTable(std::ostringstream& out, const std::vector<double>& start,
                const std::vector<double>& fit) {
  out << "| signal | start model | fitted model |\n|---|---|---|\n";
  for (std::size_t s = 0; s < start.size(); ++s) {
    out << "| " << kFittedSignals[s] << " | " << G(start[s]) << " | " << G(fit[s]) << " |\n";
  }
}

}  // namespace

std::string FormatReportMarkdown(const IdentificationReport& r) {
  std::ostringstream out;
  const FitResult& f = r.fit;
  out << "# Identification of " << r.start_model << "\n\n"
      << "Record " << r.record << ", signals " << r.signals << "; " << f.iterations
      << " iterations (" << f.termination << "), " << f.replays << " replays of the plant, "
      << G(f.seconds, 3) << " s. Cost (sum of squared "
      << "NRMSEs) " << G(f.cost_start) << " -> " << G(f.cost_fit) << ".\n\n"
      << "## Parameters\n\nIntervals: 95 %, from the Jacobian at the fit (residuals taken as "
         "independent, so optimistic where the model error is coloured). \"no\": the interval is "
         "wider than "
      << G(100 * kUnidentifiableHalfWidth, 2)
      << " % of the value either side; the "
         "record does not determine it.\n\n"
      << "| parameter | start | fitted | 95 % interval | identifiable |\n|---|---|---|---|---|\n";
  for (const FittedParameter& p : f.parameters) {
    out << "| " << p.name << " | " << G(p.start) << " | " << G(p.value, 6) << " | "
        << G(p.lower95()) << " .. " << G(p.upper95()) << " | "
        << (p.identifiable() ? "yes" : "**no**") << " |\n";
  }
  out << "\n## Correlations\n\n|   |";
  for (const FittedParameter& p : f.parameters) out << " " << p.name << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < f.parameters.size(); ++i) out << "---|";
  out << "\n";
  for (std::size_t i = 0; i < f.parameters.size(); ++i) {
    out << "| " << f.parameters[i].name << " |";
    for (std::size_t j = 0; j < f.parameters.size(); ++j) {
      out << " " << G(f.correlation(static_cast<int>(i), static_cast<int>(j)), 3) << " |";
    }
    out << "\n";
  }
  out << "\n";
  if (f.correlated.empty()) {
    out << "No pair correlated beyond |rho| = " << G(kCorrelatedPair, 2) << ".\n";
  } else {
    out << "Badly identifiable pairs (|rho| > " << G(kCorrelatedPair, 2)
        << ": the record tells only a combination of the two):\n\n";
    for (const auto& [i, j] : f.correlated) {
      out << "- " << f.parameters[i].name << " and " << f.parameters[j].name
          << ": rho = " << G(f.correlation(i, j), 3) << "\n";
    }
  }
  out << "\n## Fit (NRMSE = ||measured - simulated|| / ||measured - mean||)\n\nOn the fitting "
         "record "
      << r.record << ":\n\n";
  NrmseTable(out, f.nrmse_start, f.nrmse_fit);
  if (r.validation) {
    out << "\nOn the validation record " << r.validation->source << ":\n\n";
    NrmseTable(out, r.validation->nrmse_start, r.validation->nrmse_fit);
  } else {
    out << "\nNo validation record (--validate): the fit is judged on the data it was fitted to "
           "only.\n";
  }
  return out.str();
}

nlohmann::json ReportJson(const IdentificationReport& r) {
  nlohmann::json j;
  j["model"] = r.start_model;
  j["record"] = r.record;
  j["signals"] = r.signals;
  j["iterations"] = r.fit.iterations;
  j["replays"] = r.fit.replays;
  j["seconds"] = r.fit.seconds;
  j["termination"] = r.fit.termination;
  j["cost_start"] = r.fit.cost_start;
  j["cost_fit"] = r.fit.cost_fit;
  for (const FittedParameter& p : r.fit.parameters) {
    nlohmann::json q;
    q["name"] = p.name;
    q["start"] = p.start;
    q["value"] = p.value;
    // JSON has no infinity: an unbounded error is null.
    q["std_error"] = std::isfinite(p.std_error) ? nlohmann::json(p.std_error) : nlohmann::json();
    q["identifiable"] = p.identifiable();
    j["parameters"].push_back(q);
  }
  for (int i = 0; i < r.fit.correlation.rows(); ++i) {
    std::vector<double> row(r.fit.correlation.cols());
    for (int k = 0; k < r.fit.correlation.cols(); ++k) row[k] = r.fit.correlation(i, k);
    j["correlation"].push_back(row);
  }
  j["correlated_pairs"] = nlohmann::json::array();
  for (const auto& [a, b] : r.fit.correlated) {
    j["correlated_pairs"].push_back({r.fit.parameters[a].name, r.fit.parameters[b].name});
  }
  auto nrmse = [](const std::vector<double>& v) {
    nlohmann::json o;
    for (std::size_t s = 0; s < v.size(); ++s) o[kFittedSignals[s]] = v[s];
    return o;
  };
  j["fit"]["nrmse_start"] = nrmse(r.fit.nrmse_start);
  j["fit"]["nrmse_fitted"] = nrmse(r.fit.nrmse_fit);
  if (r.validation) {
    j["validation"]["record"] = r.validation->source;
    j["validation"]["nrmse_start"] = nrmse(r.validation->nrmse_start);
    j["validation"]["nrmse_fitted"] = nrmse(r.validation->nrmse_fit);
  }
  return j;
}

void WriteSignalsCsvHeader(std::ostream& out) {
  out << "record,t,u,y,y_start,y_fit,p_a,p_a_start,p_a_fit,p_b,p_b_start,p_b_fit\n";
}

void WriteSignalsCsv(const std::string& which, const Record& r, const Replay& start,
                     const Replay& fit, std::ostream& out) {
  char row[400];
  for (std::size_t k = 0; k < r.size(); ++k) {
    std::snprintf(row, sizeof row, "%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                  which.c_str(), r.t[k], r.u[k], r.y[k], start.y[k], fit.y[k], r.p_a[k],
                  start.p_a[k], fit.p_a[k], r.p_b[k], start.p_b[k], fit.p_b[k]);
    out << row;
  }
}

}  // namespace nhms
