// The cost of authenticated messages (docs/interfaces.md, authentication): per message, the
// encode alone, the encode and its HMAC-SHA-256, and on the receiving side the decode alone and
// the decode with the MAC's check, for the sensor, command and sim-status messages (the status
// is the longest). The MAC's cost is the difference.
//   build/bin/nhms-bench-message

#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "nhms/transport/message_authenticator.h"
#include "nhms/transport/message_key.h"
#include "nhms/transport/messages.h"

namespace nhms {
namespace {

constexpr char kChannel[] = "NHMS_SENSOR";

template <class Msg>
Msg Example();

template <>
sensor_t Example<sensor_t>() {
  SensorSample s;
  s.t = 1.25;
  s.y = 4.9e-3;
  s.v = 1e-4;
  s.p_a = 51e5;
  s.p_b = 49e5;
  sensor_t m = ToSensorMessage(s, 250);
  m.sim_session = 0x123456789;
  m.controller_session = 0x987654321;
  return m;
}

template <>
command_t Example<command_t>() {
  ControlOutput out;
  out.u = 1.5;
  out.p_l_desired = 2e5;
  return ToCommandMessage(out, Example<sensor_t>(), "casc-lugre", 0x987654321);
}

template <>
sim_status_t Example<sim_status_t>() {
  sim_status_t m{};
  m.mode = "realtime";
  m.unpaired_controller = "rogue (pid 1234, session 000004d2a1b2c3d4)";
  m.unauthenticated_sender = "NHMS_COMMAND: claims controller 'casc-lugre' (pid 1, session 1)";
  m.u_max = 10;
  return m;
}

template <class Msg>
void BM_Encode(benchmark::State& state) {
  const Msg message = Example<Msg>();
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(message.getEncodedSize()));
  for (auto _ : state) {
    benchmark::DoNotOptimize(message.encode(buffer.data(), 0, static_cast<int>(buffer.size())));
    benchmark::ClobberMemory();
  }
  state.counters["bytes"] = static_cast<double>(buffer.size());
}

template <class Msg>
void BM_EncodeAndSign(benchmark::State& state) {
  const Msg message = Example<Msg>();
  MessageAuthenticator authenticator(MessageKey::Fresh());
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(message.getEncodedSize()));
  for (auto _ : state) {
    const int size = message.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
    authenticator.Sign(kChannel, buffer.data(), size);
    benchmark::ClobberMemory();
  }
}

template <class Msg>
void BM_Decode(benchmark::State& state) {
  const Msg message = Example<Msg>();
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(message.getEncodedSize()));
  const int size = message.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
  for (auto _ : state) {
    Msg decoded{};
    benchmark::DoNotOptimize(decoded.decode(buffer.data(), 0, size));
    benchmark::DoNotOptimize(decoded);
  }
}

template <class Msg>
void BM_DecodeAndVerify(benchmark::State& state) {
  const Msg message = Example<Msg>();
  MessageAuthenticator authenticator(MessageKey::Fresh());
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(message.getEncodedSize()));
  const int size = message.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
  authenticator.Sign(kChannel, buffer.data(), size);
  for (auto _ : state) {
    Msg decoded{};
    benchmark::DoNotOptimize(decoded.decode(buffer.data(), 0, size));
    if (!authenticator.Verifies(kChannel, buffer.data(), size)) state.SkipWithError("no check");
    benchmark::DoNotOptimize(decoded);
  }
}

BENCHMARK_TEMPLATE(BM_Encode, sensor_t);
BENCHMARK_TEMPLATE(BM_EncodeAndSign, sensor_t);
BENCHMARK_TEMPLATE(BM_Decode, sensor_t);
BENCHMARK_TEMPLATE(BM_DecodeAndVerify, sensor_t);
BENCHMARK_TEMPLATE(BM_Encode, command_t);
BENCHMARK_TEMPLATE(BM_EncodeAndSign, command_t);
BENCHMARK_TEMPLATE(BM_Decode, command_t);
BENCHMARK_TEMPLATE(BM_DecodeAndVerify, command_t);
BENCHMARK_TEMPLATE(BM_Encode, sim_status_t);
BENCHMARK_TEMPLATE(BM_EncodeAndSign, sim_status_t);
BENCHMARK_TEMPLATE(BM_Decode, sim_status_t);
BENCHMARK_TEMPLATE(BM_DecodeAndVerify, sim_status_t);

}  // namespace
}  // namespace nhms

BENCHMARK_MAIN();
