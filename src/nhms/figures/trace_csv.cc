#include "nhms/figures/trace_csv.h"

#include <array>
#include <cstdio>
#include <string>

#include "nhms/core/controller_state_fields.h"
#include "nhms/core/output_file.h"
#include "nhms/core/sensor_fields.h"

namespace nhms {

namespace {

// A value's columns: one for a double, NAME_0, NAME_1, ... for an array.
std::string ColumnsOf(const char* name, double) { return std::string(",") + name; }
template <std::size_t N>
std::string ColumnsOf(const char* name, const std::array<double, N>&) {
  std::string columns;
  for (std::size_t i = 0; i < N; ++i) columns += std::string(",") + name + "_" + std::to_string(i);
  return columns;
}

void WriteValues(std::FILE* f, double x) { std::fprintf(f, ",%.17g", x); }
template <std::size_t N>
void WriteValues(std::FILE* f, const std::array<double, N>& xs) {
  for (const double x : xs) WriteValues(f, x);
}

}  // namespace

void WriteTraceCsv(const std::string& path, const std::vector<RunTrace>& runs) {
  OutputFile file(path);
  std::FILE* f = file.stream();
  std::string header = "controller,transport,ideal_inner_loop,t,y_r,dy_r,ddy_r";
  const SensorSample sensor_shape{};  // only its fields' names are read
  ForEachSensorQuantity([&](const char* name, double /*value*/) { header += ColumnsOf(name, 0.0); },
                        sensor_shape);
  header += ",p_l,p_l_desired,u,error";
  const ControllerState shape{};  // only its fields' names and kinds are read
  ForEachControllerEstimate([&](const char* name, const char* /*unit*/,
                                const auto& value) { header += ColumnsOf(name, value); },
                            shape);
  std::fputs((header + ",setpoints_refused\n").c_str(), f);
  for (const RunTrace& run : runs) {
    for (const TraceSample& s : run.samples) {
      const SensorSample& m = s.sensor;
      const ControllerState& c = s.controller;
      std::fprintf(f, "%s,%s,%d,%.17g,%.17g,%.17g,%.17g", run.controller.c_str(),
                   run.transport.c_str(), run.ideal_inner_loop ? 1 : 0, m.t, c.reference.y,
                   c.reference.dy, c.reference.ddy);
      ForEachSensorQuantity([&](const char* /*name*/, double x) { WriteValues(f, x); }, m);
      std::fprintf(f, ",%.17g,%.17g,%.17g,%.17g", m.load_pressure(), c.p_l_desired, c.u,
                   s.tracking_error());
      ForEachControllerEstimate([&](const char* /*name*/, const char* /*unit*/,
                                    const auto& value) { WriteValues(f, value); },
                                c);
      std::fprintf(f, ",%ld\n", c.setpoints_refused);
    }
  }
  file.Commit();
}

}  // namespace nhms
