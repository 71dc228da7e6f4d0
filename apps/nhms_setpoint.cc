// nhms-setpoint POSITION: moves the load from a shell while nhms-sim and
// `nhms-ctrl --scenario setpoint` run. Publishes one setpoint_t (position in m) on NHMS_SETPOINT
// and waits, bounded, for the answer of whoever follows setpoints (NHMS_SETPOINT_ANSWER): exit 0
// when it was taken, 2 with the reason and the accepted range when it was refused, 3 when no
// answer came.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "nhms/core/decimal_number.h"
#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/program.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/key_options.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/lcm_url.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

namespace {

// A position as typed: a number with a unit, "5mm" or "0.005m"; a bare number is millimetres.
struct TypedPosition {
  double metres = 0;
  std::string said;  // how the messages repeat it: "5 mm (0.005 m)", with a bare number's unit
};

TypedPosition ParsePosition(const std::string& text) {
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  std::string unit = end != nullptr ? end : "";
  unit.erase(0, unit.find_first_not_of(' '));
  if (text.empty() || end == text.c_str() || (!unit.empty() && unit != "mm" && unit != "m")) {
    throw nhms::InputError("POSITION '" + text +
                           "' is not a number with a unit (e.g. 5mm, "
                           "0.005m; a bare number is millimetres)");
  }
  if (!std::isfinite(number)) throw nhms::InputError("POSITION '" + text + "' is not finite");
  // strtod also reads "0x10" and leading blanks; a position is typed in decimal.
  double decimal = 0;
  if (!nhms::ParseDecimalNumber(text.substr(0, end - text.c_str()), &decimal)) {
    throw nhms::InputError("POSITION '" + text +
                           "' is not a number with a unit (e.g. 5mm, "
                           "0.005m; a bare number is millimetres)");
  }
  TypedPosition p;
  // Millimetres divided, not multiplied by 1e-3: the double nearest the decimal in m.
  p.metres = unit == "m" ? number : number / 1000;
  const std::string mm = nhms::FormatNumber(unit == "m" ? number * 1000 : number);
  p.said = mm + " mm (" + nhms::FormatNumber(p.metres) + " m" +
           (unit.empty() ? "; a bare number is millimetres)" : ")");
  return p;
}

std::string RangeOf(const nhms::setpoint_answer_t& answer) {
  const std::string mm = nhms::FormatNumber(answer.limit * 1000);
  return "it takes -" + mm + " mm to " + mm +
         " mm (|position| <= " + nhms::FormatNumber(answer.limit) + " m)";
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-setpoint", [&] {
    std::string position_text;
    std::string lcm_url = nhms::DefaultLcmUrl();
    std::string channel_prefix = nhms::kDefaultChannelPrefix;
    double wait_s = 1;
    CLI::App app{"nhms-setpoint: a new position for nhms-ctrl --scenario setpoint"};
    app.add_option("POSITION", position_text,
                   "target load position with its unit: 5mm, 0.005m (a bare number is mm)")
        ->required();
    app.add_option("--lcm-url", lcm_url, "LCM provider URL")->capture_default_str();
    app.add_option("--channel-prefix", channel_prefix, "LCM channel prefix")->capture_default_str();
    nhms::KeyFlags key_flags;
    nhms::AddKeyFlags(app, key_flags);
    app.add_option("--wait", wait_s,
                   "s to wait for the answer of whoever follows setpoints (exit 3 without one)")
        ->capture_default_str();
    nhms::ParseCommandLine(app, argc, argv);
    nhms::RequireFlagValue("--wait", wait_s, wait_s > 0 && wait_s <= 60, "> 0 and <= 60 s");

    const TypedPosition position = ParsePosition(position_text);
    const nhms::ChannelNames channels(channel_prefix);
    const nhms::MessageKeyChoice key = nhms::ChooseMessageKey(key_flags, "nhms-setpoint");
    nhms::LcmTransport transport(lcm_url);
    nhms::ApplyMessageKey(key, transport);
    nhms::setpoint_t setpoint{};
    setpoint.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
    setpoint.position = position.metres;
    // Subscribed before the setpoint leaves: the answer comes within the follower's handling.
    std::optional<nhms::setpoint_answer_t> answer;
    nhms::Subscription<nhms::setpoint_answer_t> answers(transport, channels.setpoint_answer,
                                                        [&](const nhms::setpoint_answer_t& a) {
                                                          if (a.utime == setpoint.utime && !answer)
                                                            answer = a;
                                                        });
    transport.Publish(channels.setpoint, setpoint);
    if (transport.stats().publish_errors > 0) {
      throw nhms::RuntimeFault("publishing on " + channels.setpoint + " (" + lcm_url + ") failed");
    }
    transport.HandleUntil([&] { return answer.has_value(); },
                          std::chrono::milliseconds(std::llround(wait_s * 1000)));
    if (!answer) {
      throw nhms::RuntimeFault(
          "no answer to " + position.said + " on " + channels.setpoint_answer + " within " +
          nhms::FormatNumber(wait_s) + " s: nothing follows setpoints on " + lcm_url +
          " with prefix " + channel_prefix +
          " (start nhms-ctrl --scenario setpoint, or "
          "nhms-sim --scenario setpoint, on the same --lcm-url and --channel-prefix, with the "
          "same key)");
    }
    if (!answer->taken) {
      throw nhms::InputError(position.said + " refused by " + answer->answered_by + ": " +
                             answer->refusal + "; " + RangeOf(*answer));
    }
    std::printf("nhms-setpoint: %s taken by %s\n", position.said.c_str(),
                answer->answered_by.c_str());
    return nhms::kExitOk;
  });
}
