#pragma once
// Optional sensor imperfections (docs/model.md, Sensors): Gaussian noise, then quantisation, per
// sensor; off by default and seeded so runs repeat. Read from the model's custom numerics
// (sensor_*) with the other plant parameters; Plant::SetSensorNoise replaces them.

namespace nhms {

struct SensorNoise {
  double position_std = 0, velocity_std = 0, pressure_std = 0;              // m, m/s, Pa
  double position_quantum = 0, velocity_quantum = 0, pressure_quantum = 0;  // same; 0 = none
  unsigned seed = 1;
};

}  // namespace nhms
