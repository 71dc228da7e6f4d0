#include "nhms/analysis/paper_operating_points.h"

#include <cmath>

#include "nhms/experiment/closed_loop.h"
#include "nhms/nodes/control_node.h"
#include "nhms/transport/decode_exactly.h"
#include "nhms/transport/messages.h"

namespace nhms {
namespace {

constexpr double kPaperDurationS = 12;  // docs/control.md "Scenarios"
constexpr double kSineEndS = 3;         // the 5 Hz sine is 0 <= t < 3 s
const char* const kPointNames[4] = {"rest", "sine peak v", "peak velocity", "peak pressure"};

}  // namespace

std::vector<PaperSample> PaperOperatingSamples(Plant& plant, const ControllerConfig& config) {
  const auto node = MakeControlNode("casc-lugre", kPaperScenario, config);
  std::vector<PaperSample> picked(4);
  ClosedLoopOptions options;
  options.duration_s = kPaperDurationS;
  options.on_message = [&](const RawMessage& message, double) {
    plant_state_t plant{};
    if (message.channel != options.channels.plant_state ||
        !DecodeExactly(plant, message.data, message.size)) {
      return;
    }
    const PaperSample s{plant.t, plant.y, plant.v, plant.p_a - plant.p_b};
    if (plant.seq == 0) picked[0] = s;
    if (s.t < kSineEndS && std::abs(s.v) > std::abs(picked[1].v)) picked[1] = s;
    if (std::abs(s.v) > std::abs(picked[2].v)) picked[2] = s;
    if (std::abs(s.p_l) > std::abs(picked[3].p_l)) picked[3] = s;
  };
  RunClosedLoop(plant, *node, options);
  return picked;
}

std::vector<PressureOperatingPoint> TrimAll(const PlantParameters& plant,
                                            const std::vector<PaperSample>& samples) {
  std::vector<PressureOperatingPoint> points;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    points.push_back(
        TrimPressureLoop(plant, kPointNames[i], samples[i].y, samples[i].v, samples[i].p_l));
  }
  return points;
}

}  // namespace nhms
