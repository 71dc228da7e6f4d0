#include "nhms/identification/fit.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include <ceres/ceres.h>

#include "nhms/core/errors.h"
#include "nhms/identification/replay.h"
#include "nhms/plant/plant.h"

namespace nhms {
namespace {

// The plant's per-signal scale: the measured signal's spread, so that residuals are shares of it.
struct Scales {
  double s[3];
};

Scales SpreadOf(const Record& r) {
  const std::vector<double>* m[] = {&r.y, &r.p_a, &r.p_b};
  Scales out{};
  for (int i = 0; i < 3; ++i) {
    double mean = 0;
    for (double x : *m[i]) mean += x;
    mean /= static_cast<double>(m[i]->size());
    double spread = 0;
    for (double x : *m[i]) spread += (x - mean) * (x - mean);
    if (!(spread > 0))
      throw InputError(r.source + ": signal " + kFittedSignals[i] + " is constant");
    out.s[i] = std::sqrt(spread);
  }
  return out;
}

struct SimulationError {
  const std::string* model_path;
  const Record* record;
  const std::vector<std::string>* names;
  const std::vector<double>* start;
  Scales scales;
  const bool* use_signal;
  int* replays;

  PlantOverrides Values(const double* theta) const {
    PlantOverrides values;
    for (std::size_t i = 0; i < names->size(); ++i) {
      values.push_back({(*names)[i], ParameterOverride::Kind::kValue, theta[i] * (*start)[i]});
    }
    return values;
  }

  bool operator()(double const* const* parameters, double* residuals) const {
    ++*replays;
    Replay replay;
    try {
      replay = ReplayRecord(*model_path, Values(parameters[0]), *record);
    } catch (const InputError&) {  // a value the model refuses: Ceres steps back
      return false;
    } catch (const RuntimeFault&) {  // the plant diverged with these values
      return false;
    }
    const std::size_t n = record->size();
    const std::vector<double>* m[] = {&record->y, &record->p_a, &record->p_b};
    const std::vector<double>* s[] = {&replay.y, &replay.p_a, &replay.p_b};
    std::size_t at = 0;
    for (int sig = 0; sig < 3; ++sig) {
      if (!use_signal[sig]) continue;
      for (std::size_t k = 0; k < n; ++k) {
        residuals[at++] = ((*m[sig])[k] - (*s[sig])[k]) / scales.s[sig];
      }
    }
    return true;
  }
};

class Progress : public ceres::IterationCallback {
 public:
  Progress(const FitOptions& options, const std::vector<double>& theta,
           const std::vector<double>& start)
      : options_(options), theta_(theta), start_(start) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (options_.on_iteration) {
      std::vector<double> values(theta_.size());
      for (std::size_t i = 0; i < theta_.size(); ++i) values[i] = theta_[i] * start_[i];
      options_.on_iteration(summary.iteration, 2 * summary.cost, values);
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const FitOptions& options_;
  const std::vector<double>& theta_;
  const std::vector<double>& start_;
};

}  // namespace

FitResult FitModel(const std::string& model_path, const Record& record, const FitOptions& options) {
  if (options.names.empty()) throw InputError("--fit: name at least one parameter");
  if (!(options.lower_factor > 0 && options.lower_factor < 1 && options.upper_factor > 1)) {
    throw InputError("--bounds: the factors must bracket 1 (0 < lower < 1 < upper)");
  }
  std::set<std::string> seen;
  std::vector<double> start;
  {
    const auto plant = Plant::FromFile(model_path);
    if (plant->cylinders() != 1) {
      throw InputError(model_path + ": fits one cylinder; the model has " +
                       std::to_string(plant->cylinders()));
    }
    for (const std::string& name : options.names) {
      if (!seen.insert(name).second) throw InputError("--fit: " + name + " is named twice");
      const double value = ModelParameter(plant->model(), name, model_path);
      if (!(value != 0)) {
        throw InputError("--fit " + name + ": its start in " + model_path +
                         " is 0; the fit scales by the start, give a non-zero one");
      }
      start.push_back(value);
    }
  }
  const auto clock_start = std::chrono::steady_clock::now();
  FitResult result;
  const Scales scales = SpreadOf(record);
  const std::size_t p = options.names.size();
  int signals = 0;
  for (bool used : options.use_signal) signals += used ? 1 : 0;
  if (signals == 0) throw InputError("--signals: name at least one of y, p_a, p_b");
  const int residuals = static_cast<int>(signals * record.size());

  auto* functor = new SimulationError{
      &model_path, &record, &options.names, &start, scales, options.use_signal, &result.replays};
  ceres::NumericDiffOptions diff;
  diff.relative_step_size = 1e-5;
  auto* cost = new ceres::DynamicNumericDiffCostFunction<SimulationError, ceres::FORWARD>(
      functor, ceres::TAKE_OWNERSHIP, diff);
  cost->AddParameterBlock(static_cast<int>(p));
  cost->SetNumResiduals(residuals);

  std::vector<double> theta(p, 1.0);
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, theta.data());
  for (std::size_t i = 0; i < p; ++i) {
    // A negative start scales a negative range: the bounds stay on theta.
    problem.SetParameterLowerBound(theta.data(), static_cast<int>(i), options.lower_factor);
    problem.SetParameterUpperBound(theta.data(), static_cast<int>(i), options.upper_factor);
  }
  {
    std::vector<double> r(residuals);
    const double* blocks[] = {theta.data()};
    if (!(*functor)(blocks, r.data())) {
      // The start itself: the model's own refusal or fault, with its message.
      ReplayRecord(model_path, functor->Values(theta.data()), record);
    }
    result.nrmse_start =
        Nrmse(record, ReplayRecord(model_path, functor->Values(theta.data()), record));
  }

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-10;
  solver.parameter_tolerance = 1e-9;
  solver.gradient_tolerance = 1e-14;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  Progress progress(options, theta, start);
  solver.callbacks.push_back(&progress);
  solver.update_state_every_iteration = true;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw RuntimeFault("the fit failed: " + summary.message);
  }
  result.iterations = static_cast<int>(summary.iterations.size()) - 1;
  result.cost_start = 2 * summary.initial_cost;
  result.cost_fit = 2 * summary.final_cost;
  result.termination = ceres::TerminationTypeToString(summary.termination_type);

  // Confidence from the Jacobian at the fit: cov = s^2 (J'J)^-1, s^2 the residuals' variance.
  // The pseudo-inverse gives a direction the record does not see an infinite variance.
  ceres::CRSMatrix crs;
  double final_cost = 0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &final_cost, nullptr, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int at = crs.rows[row]; at < crs.rows[row + 1]; ++at)
      J(row, crs.cols[at]) = crs.values[at];
  }
  const double dof = std::max(1.0, static_cast<double>(residuals) - static_cast<double>(p));
  const double variance = 2 * final_cost / dof;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double tiny = sv.size() > 0 ? sv(0) * 1e-12 : 0;
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(static_cast<int>(p), static_cast<int>(p));
  bool singular = false;
  for (int i = 0; i < sv.size(); ++i) {
    if (sv(i) <= tiny) {
      singular = true;
      continue;
    }
    cov += svd.matrixV().col(i) * svd.matrixV().col(i).transpose() / (sv(i) * sv(i));
  }
  cov *= variance;
  for (std::size_t i = 0; i < p; ++i) {
    FittedParameter fp;
    fp.name = options.names[i];
    fp.start = start[i];
    fp.value = theta[i] * start[i];
    fp.std_error = std::sqrt(cov(i, i)) * std::abs(start[i]);
    // A null direction of J that touches this parameter: nothing in the record determines it.
    if (singular) {
      for (int k = 0; k < sv.size(); ++k) {
        if (sv(k) <= tiny && std::abs(svd.matrixV()(i, k)) > 1e-6) {
          fp.std_error = std::numeric_limits<double>::infinity();
        }
      }
    }
    result.parameters.push_back(fp);
  }
  result.correlation = Eigen::MatrixXd::Identity(static_cast<int>(p), static_cast<int>(p));
  for (std::size_t i = 0; i < p; ++i) {
    for (std::size_t j = 0; j < p; ++j) {
      if (i == j) continue;
      const double d = std::sqrt(cov(i, i) * cov(j, j));
      result.correlation(i, j) = d > 0 ? cov(i, j) / d : 0;
      if (j > i && std::abs(result.correlation(i, j)) > kCorrelatedPair) {
        result.correlated.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  PlantOverrides fitted;
  for (const FittedParameter& fp : result.parameters) {
    fitted.push_back({fp.name, ParameterOverride::Kind::kValue, fp.value});
  }
  result.nrmse_fit = Nrmse(record, ReplayRecord(model_path, fitted, record));
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return result;
}

}  // namespace nhms
