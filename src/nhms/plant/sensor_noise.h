#pragma once
// Optional sensor imperfections (docs/model.md, Sensors): Gaussian noise, then quantisation, per
// sensor; off by default and seeded so runs repeat. Read from the model's custom numerics
// (sensor_*) with the other plant parameters; Plant::SetSensorNoise replaces them.

#include <optional>

namespace nhms {

struct SensorNoise {
  double position_std = 0, velocity_std = 0, pressure_std = 0;              // m, m/s, Pa
  double position_quantum = 0, velocity_quantum = 0, pressure_quantum = 0;  // same; 0 = none
  unsigned seed = 1;
};

// A noise figure beyond the scale of what it measures: a position error up to the stroke, a
// velocity one up to the stroke per 10 ms, a pressure one up to the supply pressure. Beyond, the
// readings are noise alone (and 1e308 overflows the controllers' arithmetic).
struct NoiseBeyondScale {
  const char* name;  // "position_std", ..., the model's numeric without its "sensor_"
  double value, limit;
  const char* of;  // what the limit is: "the stroke", ...
};

// The first figure of `noise` beyond its scale, none if every one is within.
std::optional<NoiseBeyondScale> FirstNoiseBeyondScale(const SensorNoise& noise, double stroke_m,
                                                      double supply_pressure_pa);

}  // namespace nhms
