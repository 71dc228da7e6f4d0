// nhms-setpoint POSITION_MM: moves the load from a shell while nhms-sim and
// `nhms-ctrl --scenario setpoint` run. Publishes one setpoint_t (position in m) on NHMS_SETPOINT.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>

#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/lcm_url.h"
#include "nhms/transport/messages.h"

namespace {

double ParsePosition(const std::string& text) {
  char* end = nullptr;
  const double mm = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') {
    throw nhms::InputError("POSITION_MM '" + text + "' is not a number (mm)");
  }
  if (!std::isfinite(mm)) throw nhms::InputError("POSITION_MM '" + text + "' is not finite");
  return mm;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-setpoint", [&] {
    std::string position_text;
    std::string lcm_url = nhms::DefaultLcmUrl();
    std::string channel_prefix = nhms::kDefaultChannelPrefix;
    CLI::App app{"nhms-setpoint: a new position for nhms-ctrl --scenario setpoint"};
    app.add_option("POSITION_MM", position_text, "target load position, mm")->required();
    app.add_option("--lcm-url", lcm_url, "LCM provider URL")->capture_default_str();
    app.add_option("--channel-prefix", channel_prefix, "LCM channel prefix")->capture_default_str();
    nhms::ParseCommandLine(app, argc, argv);

    const double position_m = ParsePosition(position_text) / 1000;  // the double nearest the decimal in m
    const nhms::ChannelNames channels(channel_prefix);
    nhms::LcmTransport transport(lcm_url);
    nhms::setpoint_t setpoint{};
    setpoint.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
    setpoint.position = position_m;
    transport.Publish(channels.setpoint, setpoint);
    if (transport.stats().publish_errors > 0) {
      throw nhms::RuntimeFault("publishing on " + channels.setpoint + " (" + lcm_url + ") failed");
    }
    return nhms::kExitOk;
  });
}
