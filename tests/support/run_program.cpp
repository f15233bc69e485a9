#include "support/run_program.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace asymov::testing {
namespace {

// In the child, after fork: only async-signal-safe calls until exec.
// With a timeout, the child leads a process group of its own, so that the kill also ends what it
// starts; without one, it stays in the test's group (and ends with it).
[[noreturn]] void execChild(const std::string& binary, std::vector<char*>& argv, const RunOptions& options, int outFd,
                            int errFd) {
  if (options.timeoutSeconds > 0) ::setpgid(0, 0);
  const std::filesystem::path& dir = options.workingDir;
  const int in = ::open("/dev/null", O_RDONLY);
  if (in >= 0) ::dup2(in, 0);
  ::dup2(outFd, 1);
  ::dup2(errFd, 2);
  if (!dir.empty() && ::chdir(dir.c_str()) != 0) {
    constexpr char kMessage[] = "run_program: cannot enter the working directory\n";
    [[maybe_unused]] ssize_t n = ::write(2, kMessage, sizeof kMessage - 1);
    ::_exit(127);
  }
  ::execv(binary.c_str(), argv.data());
  constexpr char kMessage[] = "run_program: cannot execute the program\n";
  [[maybe_unused]] ssize_t n = ::write(2, kMessage, sizeof kMessage - 1);
  ::_exit(127);
}

// Reads both pipes until they close; once `timeoutSeconds` (> 0) have passed, kills the child's
// process group first. True when it did.
bool drain(pid_t pid, int outFd, int errFd, double timeoutSeconds, ProgramResult& result) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeoutSeconds > 0 ? timeoutSeconds : 0));
  std::array<pollfd, 2> fds{pollfd{outFd, POLLIN, 0}, pollfd{errFd, POLLIN, 0}};
  std::array<std::string*, 2> sinks{&result.out, &result.err};
  std::array<char, 65536> buffer{};
  bool killed = false;
  while (fds[0].fd >= 0 || fds[1].fd >= 0) {
    int waitMs = -1;
    if (timeoutSeconds > 0 && !killed) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) {
        ::kill(-pid, SIGKILL);
        killed = true;
      }
      waitMs = left <= 0 ? -1 : static_cast<int>(left) + 1;
    }
    const int ready = ::poll(fds.data(), fds.size(), waitMs);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw std::runtime_error(std::string("run_program: poll failed: ") + std::strerror(errno));
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = ::read(fds[i].fd, buffer.data(), buffer.size());
      if (n > 0) {
        sinks[i]->append(buffer.data(), static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
      }
    }
  }
  return killed;
}

}  // namespace

ProgramResult runAsymov(const std::vector<std::string>& args, const RunOptions& options) {
  std::string binary = ASYMOV_BINARY;
  std::vector<std::string> copy = args;
  std::vector<char*> argv{binary.data()};
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);

  int outPipe[2], errPipe[2];
  if (::pipe2(outPipe, O_CLOEXEC) != 0) throw std::runtime_error("run_program: pipe failed");
  if (::pipe2(errPipe, O_CLOEXEC) != 0) {
    ::close(outPipe[0]);
    ::close(outPipe[1]);
    throw std::runtime_error("run_program: pipe failed");
  }
  const pid_t pid = ::fork();
  if (pid == 0) execChild(binary, argv, options, outPipe[1], errPipe[1]);
  if (pid > 0 && options.timeoutSeconds > 0) ::setpgid(pid, pid);  // also here: the kill may come first
  ::close(outPipe[1]);
  ::close(errPipe[1]);
  if (pid < 0) {
    ::close(outPipe[0]);
    ::close(errPipe[0]);
    throw std::runtime_error("run_program: fork failed");
  }
  ProgramResult result;
  result.timedOut = drain(pid, outPipe[0], errPipe[0], options.timeoutSeconds, result);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

}  // namespace asymov::testing
