#include "nhms/control/config_overrides.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"

#include "support/read_file.h"

namespace nhms {
namespace {

const std::string kShippedConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";

// The one-line InputError of reading the shipped config with `overrides` ("" if it read).
std::string ErrorOf(const std::vector<std::string>& overrides) {
  try {
    LoadControllerConfig(kShippedConfig, overrides);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

TEST(ConfigOverrides, ChangeTheKeyTheyNameAndNothingElse) {
  const ControllerConfig shipped = LoadControllerConfig(kShippedConfig);
  const ControllerConfig set =
      LoadControllerConfig(kShippedConfig, {"pi.kp=500", "casc.pid.kd=0.25", "pi.ki=7e1"});
  EXPECT_EQ(set.pi.kp, 500);
  EXPECT_EQ(set.pi.ki, 70);
  EXPECT_EQ(set.pressure_pid.kd, 0.25);
  EXPECT_NE(shipped.pi.kp, 500);
  EXPECT_EQ(set.pi.u_max, shipped.pi.u_max);
  EXPECT_EQ(set.pressure_pid.kp, shipped.pressure_pid.kp);
  EXPECT_EQ(set.period, shipped.period);
  EXPECT_EQ(set.setpoint.limit(), shipped.setpoint.limit());
  EXPECT_EQ(set.source, kShippedConfig +
                            " with --set pi.kp=500, --set casc.pid.kd=0.25, "
                            "--set pi.ki=7e1");
  // The later of two on one key wins; a list replaces a list.
  EXPECT_EQ(LoadControllerConfig(kShippedConfig, {"pi.kp=1", "pi.kp=2"}).pi.kp, 2);
  const ControllerConfig boxed = LoadControllerConfig(
      kShippedConfig, {"casc.pressure_gain_estimator.lag_bounds=[-0.002, 0.004]"});
  EXPECT_EQ(boxed.pressure_gain_estimator.lag_box.lower, -0.002);
  EXPECT_EQ(boxed.pressure_gain_estimator.lag_box.upper, 0.004);
  // No overrides: the file as it is, its own source.
  EXPECT_EQ(LoadControllerConfig(kShippedConfig, {}).source, kShippedConfig);
}

TEST(ConfigOverrides, AreCheckedLikeTheFileNamingTheKey) {
  EXPECT_EQ(ErrorOf({"pi.k_p=500"}), "--set pi.k_p=500: key 'pi.k_p' is not a key of " +
                                         kShippedConfig + " (pi has: kp, ki)");
  EXPECT_EQ(ErrorOf({"pi.kp=abc"}), kShippedConfig +
                                        " with --set pi.kp=abc: key 'pi.kp' must be "
                                        "a number (got 'abc')");
  EXPECT_EQ(ErrorOf({"pi.kp=-1"}), kShippedConfig +
                                       " with --set pi.kp=-1: key 'pi.kp' must be "
                                       ">= 0 (got -1)");
  EXPECT_EQ(ErrorOf({"pi=3"}), "--set pi=3: key 'pi' is a section: give one of its keys (kp, ki)");
  EXPECT_EQ(ErrorOf({"pi.kp.gain=3"}),
            "--set pi.kp.gain=3: key 'pi.kp' is a value, it has no "
            "keys");
  EXPECT_NE(ErrorOf({"pi.kp=[1, 2]"}).find("key 'pi.kp' must be a number"), std::string::npos);
  EXPECT_NE(ErrorOf({"pi.kp={a: 1}"}).find("must be a number or a list"), std::string::npos);
  EXPECT_NE(ErrorOf({"control_period"}).find("give KEY=VALUE"), std::string::npos);
  EXPECT_NE(ErrorOf({"=3"}).find("give KEY=VALUE"), std::string::npos);
  EXPECT_NE(ErrorOf({"pi.kp="}).find("give KEY=VALUE"), std::string::npos);
  const std::string unknown_top = ErrorOf({"gains=1"});
  EXPECT_NE(unknown_top.find("key 'gains' is not a key"), std::string::npos) << unknown_top;
  EXPECT_NE(unknown_top.find("the top level has: control_period,"), std::string::npos)
      << unknown_top;
  // The file's own checks across keys see the override.
  EXPECT_NE(ErrorOf({"setpoint.margin=0.06"}).find("must be less than setpoint.stroke"),
            std::string::npos);
  // The first bad one is named, however many there are.
  EXPECT_EQ(ErrorOf({"pi.kp=5", "pi.kq=5"}).rfind("--set pi.kq=5: key 'pi.kq'", 0), 0u);
}

}  // namespace
}  // namespace nhms
