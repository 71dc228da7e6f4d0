#include "plant_test_support.h"

namespace nhms::test {

std::unique_ptr<Plant> PlantFromText(const test::TempDir& dir, const std::string& text,
                                     const std::string& name) {
  return Plant::FromFile(dir.Write(name, text));
}

}  // namespace nhms::test
