#include "nhms/experiment/open_loop_experiment.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/plant_state_fields.h"
#include "nhms/core/whole_steps.h"
#include "nhms/plant/model_names.h"

namespace nhms {
namespace {

// Shortest text that reads back to the same double: full precision, no noise digits. Every
// cylinder's states after t.
void WriteRow(std::ostream& out, double t, const Plant& plant) {
  char line[512];
  char* end = std::to_chars(line, line + sizeof line, t).ptr;
  for (int c = 0; c < plant.cylinders(); ++c) {
    const PlantState s = plant.Truth(c);
    ForEachPlantStateQuantity(
        [&](const char* /*name*/, double x) {
          *end++ = ',';
          end = std::to_chars(end, line + sizeof line, x).ptr;
        },
        s);
    out.write(line, end - line);
    end = line;
  }
  out.put('\n');
}

}  // namespace

long long CheckOpenLoopOptions(const Plant& plant, const OpenLoopOptions& options) {
  if (!std::isfinite(options.rate_hz) || options.rate_hz <= 0) {
    throw InputError("control rate must be a positive number of Hz (got " +
                     FormatNumber(options.rate_hz) + ")");
  }
  if (!std::isfinite(options.duration_s) || options.duration_s < 0 ||
      options.duration_s > kMaxScheduleTimeS) {
    throw InputError("duration must be >= 0 s and <= " + FormatNumber(kMaxScheduleTimeS) +
                     " s (got " + FormatNumber(options.duration_s) + ")");
  }
  return RequireWholeTimesteps("control rate " + FormatNumber(options.rate_hz) + " Hz: the period",
                               1 / options.rate_hz, plant.timestep(), plant.source());
}

std::vector<std::string> VoltageColumns(const Plant& plant) {
  if (plant.cylinders() == 1) return {kSingleVoltageColumn};
  std::vector<std::string> columns;
  for (int c = 0; c < plant.cylinders(); ++c) columns.push_back(plant.cylinder_name(c));
  return columns;
}

std::string OpenLoopHeader(const Plant& plant) {
  std::string header = "t";
  const PlantState shape{};  // only its fields' names are read
  for (int c = 0; c < plant.cylinders(); ++c) {
    ForEachPlantStateQuantity(
        [&](const char* column, double /*value*/) {
          header +=
              "," + (plant.cylinders() == 1 ? column : PartName(plant.cylinder_name(c), column));
        },
        shape);
  }
  return header;
}

void RunOpenLoopExperiment(Plant& plant, const VoltageSchedule& schedule,
                           const OpenLoopOptions& options, std::ostream& out) {
  const double h = plant.timestep();
  const long long n = CheckOpenLoopOptions(plant, options);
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

  if (schedule.VoltageAt(0).size() != static_cast<std::size_t>(plant.cylinders())) {
    throw InputError(schedule.source() + ": " + std::to_string(schedule.VoltageAt(0).size()) +
                     " voltage columns for " + std::to_string(plant.cylinders()) + " cylinders");
  }
  out << OpenLoopHeader(plant) << '\n';
  WriteRow(out, 0.0, plant);
  std::size_t next = 0;                                    // first row not yet in force
  const std::vector<double>* u = &schedule.VoltageAt(-1);  // V, 0 before the first row
  for (long long k = 0; k < periods; ++k) {
    long long step = k * n;
    const long long period_end = step + n;
    while (step < period_end) {
      while (next < rows.size() && first_step[next] <= step) u = &rows[next++].u;
      const long long chunk_end =
          next < rows.size() ? std::min(period_end, first_step[next]) : period_end;
      plant.AdvanceVoltages(*u, static_cast<double>(chunk_end - step) * h);
      step = chunk_end;
    }
    WriteRow(out, static_cast<double>(k + 1) / options.rate_hz, plant);
  }
  out.flush();
}

}  // namespace nhms
