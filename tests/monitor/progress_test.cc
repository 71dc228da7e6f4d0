// The progress line: drawn in place on a terminal (a pseudo-terminal here), never into a pipe or
// file, and nhms-run shows it for each controller unless --json asks for a clean stdout.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include "nhms/monitor/count_progress.h"
#include "nhms/monitor/progress_line.h"

#include "support/background_program.h"

namespace nhms {
namespace {

const std::string kBin = NHMS_BIN_DIR;

// Everything readable on `fd` now, without blocking.
std::string ReadAvailable(int fd) {
  std::string text;
  char buffer[4096];
  const int flags = fcntl(fd, F_GETFL);
  fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  for (ssize_t n; (n = read(fd, buffer, sizeof(buffer))) > 0;) text.append(buffer, n);
  fcntl(fd, F_SETFL, flags);
  return text;
}

TEST(ProgressLineTest, DrawsTheBarInPlaceOnATerminal) {
  int master = -1, slave = -1;
  ASSERT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  std::FILE* terminal = fdopen(slave, "w");
  {
    ProgressLine progress(terminal, true);
    ASSERT_TRUE(progress.active());
    progress.Update("casc-lugre", 2, 3, 0.45);
    EXPECT_EQ(ReadAvailable(master),
              "\r\033[Kcasc-lugre 2/3 [=============>                ]  45%");
    progress.Update("casc-lugre", 2, 3, 0.46);  // within 100 ms of the last: not drawn
    EXPECT_EQ(ReadAvailable(master), "");
    progress.Update("casc-lugre", 2, 3, 1.0);  // done: always drawn
    EXPECT_EQ(ReadAvailable(master),
              "\r\033[Kcasc-lugre 2/3 [==============================] 100%");
  }
  EXPECT_EQ(ReadAvailable(master), "\r\033[K") << "cleared when it goes";
  std::fclose(terminal);
  close(master);
}

TEST(ProgressLineTest, SilentIntoAPipeOrWhenTurnedOff) {
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  std::FILE* into_pipe = fdopen(pipe_fds[1], "w");
  {
    ProgressLine progress(into_pipe, true);
    EXPECT_FALSE(progress.active());
    progress.Update("pi", 1, 1, 0.5);
  }
  std::fclose(into_pipe);
  EXPECT_EQ(ReadAvailable(pipe_fds[0]), "");
  close(pipe_fds[0]);

  int master = -1, slave = -1;
  ASSERT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  std::FILE* terminal = fdopen(slave, "w");
  {
    ProgressLine progress(terminal, false);  // e.g. --json
    EXPECT_FALSE(progress.active());
    progress.Update("pi", 1, 1, 0.5);
  }
  EXPECT_EQ(ReadAvailable(master), "");
  std::fclose(terminal);
  close(master);
}

// nhms-run with its stdin, stdout and stderr on a pseudo-terminal; what the terminal showed.
std::string RunOnTerminal(const std::vector<std::string>& args) {
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  std::string screen;
  char buffer[4096];
  for (ssize_t n; (n = read(master, buffer, sizeof(buffer))) > 0;) screen.append(buffer, n);
  int status = 0;
  waitpid(pid, &status, 0);
  close(master);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << screen;
  return screen;
}

TEST(ProgressLineTest, NhmsRunShowsEachControllerOnATerminalButNotWithJson) {
  const std::string shown = RunOnTerminal(
      {kBin + "/nhms-run", "--controller", "casc-lugre", "--controller", "pi", "--duration", "2"});
  EXPECT_NE(shown.find("\r\033[Kcasc-lugre 1/2 ["), std::string::npos) << shown;
  EXPECT_NE(shown.find("\r\033[Kpi 2/2 [==============================] 100%"), std::string::npos)
      << shown;
  EXPECT_NE(shown.find("100%\r\033[Kcontroller  loop"), std::string::npos)
      << "the line is cleared before the table:\n"
      << shown;

  const std::string json =
      RunOnTerminal({kBin + "/nhms-run", "--controller", "pi", "--duration", "2", "--json"});
  EXPECT_EQ(json.find('\033'), std::string::npos) << json;
  EXPECT_EQ(json.rfind("{\"scenario\":\"paper\"", 0), 0u) << json;

  const test::ProgramResult piped =
      test::RunToEnd(kBin + "/nhms-run", {"--controller", "pi", "--duration", "2"});
  EXPECT_EQ(piped.exit_code(), 0);
  EXPECT_EQ(piped.err, "") << "no progress into a file";
}

// nhms-sweep's count: the rate once one run is done, the time left at it, the total at the end;
// forced onto a file, a line of its own at most once a second and at the end.
TEST(CountProgress, SaysCountRateAndTimeLeft) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    CountProgress progress(out, "nhms-sweep", "runs", 4, /*force=*/true);
    ASSERT_TRUE(progress.shown());
    EXPECT_EQ(progress.Line(0, std::chrono::seconds(0)), "nhms-sweep: 0/4 runs");
    EXPECT_EQ(progress.Line(1, std::chrono::seconds(2)),
              "nhms-sweep: 1/4 runs, 0.5 runs/s, 6 s left");
    EXPECT_EQ(progress.Line(3, std::chrono::milliseconds(1500)),
              "nhms-sweep: 3/4 runs, 2 runs/s, 1 s left");
    EXPECT_EQ(progress.Line(4, std::chrono::seconds(8)),
              "nhms-sweep: 4/4 runs, 0.5 runs/s, done in 8 s");
    const auto t = CountProgress::Clock::now();
    progress.Done(t + std::chrono::seconds(1));
    progress.Done(t + std::chrono::milliseconds(1500));  // within the second: not written
    progress.Done(t + std::chrono::seconds(3));
    progress.Done(t + std::chrono::milliseconds(3100));  // the last: always
  }
  std::fflush(out);
  std::rewind(out);
  std::string text;
  for (int c = std::fgetc(out); c != EOF; c = std::fgetc(out)) text += static_cast<char>(c);
  std::fclose(out);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << text;
  EXPECT_NE(text.find("nhms-sweep: 1/4 runs, "), std::string::npos) << text;
  EXPECT_EQ(text.find("nhms-sweep: 2/4 runs"), std::string::npos) << text;
  EXPECT_NE(text.find("nhms-sweep: 4/4 runs, "), std::string::npos) << text;

  std::FILE* quiet = std::tmpfile();
  EXPECT_FALSE(CountProgress(quiet, "nhms-sweep", "runs", 4, false).shown()) << "no terminal";
  std::fclose(quiet);
}

}  // namespace
}  // namespace nhms
