#include "nhms/transport/channel_names.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

TEST(ChannelNamesTest, DefaultPrefixGivesTheChannelsOfInterfacesMd) {
  const ChannelNames channels;
  EXPECT_EQ(channels.all(),
            (std::vector<std::string>{"NHMS_SENSOR", "NHMS_COMMAND", "NHMS_CONTROLLER_STATE",
                                      "NHMS_PLANT_STATE", "NHMS_SIM_STATUS", "NHMS_SETPOINT",
                                      "NHMS_SETPOINT_ANSWER", "NHMS_REFERENCE"}));
}

TEST(ChannelNamesTest, PrefixIsConfigurable) {
  const ChannelNames channels("RIG2_");
  EXPECT_EQ(channels.sensor, "RIG2_SENSOR");
  EXPECT_EQ(channels.setpoint, "RIG2_SETPOINT");
  EXPECT_EQ(ChannelNames("").command, "COMMAND");
}

TEST(ChannelNamesTest, RefusesPrefixesLcmCannotCarryOrRegexesWouldMangle) {
  EXPECT_THROW(ChannelNames("a b"), InputError);
  EXPECT_THROW(ChannelNames("NHMS.*"), InputError);
  EXPECT_NO_THROW(ChannelNames(std::string(47, 'P')));  // + CONTROLLER_STATE = 63
  EXPECT_THROW(ChannelNames(std::string(48, 'P')), InputError);
}

}  // namespace
}  // namespace nhms
