// The nhms LCM types survive encode/decode bit for bit, and the conversions from the plant's and
// controller's structs carry every field exactly.
#include "nhms/transport/messages.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/control/controller.h"
#include "nhms/control/trajectory.h"
#include "nhms/plant/plant.h"
#include "nhms/transport/decode_exactly.h"

#include "support/encode.h"

namespace nhms {
namespace {

// Doubles that a lossy path (float, text, rounding) would change.
constexpr double kThird = 1.0 / 3.0;
const double kTiny = std::numeric_limits<double>::denorm_min();
const double kNextAfterOne = std::nextafter(1.0, 2.0);

std::uint64_t Bits(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

#define EXPECT_SAME_DOUBLE(a, b) \
  EXPECT_EQ(Bits(a), Bits(b)) << #a " = " << (a) << ", " #b " = " << (b)

using test::Encode;

// Decodes what `message` encodes to, and checks the decoded message encodes to the same bytes:
// then every field, arrays and strings included, made the trip.
template <class Msg>
Msg RoundTrip(const Msg& message) {
  const std::vector<std::uint8_t> bytes = Encode(message);
  Msg decoded{};
  EXPECT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  EXPECT_EQ(Encode(decoded), bytes);
  return decoded;
}

TEST(MessagesTest, SensorRoundTripIsExact) {
  sensor_t m{};
  m.utime = 1234567;
  m.seq = 246;
  m.t = 1.2345670000000001;
  m.y = kThird;
  m.v = -kTiny;
  m.p_a = 6.9e6 * kNextAfterOne;
  m.p_b = -0.0;
  const sensor_t d = RoundTrip(m);
  EXPECT_EQ(d.utime, m.utime);
  EXPECT_EQ(d.seq, m.seq);
  EXPECT_SAME_DOUBLE(d.t, m.t);
  EXPECT_SAME_DOUBLE(d.y, m.y);
  EXPECT_SAME_DOUBLE(d.v, m.v);
  EXPECT_SAME_DOUBLE(d.p_a, m.p_a);
  EXPECT_SAME_DOUBLE(d.p_b, m.p_b);
}

TEST(MessagesTest, CommandRoundTripKeepsNonFiniteValuesForTheSimToRefuse) {
  command_t m{};
  m.utime = 5000;
  m.seq = 1;
  m.u = std::numeric_limits<double>::quiet_NaN();
  m.p_l_desired = -std::numeric_limits<double>::infinity();
  m.controller = "casc-lugre";
  const command_t d = RoundTrip(m);
  EXPECT_EQ(d.utime, 5000);
  EXPECT_EQ(d.seq, 1);
  EXPECT_TRUE(std::isnan(d.u));
  EXPECT_SAME_DOUBLE(d.p_l_desired, m.p_l_desired);
  EXPECT_EQ(d.controller, "casc-lugre");
}

TEST(MessagesTest, ControllerStateRoundTripIsExact) {
  controller_state_t m{};
  m.utime = 9000000;
  m.seq = 1800;
  m.t = 9.0;
  m.controller = "pi";
  const double values[] = {kThird, -kThird, kTiny, kNextAfterOne, 1e-300, -1e300, 0.1,
                           0.2,    0.3,     0.4,   0.5,           0.6,    0.7};
  double* fields[] = {&m.y_r,          &m.dy_r,         &m.ddy_r,      &m.z1,        &m.z2,
                      &m.theta_hat[0], &m.theta_hat[1], &m.rho_hat,    &m.beta0_hat, &m.beta1_hat,
                      &m.zf0_hat,      &m.zf1_hat,      &m.p_l_desired};
  for (std::size_t i = 0; i < std::size(fields); ++i) *fields[i] = values[i];
  m.u = -10.0 * kThird;
  m.setpoints_refused = 7;
  const controller_state_t d = RoundTrip(m);
  EXPECT_EQ(d.setpoints_refused, 7);
  EXPECT_EQ(d.seq, 1800);
  EXPECT_EQ(d.controller, "pi");
  EXPECT_SAME_DOUBLE(d.theta_hat[0], m.theta_hat[0]);
  EXPECT_SAME_DOUBLE(d.theta_hat[1], m.theta_hat[1]);
  EXPECT_SAME_DOUBLE(d.zf1_hat, m.zf1_hat);
  EXPECT_SAME_DOUBLE(d.u, m.u);
}

TEST(MessagesTest, PlantStateRoundTripIsExact) {
  plant_state_t m{};
  m.utime = 12000000;
  m.seq = 2400;
  m.t = 12.000000000000002;
  m.y = 0.01 * kThird;
  m.v = -kTiny;
  m.z = 1e-7 * kNextAfterOne;
  m.x_v = -1.0;
  m.w_v = 123.456;
  m.p_a = 3.45e6;
  m.p_b = 3.45e6 * kNextAfterOne;
  m.f_friction = -12.5;
  m.f_hydraulic = 4321.0 * kThird;
  const plant_state_t d = RoundTrip(m);
  EXPECT_SAME_DOUBLE(d.t, m.t);
  EXPECT_SAME_DOUBLE(d.z, m.z);
  EXPECT_SAME_DOUBLE(d.p_b, m.p_b);
  EXPECT_SAME_DOUBLE(d.f_hydraulic, m.f_hydraulic);
}

// A handler that decodes into a fresh message and reads its doubles straight away, with the
// whole decode inlined into it (as GCC inlines it at -O3, here and in any handler): LCM
// 1.3.1 writes each decoded double through an int64_t pointer, and under strict aliasing GCC 12
// -O3 reads the doubles back as the zeros they were initialised to (utime and seq right).
// nhms_lcm_types compiles its users with -fno-strict-aliasing (cmake/LCM.cmake).
std::array<double, 2> TimeAndPositionOf(const std::uint8_t* data, int size) {
  plant_state_t state{};
  if (!DecodeExactly(state, data, size)) return {-1, -1};
  return {state.t, state.y};
}

TEST(MessagesTest, DoublesDecodedIntoAFreshMessageAreTheEncodedOnes) {
  plant_state_t m{};
  m.seq = 1;
  m.t = 0.005;
  m.y = kThird;
  const std::vector<std::uint8_t> bytes = Encode(m);
  EXPECT_EQ(TimeAndPositionOf(bytes.data(), static_cast<int>(bytes.size())),
            (std::array<double, 2>{0.005, kThird}));
}

TEST(MessagesTest, SimStatusRoundTripIsExact) {
  sim_status_t m{};
  m.utime = 3000000;
  m.mode = "realtime";
  std::int64_t* counts[] = {&m.steps,
                            &m.sensors_sent,
                            &m.sensor_repeats,
                            &m.commands_received,
                            &m.commands_applied,
                            &m.commands_late,
                            &m.commands_missing,
                            &m.commands_stale,
                            &m.commands_out_of_order,
                            &m.commands_non_finite,
                            &m.commands_out_of_range,
                            &m.commands_undecodable,
                            &m.watchdog_trips};
  for (std::size_t i = 0; i < std::size(counts); ++i) {
    *counts[i] = static_cast<std::int64_t>(i + 1) * 1000003;
  }
  m.watchdog_active = 1;
  m.realtime_factor = 0.999 * kNextAfterOne;
  const sim_status_t d = RoundTrip(m);
  EXPECT_EQ(d.mode, "realtime");
  EXPECT_EQ(d.commands_undecodable, 12 * 1000003);
  EXPECT_EQ(d.watchdog_active, 1);
  EXPECT_SAME_DOUBLE(d.realtime_factor, m.realtime_factor);
}

TEST(MessagesTest, SetpointRoundTripIsExact) {
  setpoint_t m{};
  m.utime = 1700000000000000;
  m.position = 0.01 * kThird;
  const setpoint_t d = RoundTrip(m);
  EXPECT_EQ(d.utime, m.utime);
  EXPECT_SAME_DOUBLE(d.position, m.position);
}

TEST(MessagesTest, ReferenceCarriesEveryDerivativeTheTrajectoryGivesBitForBit) {
  Reference reference;
  reference.y = 0.01 * kThird;
  reference.dy = -0.2 * kThird;
  reference.ddy = 3 * kThird;
  reference.higher = {40 * kThird, -500 * kThird, 6000 * kThird};
  const reference_t d = RoundTrip(ToReferenceMessage(reference, 0.1 + 0.2, 60, 77, "paper"));
  EXPECT_EQ(d.utime, 300000);
  EXPECT_EQ(d.seq, 60);
  EXPECT_SAME_DOUBLE(d.t, 0.1 + 0.2);
  EXPECT_EQ(d.scenario, "paper");
  EXPECT_EQ(d.sim_session, 77);
  const Reference back = ToReference(d);
  EXPECT_SAME_DOUBLE(back.y, reference.y);
  EXPECT_SAME_DOUBLE(back.dy, reference.dy);
  EXPECT_SAME_DOUBLE(back.ddy, reference.ddy);
  for (int i = 0; i < 3; ++i) EXPECT_SAME_DOUBLE(back.higher[i], reference.higher[i]);
}

TEST(MessagesTest, UtimeIsSimulationTimeRoundedToTheMicrosecond) {
  EXPECT_EQ(ToUtime(0.0), 0);
  EXPECT_EQ(ToUtime(0.005), 5000);
  EXPECT_EQ(ToUtime(0.1 + 0.2), 300000);  // 0.30000000000000004 s
  EXPECT_EQ(ToUtime(12.0), 12000000);
  EXPECT_EQ(ToUtime(1.0000004), 1000000);
  EXPECT_EQ(ToUtime(1.0000006), 1000001);
}

TEST(MessagesTest, SensorConversionCarriesEveryFieldAndTheExactTime) {
  SensorSample s;
  s.t = 0.1 + 0.2;  // not representable in whole microseconds
  s.y = kThird;
  s.v = -kTiny;
  s.p_a = 4.2e6;
  s.p_b = 2.1e6 * kNextAfterOne;
  const sensor_t m = ToSensorMessage(s, 60);
  EXPECT_EQ(m.seq, 60);
  EXPECT_EQ(m.utime, 300000);
  const SensorSample back = ToSensorSample(RoundTrip(m));
  EXPECT_SAME_DOUBLE(back.t, s.t);
  EXPECT_SAME_DOUBLE(back.y, s.y);
  EXPECT_SAME_DOUBLE(back.v, s.v);
  EXPECT_SAME_DOUBLE(back.p_a, s.p_a);
  EXPECT_SAME_DOUBLE(back.p_b, s.p_b);
}

TEST(MessagesTest, CommandEchoesTheSensorMessageItAnswers) {
  SensorSample s;
  s.t = 0.035;
  const sensor_t sensor = ToSensorMessage(s, 7);
  ControlOutput out;
  out.u = -2.5 * kThird;
  out.p_l_desired = 1.5e6 * kNextAfterOne;
  const command_t m = ToCommandMessage(out, sensor, "casc");
  EXPECT_EQ(m.utime, sensor.utime);
  EXPECT_EQ(m.seq, 7);
  EXPECT_EQ(m.controller, "casc");
  const ControlOutput back = ToControlOutput(RoundTrip(m));
  EXPECT_SAME_DOUBLE(back.u, out.u);
  EXPECT_SAME_DOUBLE(back.p_l_desired, out.p_l_desired);
}

TEST(MessagesTest, ControllerStateConversionCarriesEveryField) {
  ControllerState s;
  s.t = 9.005;
  s.reference = {0.01 * kThird, -0.02 * kThird, 3.0 * kNextAfterOne};
  s.z1 = 1e-5;
  s.z2 = -kTiny;
  s.theta_hat = {kThird, -kThird};
  s.rho_hat = 1234.5;
  s.beta0_hat = 1e9 * kNextAfterOne;
  s.beta1_hat = 777.0;
  s.zf0_hat = 1e-6 * kThird;
  s.zf1_hat = -1e-6;
  s.p_l_desired = 2.2e6;
  s.u = 9.99;
  s.setpoints_refused = 3;
  const controller_state_t m = ToControllerStateMessage(s, 1801, "casc-lugre");
  EXPECT_EQ(m.seq, 1801);
  EXPECT_EQ(m.utime, 9005000);
  EXPECT_EQ(m.controller, "casc-lugre");
  const ControllerState b = ToControllerState(RoundTrip(m));
  EXPECT_SAME_DOUBLE(b.t, s.t);
  EXPECT_SAME_DOUBLE(b.reference.y, s.reference.y);
  EXPECT_SAME_DOUBLE(b.reference.dy, s.reference.dy);
  EXPECT_SAME_DOUBLE(b.reference.ddy, s.reference.ddy);
  EXPECT_SAME_DOUBLE(b.z1, s.z1);
  EXPECT_SAME_DOUBLE(b.z2, s.z2);
  EXPECT_SAME_DOUBLE(b.theta_hat[0], s.theta_hat[0]);
  EXPECT_SAME_DOUBLE(b.theta_hat[1], s.theta_hat[1]);
  EXPECT_SAME_DOUBLE(b.rho_hat, s.rho_hat);
  EXPECT_SAME_DOUBLE(b.beta0_hat, s.beta0_hat);
  EXPECT_SAME_DOUBLE(b.beta1_hat, s.beta1_hat);
  EXPECT_SAME_DOUBLE(b.zf0_hat, s.zf0_hat);
  EXPECT_SAME_DOUBLE(b.zf1_hat, s.zf1_hat);
  EXPECT_SAME_DOUBLE(b.p_l_desired, s.p_l_desired);
  EXPECT_SAME_DOUBLE(b.u, s.u);
  EXPECT_EQ(b.setpoints_refused, 3);
}

TEST(MessagesTest, PlantStateConversionCarriesEveryField) {
  PlantState s;
  s.t = 0.1 + 0.2;
  s.y = 0.01 * kThird;
  s.v = -0.05;
  s.z = 1e-7 * kNextAfterOne;
  s.x_v = 0.25;
  s.w_v = -kTiny;
  s.p_a = 5.1e6;
  s.p_b = 1.9e6;
  s.f_friction = -kThird;
  s.f_hydraulic = 6.0e3 * kNextAfterOne;
  const plant_state_t m = ToPlantStateMessage(s, 61);
  EXPECT_EQ(m.seq, 61);
  EXPECT_EQ(m.utime, 300000);
  const PlantState b = ToPlantState(RoundTrip(m));
  EXPECT_SAME_DOUBLE(b.t, s.t);
  EXPECT_SAME_DOUBLE(b.y, s.y);
  EXPECT_SAME_DOUBLE(b.v, s.v);
  EXPECT_SAME_DOUBLE(b.z, s.z);
  EXPECT_SAME_DOUBLE(b.x_v, s.x_v);
  EXPECT_SAME_DOUBLE(b.w_v, s.w_v);
  EXPECT_SAME_DOUBLE(b.p_a, s.p_a);
  EXPECT_SAME_DOUBLE(b.p_b, s.p_b);
  EXPECT_SAME_DOUBLE(b.f_friction, s.f_friction);
  EXPECT_SAME_DOUBLE(b.f_hydraulic, s.f_hydraulic);
}

template <class Msg>
std::string_view Identify(const Msg& message) {
  const std::vector<std::uint8_t> bytes = Encode(message);
  return IdentifyMessageType(bytes.data(), static_cast<int>(bytes.size()));
}

TEST(MessagesTest, IdentifiesEachTypeByItsFingerprint) {
  EXPECT_EQ(Identify(sensor_t{}), "nhms.sensor_t");
  EXPECT_EQ(Identify(command_t{}), "nhms.command_t");
  EXPECT_EQ(Identify(controller_state_t{}), "nhms.controller_state_t");
  EXPECT_EQ(Identify(plant_state_t{}), "nhms.plant_state_t");
  EXPECT_EQ(Identify(sim_status_t{}), "nhms.sim_status_t");
  EXPECT_EQ(Identify(setpoint_t{}), "nhms.setpoint_t");
  EXPECT_EQ(Identify(reference_t{}), "nhms.reference_t");

  const std::uint8_t garbage[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(IdentifyMessageType(garbage, 8), "");
  const std::vector<std::uint8_t> sensor = Encode(sensor_t{});
  EXPECT_EQ(IdentifyMessageType(sensor.data(), 7), "");  // too short to tell
}

TEST(MessagesTest, TypesHaveDistinctFingerprints) {
  const std::int64_t hashes[] = {sensor_t::getHash(),           command_t::getHash(),
                                 controller_state_t::getHash(), plant_state_t::getHash(),
                                 sim_status_t::getHash(),       setpoint_t::getHash(),
                                 reference_t::getHash()};
  for (std::size_t i = 0; i < std::size(hashes); ++i) {
    for (std::size_t j = i + 1; j < std::size(hashes); ++j) EXPECT_NE(hashes[i], hashes[j]);
  }
}

}  // namespace
}  // namespace nhms
