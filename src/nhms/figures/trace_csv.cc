#include "nhms/figures/trace_csv.h"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "nhms/core/controller_state_fields.h"

#include "nhms/core/errors.h"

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
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), std::fclose);
  if (!file) throw InputError(path + ": cannot write CSV: " + std::strerror(errno));
  std::FILE* f = file.get();
  std::string header =
      "controller,transport,ideal_inner_loop,t,y_r,dy_r,ddy_r,y,v,p_a,p_b,p_l,p_l_desired,u,error";
  const ControllerState shape{};  // only its fields' names and kinds are read
  ForEachControllerEstimate(
      [&](const char* name, const char* /*unit*/, const auto& value) {
        header += ColumnsOf(name, value);
      },
      shape);
  std::fputs((header + ",setpoints_refused\n").c_str(), f);
  for (const RunTrace& run : runs) {
    for (const TraceSample& s : run.samples) {
      const SensorSample& m = s.sensor;
      const ControllerState& c = s.controller;
      std::fprintf(f,
                   "%s,%s,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                   "%.17g",
                   run.controller.c_str(), run.transport.c_str(), run.ideal_inner_loop ? 1 : 0, m.t,
                   c.reference.y, c.reference.dy, c.reference.ddy, m.y, m.v, m.p_a, m.p_b,
                   m.load_pressure(), c.p_l_desired, c.u, s.tracking_error());
      ForEachControllerEstimate(
          [&](const char* /*name*/, const char* /*unit*/, const auto& value) {
            WriteValues(f, value);
          },
          c);
      std::fprintf(f, ",%ld\n", c.setpoints_refused);
    }
  }
  if (std::ferror(f)) throw InputError(path + ": write failed");
}

}  // namespace nhms
