#pragma once
// Fits named parameters of a model to a record by simulation-error minimisation
// (docs/identification.md): Ceres' Levenberg-Marquardt on the residuals of ReplayRecord, each
// parameter scaled by its start (theta = value / start, so all are of order 1) and bounded, the
// Jacobian by forward differences, one replay of the plant per evaluation. The residual of a
// signal is (measured - simulated) / ||measured - mean||, so the cost is the sum of the squared
// NRMSEs of y, p_A and p_B.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "nhms/identification/record.h"

namespace nhms {

// A 95 % interval wider than this share of the value either side: the record does not determine
// the parameter (docs/identification.md, "What a record can tell").
inline constexpr double kUnidentifiableHalfWidth = 0.5;
// |correlation| above this: the two move together in the fit, the record tells only a mix.
inline constexpr double kCorrelatedPair = 0.9;

struct FitOptions {
  std::vector<std::string> names;  // custom numerics of the model, mass, stiffness, damping
  double lower_factor = 0.2;       // bounds: value within [lower, upper] x start
  double upper_factor = 5;
  int max_iterations = 40;
  // The signals compared (kFittedSignals' order: y, p_A, p_B): a rig without pressure transducers
  // fits on y alone.
  bool use_signal[3] = {true, true, true};
  // After each iteration: its number, the cost, the parameter values (SI, in names' order).
  std::function<void(int iteration, double cost, const std::vector<double>& values)> on_iteration;
};

struct FittedParameter {
  std::string name;
  double start = 0;      // the start model's value, SI
  double value = 0;      // fitted, SI
  double std_error = 0;  // from the Jacobian, SI; inf where the record holds nothing of it
  double lower95() const { return value - 1.96 * std_error; }
  double upper95() const { return value + 1.96 * std_error; }
  bool identifiable() const {
    return 1.96 * std_error <= kUnidentifiableHalfWidth * std::abs(value);
  }
};

struct FitResult {
  std::vector<FittedParameter> parameters;
  Eigen::MatrixXd correlation;                  // parameters x parameters
  std::vector<std::pair<int, int>> correlated;  // index pairs with |rho| > kCorrelatedPair
  std::vector<double> nrmse_start, nrmse_fit;   // per signal (replay.h kFittedSignals)
  double cost_start = 0, cost_fit = 0;          // sum of squared NRMSEs
  int iterations = 0;
  int replays = 0;          // plant replays the fit ran
  double seconds = 0;       // wall time of the fit
  std::string termination;  // Ceres' word for why it stopped
};

// InputError for a name the model does not have, a start value of 0 (nothing to scale by), a
// name given twice, or bounds that do not bracket 1; from ReplayRecord for a model it refuses.
FitResult FitModel(const std::string& model_path, const Record& record, const FitOptions& options);

}  // namespace nhms
