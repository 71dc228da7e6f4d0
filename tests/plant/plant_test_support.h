#pragma once
// Shared by the plant tests: plants built from model text, run open loop.

#include <memory>
#include <string>
#include <vector>

#include "nhms/plant/plant.h"

#include "support/temp_dir.h"

namespace nhms::test {

// A plant from model text (written to `dir`).
std::unique_ptr<Plant> PlantFromText(const test::TempDir& dir, const std::string& text,
                                     const std::string& name = "model.xml");

// Holds u over each control period of `period` s, u_k = voltage(t_k); the Truth() after each.
template <typename Voltage>
std::vector<PlantState> RunOpenLoop(Plant& plant, double period, int periods, Voltage voltage) {
  std::vector<PlantState> states;
  states.reserve(periods);
  for (int k = 0; k < periods; ++k) {
    plant.AdvanceVoltage(voltage(k * period), period);
    states.push_back(plant.Truth());
  }
  return states;
}

}  // namespace nhms::test
