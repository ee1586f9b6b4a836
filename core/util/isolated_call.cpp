#include "core/util/isolated_call.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "core/util/input_error.h"
#include "core/util/number_format.h"

namespace nudge {
namespace {

std::atomic<bool> g_isolation{true};
std::atomic<double> g_time_scale{1.0};
thread_local StopSignal g_stop;  // IsolationStop's

// The first byte of the child's answer says what follows.
constexpr char kReturned = 'R';
constexpr char kInputError = 'I';
constexpr char kOtherError = 'X';

void AppendField(std::string& out, const std::string& field) {
  const std::uint64_t size = field.size();
  out.append(reinterpret_cast<const char*>(&size), sizeof size);
  out += field;
}

std::string ReadField(const std::string& in, std::size_t& at) {
  std::uint64_t size = 0;
  if (in.size() - at < sizeof size) throw std::runtime_error("isolated call: truncated answer");
  std::memcpy(&size, in.data() + at, sizeof size);
  at += sizeof size;
  if (in.size() - at < size) throw std::runtime_error("isolated call: truncated answer");
  std::string field = in.substr(at, size);
  at += size;
  return field;
}

std::string EncodeInputError(const InputError& e) {
  std::string out;
  AppendField(out, e.file());
  AppendField(out, e.line() ? std::to_string(*e.line()) : std::string());
  AppendField(out, e.key());
  AppendField(out, e.message());
  return out;
}

[[noreturn]] void RethrowInputError(const std::string& encoded) {
  std::size_t at = 1;  // after the tag
  std::string file = ReadField(encoded, at);
  const std::string line = ReadField(encoded, at);
  std::string key = ReadField(encoded, at);
  std::string message = ReadField(encoded, at);
  throw InputError(std::move(file), line.empty() ? std::nullopt : std::optional<int>(std::stoi(line)),
                   std::move(key), std::move(message));
}

bool WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void RunChild(const std::function<std::string()>& work, int fd) {
  std::string answer;
  try {
    std::string result = work();
    answer.reserve(result.size() + 1);
    answer += kReturned;
    answer += result;
  } catch (const InputError& e) {
    answer = kInputError + EncodeInputError(e);
  } catch (const std::exception& e) {
    answer = std::string(1, kOtherError) + e.what();
  } catch (...) {
    answer = std::string(1, kOtherError) + "unknown exception";
  }
  const bool written = WriteAll(fd, answer.data(), answer.size());
  close(fd);
  _exit(written ? 0 : 3);
}

/// Kills and reaps the child unless the parent saw it end normally.
class ChildGuard {
 public:
  explicit ChildGuard(pid_t pid) : pid_(pid) {}
  ChildGuard(const ChildGuard&) = delete;
  ChildGuard& operator=(const ChildGuard&) = delete;
  ~ChildGuard() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      Wait();
    }
  }
  int Wait() {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_;
};

}  // namespace

IsolatedOutcome RunIsolated(const std::function<std::string()>& work, double time_limit_s) {
  IsolatedOutcome outcome;
  outcome.time_limit_s = time_limit_s * g_time_scale.load();
  g_stop.ThrowIfStopped();
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "isolated call: pipe");
  const pid_t pid = fork();
  if (pid < 0) {
    const int error = errno;
    close(fds[0]);
    close(fds[1]);
    throw std::system_error(error, std::generic_category(), "isolated call: fork");
  }
  if (pid == 0) {
    close(fds[0]);
    RunChild(work, fds[1]);
  }
  close(fds[1]);
  ChildGuard child(pid);

  using Clock = std::chrono::steady_clock;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(outcome.time_limit_s));
  std::string answer;
  char buffer[1 << 16];
  bool timed_out = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    if (g_stop.Stopped()) {
      close(fds[0]);
      g_stop.ThrowIfStopped();  // the guard kills and reaps the child
    }
    // At most 100 ms between polls of the stop (a signal also ends the wait: EINTR).
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left.count() + 1, 100)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) {
      const int error = errno;
      close(fds[0]);
      throw std::system_error(error, std::generic_category(), "isolated call: poll");
    }
    if (ready == 0) continue;  // the loop head decides whether time is up
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file (or a broken pipe): the child is done writing
    answer.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  if (timed_out) {
    outcome.status = IsolatedOutcome::Status::kTimedOut;
    return outcome;  // the guard kills and reaps the child
  }
  const int status = child.Wait();
  if (WIFSIGNALED(status)) {
    outcome.status = IsolatedOutcome::Status::kCrashed;
    outcome.signal = WTERMSIG(status);
    return outcome;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code != 0 || answer.empty()) {
    outcome.status = IsolatedOutcome::Status::kCrashed;
    outcome.exit_code = code;
    return outcome;
  }
  switch (answer[0]) {
    case kReturned:
      outcome.result = answer.substr(1);
      return outcome;
    case kInputError:
      RethrowInputError(answer);
    case kOtherError:
      throw std::runtime_error(answer.substr(1));
    default:
      throw std::runtime_error("isolated call: unreadable answer from the child process");
  }
}

std::string DescribeFailure(const IsolatedOutcome& outcome) {
  switch (outcome.status) {
    case IsolatedOutcome::Status::kFinished:
      return "finished";
    case IsolatedOutcome::Status::kTimedOut:
      return "no answer within " + FormatSignificant(outcome.time_limit_s, 3) + " s";
    case IsolatedOutcome::Status::kCrashed:
      if (outcome.signal != 0)
        return std::string(strsignal(outcome.signal)) + " (signal " +
               std::to_string(outcome.signal) + ")";
      return "exit code " + std::to_string(outcome.exit_code) + " without an answer";
  }
  return "unknown";
}

bool ParserIsolationEnabled() { return g_isolation.load(); }
void SetParserIsolation(bool enabled) { g_isolation.store(enabled); }
void SetIsolationTimeScale(double scale) { g_time_scale.store(scale); }

IsolationStop::IsolationStop(const StopSignal& stop) : previous_(g_stop) { g_stop = stop; }
IsolationStop::~IsolationStop() { g_stop = previous_; }
const StopSignal& IsolationStop::Current() { return g_stop; }

}  // namespace nudge
