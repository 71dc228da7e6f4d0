// The types jar works with the stock LCM Java tools: lcm-spy's type discovery finds a class for
// every lcm_types/*.lcm with the C++ fingerprint, and scripts/lcm-spy starts headless under Xvfb.
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"

namespace nhms {
namespace {

namespace fs = std::filesystem;

const std::string kSource = NHMS_SOURCE_DIR;
const std::string kClassPath =
    std::string(LCM_JAR) + ":/usr/share/java/jchart2d.jar:" + NHMS_TYPES_JAR;

std::string RunCommand(const std::string& command) {
  std::string output;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
  if (!pipe) return output;
  std::array<char, 512> line{};
  while (fgets(line.data(), static_cast<int>(line.size()), pipe.get()) != nullptr) {
    output += line.data();
  }
  return output;
}

std::vector<std::string> LcmTypeNames() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kSource + "/lcm_types")) {
    if (entry.path().extension() == ".lcm") names.push_back(entry.path().stem().string());
  }
  return names;
}

TEST(LcmTypesJarTest, LcmSpyTypeDiscoveryFindsEveryTypeWithTheCppFingerprint) {
  const std::vector<std::string> types = LcmTypeNames();
  ASSERT_GE(types.size(), 7u);
  std::string command = std::string(JAVA_EXECUTABLE) + " -cp " + kClassPath + " " + kSource +
                        "/tests/transport/LcmTypeDiscovery.java";
  for (const std::string& type : types) command += " nhms." + type;
  const std::string output = RunCommand(command);

  std::map<std::string, long long> found;
  std::istringstream lines(output);
  std::string verdict, name;
  long long fingerprint = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    if (words >> verdict >> name && verdict == "FOUND" && words >> fingerprint) {
      found[name] = fingerprint;
    }
  }
  for (const std::string& type : types) {
    EXPECT_EQ(found.count("nhms." + type), 1u)
        << "lcm-spy's LCMTypeDatabase has no class for lcm_types/" << type << ".lcm\n"
        << output;
  }
  const std::map<std::string, long long> cpp = {
      {"nhms.sensor_t", sensor_t::getHash()},
      {"nhms.command_t", command_t::getHash()},
      {"nhms.controller_state_t", controller_state_t::getHash()},
      {"nhms.plant_state_t", plant_state_t::getHash()},
      {"nhms.sim_status_t", sim_status_t::getHash()},
      {"nhms.setpoint_t", setpoint_t::getHash()},
      {"nhms.setpoint_answer_t", setpoint_answer_t::getHash()},
      {"nhms.reference_t", reference_t::getHash()}};
  for (const auto& [type, hash] : cpp) {
    EXPECT_EQ(found[type], hash) << type << ": the jar is not built from the same .lcm as C++";
  }
}

// A process group of our own, so the launcher, xvfb-run, Xvfb and java stop together.
class ProcessGroup {
 public:
  ProcessGroup(const std::string& command, const std::string& log) {
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      execl("/bin/sh", "sh", "-c", (command + " > " + log + " 2>&1").c_str(), nullptr);
      _exit(127);
    }
    setpgid(pid_, pid_);
  }
  ~ProcessGroup() { Stop(); }
  bool Running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == 0) return true;
    pid_ = -1;
    return false;
  }
  void Stop() {
    if (pid_ <= 0) return;
    kill(-pid_, SIGTERM);
    for (int i = 0; i < 50; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

TEST(LcmSpyLauncherTest, StartsHeadlessAndDecodesTheTypesWithoutErrors) {
  const std::string url = "udpm://239.255.76.67:7612?ttl=0";  // this test's own port
  LcmTransport transport(url);  // checks the loopback route before anything goes out
  transport.SetDropFilter({});

  const std::string log =
      (fs::temp_directory_path() / ("nhms_lcm_spy_" + std::to_string(getpid()) + ".log")).string();
  ProcessGroup spy("NHMS_TYPES_JAR=" + std::string(NHMS_TYPES_JAR) + " xvfb-run -a " + kSource +
                       "/scripts/lcm-spy --lcm-url '" + url + "'",
                   log);
  // Three seconds of every type on its channel, for lcm-spy to decode with the jar's classes.
  const ChannelNames channels;
  for (int k = 0; k < 30; ++k) {
    SensorSample sample;
    sample.t = 0.005 * k;
    const sensor_t sensor = ToSensorMessage(sample, k);
    transport.Publish(channels.sensor, sensor);
    transport.Publish(channels.command, ToCommandMessage({}, sensor, "pi"));
    transport.Publish(channels.controller_state, controller_state_t{});
    transport.Publish(channels.plant_state, plant_state_t{});
    transport.Publish(channels.sim_status, sim_status_t{});
    transport.Publish(channels.setpoint, setpoint_t{});
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const bool alive = spy.Running();
  spy.Stop();
  std::ifstream in(log);
  const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(log);

  EXPECT_TRUE(alive) << "scripts/lcm-spy exited early:\n" << output;
  int discovered = -1;  // from lcm-spy's "Found N LCM types"
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string found, lcm, types;
    int n = 0;
    if (words >> found >> n >> lcm >> types && found == "Found" && lcm == "LCM" &&
        types == "types") {
      discovered = n;
    }
  }
  EXPECT_GE(discovered, static_cast<int>(LcmTypeNames().size())) << output;
  for (const char* problem : {"Exception", "ClassNotFound", "NoClassDefFound", "Error"}) {
    EXPECT_EQ(output.find(problem), std::string::npos) << problem << " in:\n" << output;
  }
}

}  // namespace
}  // namespace nhms
