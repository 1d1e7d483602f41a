// Cooperative interruption: a handled SIGINT or SIGTERM only sets the flag (the process goes on),
// names its signal, and the sweeps' poll then throws Interrupted. The flag cannot be cleared, so
// each test sets it in a child process (fork) and reports through the exit status.
#include <gtest/gtest.h>

#include <csignal>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "pkm/core/interrupt.hpp"

using namespace pkm;

namespace {
/// Runs `body` in a child process; its exit code (-1 if it did not exit normally).
template <typename F>
int in_child(F body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}
}  // namespace

TEST(Interrupt, RequestSetsTheFlagAndThePollThrows) {
  const int code = in_child([] {
    if (interrupt_requested()) return 1;
    try {
      throw_if_interrupted();
    } catch (const Interrupted&) {
      return 2;
    }
    request_interrupt();
    if (!interrupt_requested()) return 3;
    if (interrupt_signal() != 0) return 4;  // no signal: request_interrupt() was called
    try {
      throw_if_interrupted();
    } catch (const Interrupted& e) {
      return std::string(e.what()) == "interrupted" ? 0 : 5;
    }
    return 6;
  });
  EXPECT_EQ(code, 0);
}

TEST(Interrupt, HandledSignalSetsTheFlagAndNamesTheSignal) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const int code = in_child([sig] {
      install_interrupt_handlers();
      if (std::raise(sig) != 0) return 1;
      if (!interrupt_requested()) return 2;
      return interrupt_signal() == sig ? 0 : 3;
    });
    EXPECT_EQ(code, 0) << "signal " << sig;
  }
}

TEST(Interrupt, SecondSignalEndsTheProcess) {
  // the handler restores the default action: the second SIGTERM ends the child by the signal
  const pid_t pid = fork();
  if (pid == 0) {
    install_interrupt_handlers();
    std::raise(SIGTERM);
    std::raise(SIGTERM);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
}
