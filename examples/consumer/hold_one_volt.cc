// Holds 1 V on the valve of the nhms cylinder for 1 s and prints the load's position (m) as
// `nhms-sim --open-loop` writes it, the shortest text that reads back to the same double: the same
// as its row t = 1 on the input "t,u / 0,1 / 1,1".
#include <charconv>
#include <cstdio>

#include "nhms/core/program.h"
#include "nhms/plant/plant.h"

int main(int argc, char** argv) {
  // Bad input (a model that does not load) exits 2 with one line, a fault 3 (docs/interfaces.md).
  return nhms::RunProgram("hold_one_volt", [&] {
    const auto plant = nhms::Plant::FromFile(argc > 1 ? argv[1] : NHMS_MODEL);
    plant->AdvanceVoltage(1.0, 1.0);
    char text[32];
    *std::to_chars(text, text + sizeof text - 1, plant->Truth().y).ptr = '\0';
    std::printf("%s\n", text);
    return 0;
  });
}
