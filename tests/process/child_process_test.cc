// A program nhms-run starts and owns (process/child_process.h), on /bin/sh and sleep: how it ended
// (exit code or signal), what it wrote (captured, or on our stderr), its environment and the one
// descriptor it is handed, that Stop escalates to SIGKILL, that the destructor stops and reaps it,
// and that it is stopped when its owner dies, even by SIGKILL.
#include "nhms/process/child_process.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include "nhms/core/errors.h"
#include "nhms/core/stop_signal.h"

namespace nhms {
namespace {

using namespace std::chrono_literals;

// `script` run by /bin/sh, everything it writes captured.
ChildProcess Shell(const std::string& script) {
  return ChildProcess("test shell", "/bin/sh", {"-c", script}, {}, ChildOutput::kCaptured);
}

TEST(ChildProcess, ReportsItsExitCode) {
  for (const int code : {0, 3, 2, 127}) {
    ChildProcess child = Shell("exit " + std::to_string(code));
    EXPECT_EQ(child.ReadOutputToEnd(), "");
    ASSERT_TRUE(child.status().has_value());
    EXPECT_FALSE(child.status()->signaled);
    EXPECT_EQ(child.status()->code, code);
    EXPECT_EQ(child.status()->ok(), code == 0);
    EXPECT_EQ(child.status()->Describe(), "exit code " + std::to_string(code));
  }
}

TEST(ChildProcess, ReportsTheSignalThatEndedIt) {
  ChildProcess child = Shell("kill -USR1 $$");
  child.ReadOutputToEnd();
  ASSERT_TRUE(child.status().has_value());
  EXPECT_TRUE(child.status()->signaled);
  EXPECT_EQ(child.status()->code, SIGUSR1);
  EXPECT_FALSE(child.status()->ok());
  EXPECT_EQ(child.status()->Describe(), "signal " + std::to_string(SIGUSR1));
}

TEST(ChildProcess, CapturesStdoutAndStderrInTheOrderWritten) {
  ChildProcess child = Shell("echo one; echo two >&2; printf three");
  EXPECT_EQ(child.ReadOutputToEnd(), "one\ntwo\nthree");
  EXPECT_TRUE(child.status()->ok());
}

// ReadAvailableOutput returns what is there while the child runs on.
TEST(ChildProcess, ReadsAvailableOutputWithoutWaitingForTheEnd) {
  ChildProcess child = Shell("echo ready; exec sleep 30");
  std::string text;
  const auto give_up = std::chrono::steady_clock::now() + 10s;
  while (text.find('\n') == std::string::npos && std::chrono::steady_clock::now() < give_up) {
    text += child.ReadAvailableOutput();
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(text, "ready\n");
  EXPECT_FALSE(child.Exited());
  EXPECT_EQ(child.ReadAvailableOutput(), "");
  const ExitStatus stopped = child.Stop(5s);
  EXPECT_TRUE(stopped.signaled);
  EXPECT_EQ(stopped.code, SIGTERM);
}

// ChildOutput::kOurStderr: its stdout and stderr both go to our stderr (nhms-run --json keeps its
// stdout to itself).
TEST(ChildProcess, SendsItsStdoutToOurStderr) {
  char path[] = "/tmp/nhms-child-stderr-XXXXXX";
  const int file = mkstemp(path);
  ASSERT_GE(file, 0);
  std::fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  dup2(file, STDERR_FILENO);
  {
    ChildProcess child("test shell", "/bin/sh", {"-c", "echo to-stdout; echo to-stderr >&2"});
    child.WaitFor(10s);
  }
  dup2(saved, STDERR_FILENO);
  close(saved);
  std::string text(256, '\0');
  const ssize_t got = pread(file, text.data(), text.size(), 0);
  close(file);
  unlink(path);
  ASSERT_GE(got, 0);
  text.resize(static_cast<std::size_t>(got));
  EXPECT_EQ(text, "to-stdout\nto-stderr\n");
}

TEST(ChildProcess, GetsItsEnvironmentOverOursAndItsOwnersPid) {
  ASSERT_EQ(setenv("NHMS_CHILD_TEST", "ours", 1), 0);
  ChildProcess child("test shell", "/bin/sh",
                     {"-c", std::string("echo $NHMS_CHILD_TEST $") + kExitWithParentVariable},
                     {"NHMS_CHILD_TEST=theirs"}, ChildOutput::kCaptured);
  EXPECT_EQ(child.ReadOutputToEnd(), "theirs " + std::to_string(getpid()) + "\n");
  unsetenv("NHMS_CHILD_TEST");
}

// The descriptor it is handed arrives under the number asked for; another of ours, open without
// close-on-exec, does not arrive at all.
TEST(ChildProcess, GetsTheOneDescriptorItIsHandedAndNoOther) {
  int secret[2];
  ASSERT_EQ(pipe(secret), 0);  // no O_CLOEXEC: only ChildProcess keeps them from the child
  ASSERT_EQ(write(secret[1], "key", 3), 3);
  close(secret[1]);
  int other[2];
  ASSERT_EQ(pipe(other), 0);
  const std::string script = "cat <&9; if [ -e /proc/$$/fd/" + std::to_string(other[0]) +
                             " ]; then echo ' other open'; else echo ' other closed'; fi";
  ChildProcess child("test shell", "/bin/sh", {"-c", script}, {}, ChildOutput::kCaptured, secret[0],
                     9);
  EXPECT_EQ(child.ReadOutputToEnd(), "key other closed\n");
  EXPECT_TRUE(child.status()->ok());
  close(secret[0]);
  close(other[0]);
  close(other[1]);
}

// Started in its own process group: a Ctrl-C at the terminal reaches its owner only.
TEST(ChildProcess, RunsInItsOwnProcessGroup) {
  ChildProcess child("sleeper", "sleep", {"30"});
  EXPECT_EQ(getpgid(child.pid()), child.pid());
  EXPECT_NE(getpgid(child.pid()), getpgrp());
}

TEST(ChildProcess, WaitForTimesOutWhileItRuns) {
  ChildProcess child("sleeper", "sleep", {"30"});
  EXPECT_FALSE(child.WaitFor(50ms));
  EXPECT_FALSE(child.Exited());
  EXPECT_FALSE(child.status().has_value());
}

TEST(ChildProcess, WaitForAnyWakesWhenOneHasExited) {
  ChildProcess sleeper("sleeper", "sleep", {"30"});
  ChildProcess quick = Shell("exit 4");
  EXPECT_TRUE(ChildProcess::WaitForAny({&sleeper, &quick}, 10s));
  EXPECT_TRUE(quick.Exited());
  EXPECT_EQ(quick.status()->code, 4);
  EXPECT_FALSE(sleeper.Exited());
}

TEST(ChildProcess, StopEndsItWithSigtermAndAtOnceIfItHadExited) {
  ChildProcess child("sleeper", "sleep", {"30"});
  const ExitStatus stopped = child.Stop(10s);
  EXPECT_TRUE(stopped.signaled);
  EXPECT_EQ(stopped.code, SIGTERM);
  // Stopped again: how it ended, not another signal.
  EXPECT_EQ(child.Stop(10s).code, SIGTERM);
}

// A child that ignores SIGTERM gets SIGKILL once the grace has passed.
TEST(ChildProcess, StopEscalatesToSigkillAfterTheGrace) {
  ChildProcess child = Shell("trap '' TERM; echo trapped; while :; do sleep 0.01; done");
  std::string text;
  const auto give_up = std::chrono::steady_clock::now() + 10s;
  while (text.empty() && std::chrono::steady_clock::now() < give_up) {
    text += child.ReadAvailableOutput();
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(text, "trapped\n");  // the trap is set before SIGTERM comes
  const ExitStatus stopped = child.Stop(100ms);
  EXPECT_TRUE(stopped.signaled);
  EXPECT_EQ(stopped.code, SIGKILL);
}

// The destructor stops and reaps it: no process (not even a zombie) is left under its pid.
TEST(ChildProcess, TheDestructorStopsAndReapsIt) {
  pid_t pid = -1;
  {
    ChildProcess child("sleeper", "sleep", {"30"});
    pid = child.pid();
    ASSERT_EQ(kill(pid, 0), 0);
  }
  EXPECT_EQ(kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH);
  EXPECT_EQ(waitpid(pid, nullptr, WNOHANG), -1) << "already reaped";
}

// An owner killed by SIGKILL runs no destructor: the kernel sends its child SIGTERM
// (PR_SET_PDEATHSIG). The owner is a process forked here; its child is watched through a pidfd.
TEST(ChildProcess, EndsWhenItsOwnerIsKilled) {
  int report[2];
  ASSERT_EQ(pipe(report), 0);
  const pid_t owner = fork();
  ASSERT_GE(owner, 0);
  if (owner == 0) {
    close(report[0]);
    try {
      ChildProcess child("sleeper", "sleep", {"30"});
      const pid_t pid = child.pid();
      if (write(report[1], &pid, sizeof pid) != sizeof pid) _exit(1);
      pause();
    } catch (...) {
    }
    _exit(1);
  }
  close(report[1]);
  pid_t grandchild = -1;
  const ssize_t got = read(report[0], &grandchild, sizeof grandchild);
  close(report[0]);
  ASSERT_EQ(got, static_cast<ssize_t>(sizeof grandchild));
  const int exit_fd = static_cast<int>(syscall(SYS_pidfd_open, grandchild, 0));
  ASSERT_GE(exit_fd, 0);
  pollfd alive{exit_fd, POLLIN, 0};
  EXPECT_EQ(poll(&alive, 1, 0), 0) << "running while its owner lives";

  kill(owner, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(owner, &status, 0), owner);
  EXPECT_TRUE(WIFSIGNALED(status));
  pollfd ended{exit_fd, POLLIN, 0};
  EXPECT_EQ(poll(&ended, 1, 10'000), 1) << "still running 10 s after its owner died";
  if (poll(&ended, 1, 0) == 0) kill(grandchild, SIGKILL);  // the test kills what it started
  close(exit_fd);
}

TEST(ChildProcess, RefusesAProgramThatIsNotOnPath) {
  try {
    ChildProcess child("the missing one", "nhms-no-such-program", {});
    FAIL() << "started";
  } catch (const RuntimeFault& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot start the missing one: nhms-no-such-program is not on PATH");
  }
}

TEST(ChildProcess, RefusesAFileItCannotExecute) {
  try {
    ChildProcess child("not a program", "/dev/null", {});
    FAIL() << "started";
  } catch (const RuntimeFault& e) {
    EXPECT_EQ(std::string(e.what()), "cannot start not a program (/dev/null): Permission denied");
  }
}

TEST(ProgramBesideThisOne, FindsThisProgramsNeighboursAndNamesWhatIsMissing) {
  const std::string self = ProgramBesideThisOne("process_test");
  EXPECT_EQ(self, std::string(NHMS_BIN_DIR) + "/process_test");
  try {
    ProgramBesideThisOne("nhms-no-such-program");
    FAIL() << "found";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("nhms-no-such-program not found beside "), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace nhms
