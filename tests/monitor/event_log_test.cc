// LCM event logs: what EventLogWriter writes, LCM's reader reads back event for event; a file that
// is not one whole log is refused with its name and the byte offset.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "nhms/core/errors.h"
#include "nhms/monitor/log_traces.h"
#include "nhms/transport/event_log_reader.h"
#include "nhms/transport/event_log_writer.h"
#include "nhms/transport/messages.h"

namespace nhms {
namespace {

namespace fs = std::filesystem;

struct Event {
  std::int64_t timestamp;
  std::string channel;
  std::vector<std::uint8_t> data;
  std::int64_t offset;
};

class EventLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() /
             ("nhms_event_log_test_" + std::to_string(getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".lcm"))
                .string();
  }
  void TearDown() override { fs::remove(path_); }

  std::vector<Event> ReadAll() {
    std::vector<Event> events;
    ReadEventLog(path_, [&](const LoggedEvent& e) {
      events.push_back({e.timestamp, e.channel, {e.data, e.data + e.size}, e.offset});
    });
    return events;
  }
  // The InputError's message, or "" if none was thrown.
  std::string ReadError() {
    try {
      ReadAll();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::string Bytes() {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void Overwrite(const std::string& bytes) { std::ofstream(path_, std::ios::binary) << bytes; }

  // Two sensor messages and a command, as a logger would see them.
  void WriteThreeEvents() {
    EventLogWriter log(path_);
    log.Write("NHMS_SENSOR", 1000, ToSensorMessage(SensorSample{}, 0));
    log.Write("NHMS_COMMAND", 1500, ToCommandMessage({0.5, 1e5}, sensor_t{}, "pi"));
    log.Write("NHMS_SENSOR", 6000, ToSensorMessage(SensorSample{0.005}, 1));
    EXPECT_EQ(log.events(), 3);
    log.Close();
  }

  std::string path_;
};

TEST_F(EventLogTest, WhatTheWriterWritesLcmsReaderReadsBackEventForEvent) {
  WriteThreeEvents();
  const std::vector<Event> events = ReadAll();
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].channel, "NHMS_SENSOR");
  EXPECT_EQ(events[1].channel, "NHMS_COMMAND");
  EXPECT_EQ(events[2].timestamp, 6000);
  EXPECT_EQ(IdentifyMessageType(events[1].data.data(), static_cast<int>(events[1].data.size())),
            "nhms.command_t");
  sensor_t second{};
  ASSERT_EQ(second.decode(events[2].data.data(), 0, static_cast<int>(events[2].data.size())),
            static_cast<int>(events[2].data.size()));
  EXPECT_EQ(second.seq, 1);
  EXPECT_EQ(second.t, 0.005);
  // Header of 28 bytes, then channel and data: the events lie end to end.
  EXPECT_EQ(events[0].offset, 0);
  EXPECT_EQ(events[1].offset, 28 + 11 + static_cast<std::int64_t>(events[0].data.size()));
  EXPECT_EQ(static_cast<std::int64_t>(Bytes().size()),
            events[2].offset + 28 + 11 + static_cast<std::int64_t>(events[2].data.size()));
}

TEST_F(EventLogTest, EmptyMissingAndGarbageFilesAreRefusedByName) {
  Overwrite("");
  EXPECT_NE(ReadError().find(path_ + ": empty file"), std::string::npos) << ReadError();
  Overwrite("timestamp,channel\n1,NHMS_SENSOR\n");
  EXPECT_NE(ReadError().find(path_ + ": not an LCM log"), std::string::npos) << ReadError();
  fs::remove(path_);
  EXPECT_NE(ReadError().find(path_ + ": cannot read"), std::string::npos) << ReadError();
}

TEST_F(EventLogTest, ALogCutInItsLastEventIsReadToTheEventBefore) {
  WriteThreeEvents();
  const std::vector<Event> events = ReadAll();
  const std::string whole = Bytes();
  const auto last = static_cast<std::size_t>(events[2].offset);
  // Cut in the last event's data, its channel, its header, and after its sync word's first byte.
  for (const std::size_t keep : {whole.size() - 1, last + 30, last + 20, last + 1}) {
    Overwrite(whole.substr(0, keep));
    std::int64_t read = 0;
    const EventLogExtent extent = ReadEventLog(path_, [&](const LoggedEvent&) { ++read; });
    EXPECT_EQ(read, 2) << "kept " << keep;
    EXPECT_EQ(extent.events, 2) << "kept " << keep;
    EXPECT_EQ(extent.intact_bytes, events[2].offset) << "kept " << keep;
    EXPECT_EQ(extent.lost_bytes, static_cast<std::int64_t>(keep - last)) << "kept " << keep;
  }
  Overwrite(whole.substr(0, last));  // cut on the boundary: a whole log of two events
  const EventLogExtent extent = ReadEventLog(path_, [](const LoggedEvent&) {});
  EXPECT_EQ(extent.events, 2);
  EXPECT_EQ(extent.lost_bytes, 0);
}

TEST_F(EventLogTest, ALogCutInItsFirstEventIsRefused) {
  WriteThreeEvents();
  Overwrite(Bytes().substr(0, 30));
  EXPECT_NE(ReadError().find(path_ + ": truncated LCM log: its first event is cut off at byte 30"),
            std::string::npos)
      << ReadError();
}

TEST_F(EventLogTest, BytesBetweenEventsAreRefusedNotSkipped) {
  WriteThreeEvents();
  const std::vector<Event> events = ReadAll();
  std::string bytes = Bytes();
  bytes.insert(static_cast<std::size_t>(events[1].offset), "junk");
  Overwrite(bytes);
  const std::string error = ReadError();
  EXPECT_NE(error.find(path_ + ": corrupt LCM log: byte " + std::to_string(events[1].offset) +
                       " does not start an event"),
            std::string::npos)
      << error;
  // Junk after the last event is no event either.
  WriteThreeEvents();
  Overwrite(Bytes() + "trailing");
  EXPECT_NE(ReadError().find("does not start an event (3 events read before it)"),
            std::string::npos)
      << ReadError();
}

TEST_F(EventLogTest, TheWriterRefusesAPathItCannotCreate) {
  try {
    EventLogWriter log("/nonexistent-dir/run.lcm");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/run.lcm: cannot write LCM log"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(EventLogTest, PeriodsTheRecorderLostAreCounted) {
  {
    EventLogWriter log(path_);
    for (long k = 0; k < 10; ++k) {
      SensorSample sensor;
      sensor.t = 0.005 * k;
      ControllerState state;
      state.t = sensor.t;
      if (k != 4 && k != 5) log.Write("NHMS_SENSOR", k, ToSensorMessage(sensor, k));
      if (k != 7) log.Write("NHMS_CONTROLLER_STATE", k, ToControllerStateMessage(state, k, "pi"));
    }
    log.Close();
  }
  const LogTraces log = ReadLogTraces(path_, ChannelNames());
  ASSERT_EQ(log.traces.size(), 1u);
  EXPECT_EQ(log.traces[0].samples.size(), 7u);
  EXPECT_EQ(log.missing_periods, (std::vector<std::int64_t>{3}));
  EXPECT_EQ(log.unpaired, 3);
}

TEST_F(EventLogTest, ALogWithoutAClosedLoopRunIsRefused) {
  {
    EventLogWriter log(path_);
    log.Write("NHMS_SETPOINT", 1, setpoint_t{});
    log.Write("OTHER", 2, ToSensorMessage(SensorSample{}, 0));
    log.Write("NHMS_SENSOR", 3, ToSensorMessage(SensorSample{}, 0));  // no controller answered
    log.Close();
  }
  try {
    ReadLogTraces(path_, ChannelNames());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find(path_ + ": no nhms closed-loop run in this LCM log (1 "
                                           "messages on NHMS_SENSOR, 0 on NHMS_CONTROLLER_STATE, 3 "
                                           "events in all)"),
        std::string::npos)
        << e.what();
  }
}

TEST_F(EventLogTest, AMessageThatDoesNotDecodeOnAnExperimentChannelIsSkippedAndNamed) {
  {
    EventLogWriter log(path_);
    log.Write("NHMS_SENSOR", 1, ToSensorMessage(SensorSample{}, 0));
    log.Write("NHMS_CONTROLLER_STATE", 2, ToSensorMessage(SensorSample{}, 0));  // wrong type
    log.Close();
  }
  const std::int64_t second = static_cast<std::int64_t>(ReadAll()[1].offset);
  try {
    ReadLogTraces(path_, ChannelNames());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path_ + ": event 1 at byte " + std::to_string(second) +
                                         " on NHMS_CONTROLLER_STATE does not decode as "
                                         "nhms.controller_state_t"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace nhms
