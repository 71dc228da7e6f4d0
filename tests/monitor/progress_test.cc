// The progress line: drawn in place on a terminal (a pseudo-terminal here), never into a pipe or
// file, and nhms-run shows it for each controller unless --json asks for a clean stdout.
#include "nhms/monitor/progress_line.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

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
  const std::string shown = RunOnTerminal({kBin + "/nhms-run", "--controller", "casc-lugre",
                                           "--controller", "pi", "--duration", "2"});
  EXPECT_NE(shown.find("\r\033[Kcasc-lugre 1/2 ["), std::string::npos) << shown;
  EXPECT_NE(shown.find("\r\033[Kpi 2/2 [==============================] 100%"),
            std::string::npos)
      << shown;
  EXPECT_NE(shown.find("100%\r\033[Kcontroller  loop"), std::string::npos)
      << "the line is cleared before the table:\n" << shown;

  const std::string json = RunOnTerminal({kBin + "/nhms-run", "--controller", "pi", "--duration",
                                          "2", "--json"});
  EXPECT_EQ(json.find('\033'), std::string::npos) << json;
  EXPECT_EQ(json.rfind("{\"scenario\":\"paper\"", 0), 0u) << json;

  const test::ProgramResult piped =
      test::RunToEnd(kBin + "/nhms-run", {"--controller", "pi", "--duration", "2"});
  EXPECT_EQ(piped.exit_code(), 0);
  EXPECT_EQ(piped.err, "") << "no progress into a file";
}

}  // namespace
}  // namespace nhms
