#include "nhms/experiment/open_loop_experiment.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"

namespace nhms {
namespace {

// Shortest text that reads back to the same double: full precision, no noise digits.
void WriteRow(std::ostream& out, double t, const PlantState& s) {
  char line[512];
  char* end = line;
  for (double x : {t, s.y, s.v, s.z, s.x_v, s.w_v, s.p_a, s.p_b, s.f_friction, s.f_hydraulic}) {
    if (end != line) *end++ = ',';
    end = std::to_chars(end, line + sizeof line, x).ptr;
  }
  *end++ = '\n';
  out.write(line, end - line);
}

// MuJoCo steps per control period; InputError unless whole.
long long StepsPerPeriod(double rate_hz, double timestep) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0) {
    throw InputError("control rate must be a positive number of Hz (got " + FormatNumber(rate_hz) +
                     ")");
  }
  const double steps = std::round(1.0 / (rate_hz * timestep));
  if (steps < 1 || std::abs(steps * timestep * rate_hz - 1) > 1e-9) {
    throw InputError("control rate " + FormatNumber(rate_hz) + " Hz: the period " +
                     FormatNumber(1 / rate_hz) + " s is not a whole number of MuJoCo timesteps (" +
                     FormatNumber(timestep) + " s)");
  }
  return static_cast<long long>(steps);
}

}  // namespace

void RunOpenLoopExperiment(Plant& plant, const VoltageSchedule& schedule,
                           const OpenLoopOptions& options, std::ostream& out) {
  const double h = plant.timestep();
  const long long n = StepsPerPeriod(options.rate_hz, h);
  if (!std::isfinite(options.duration_s) || options.duration_s < 0) {
    throw InputError("duration must be >= 0 s (got " + FormatNumber(options.duration_s) + ")");
  }
  const double end = options.duration_s > 0 ? options.duration_s : schedule.last_time();
  const long long periods = static_cast<long long>(std::floor(end * options.rate_hz + 1e-9));
  if (periods < 1) {
    throw InputError(schedule.source() + ": the experiment ends at t=" + FormatNumber(end) +
                     " s, before one control period; add a later row or give a duration");
  }

  // The step at which each row takes effect: the first step at or after its t.
  const std::vector<VoltageSchedule::Row>& rows = schedule.rows();
  std::vector<long long> first_step(rows.size());
  std::transform(rows.begin(), rows.end(), first_step.begin(), [h](const auto& row) {
    return static_cast<long long>(std::ceil(row.t / h - 1e-6));
  });

  out << kOpenLoopHeader << '\n';
  WriteRow(out, 0.0, plant.Truth());
  std::size_t next = 0;  // first row not yet in force
  double u = 0;          // V, before the first row
  for (long long k = 0; k < periods; ++k) {
    long long step = k * n;
    const long long period_end = step + n;
    while (step < period_end) {
      while (next < rows.size() && first_step[next] <= step) u = rows[next++].u;
      const long long chunk_end =
          next < rows.size() ? std::min(period_end, first_step[next]) : period_end;
      plant.AdvanceVoltage(u, static_cast<double>(chunk_end - step) * h);
      step = chunk_end;
    }
    WriteRow(out, static_cast<double>(k + 1) / options.rate_hz, plant.Truth());
  }
  out.flush();
}

}  // namespace nhms
