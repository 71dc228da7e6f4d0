#pragma once
// Shared by the plant tests: variants of models/nhms.xml written to a temporary directory, and
// running the real nhms-sim binary.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "plant/plant.h"

namespace nhms::testing {

// The text of models/nhms.xml.
std::string DefaultModelText();

// `text` with the first `from` replaced by `to`; fails the test if `from` is absent.
std::string Replace(const std::string& text, const std::string& from, const std::string& to);
// `text` with every `from` replaced by `to` (at least one).
std::string ReplaceAll(const std::string& text, const std::string& from, const std::string& to);
// `text` with custom numeric `name` set to `data`.
std::string WithNumeric(const std::string& text, const std::string& name, const std::string& data);

// A fresh directory for one test's files, removed when the test ends.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // Writes `contents` to `name` in the directory, returns the path.
  std::string Write(const std::string& name, const std::string& contents) const;
  std::string Path(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// A plant from model text (written to `dir`).
std::unique_ptr<Plant> PlantFromText(const TempDir& dir, const std::string& text,
                                     const std::string& name = "model.xml");

struct ProgramRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs build/bin/nhms-sim with `args` (shell-quoted here).
ProgramRun RunSim(const std::vector<std::string>& args);

std::string ReadFile(const std::string& path);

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

}  // namespace nhms::testing
