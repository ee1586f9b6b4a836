// Tests of core/util/isolated_call.h: answers of any size come back intact, errors cross the
// process boundary with their parts, and a crash, an exit without an answer or an endless
// loop in the child each give their outcome instead of hurting the caller.

#include "core/util/isolated_call.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/util/input_error.h"

namespace nudge {
namespace {

using Status = IsolatedOutcome::Status;

TEST(IsolatedCall, ReturnsWhatTheWorkReturnsEvenWhenLargerThanAPipe) {
  std::string expected(5'000'003, '\0');
  for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = static_cast<char>(i * 7919 % 251);
  const IsolatedOutcome outcome = RunIsolated([&] { return expected; }, 60.0);
  ASSERT_EQ(outcome.status, Status::kFinished);
  EXPECT_EQ(outcome.result, expected);
  EXPECT_EQ(RunIsolated([] { return std::string(); }, 60.0).result, "");
}

TEST(IsolatedCall, WorkRunsInAnotherProcess) {
  const pid_t parent = getpid();
  const IsolatedOutcome outcome =
      RunIsolated([] { return std::to_string(getpid()); }, 60.0);
  ASSERT_EQ(outcome.status, Status::kFinished);
  EXPECT_NE(outcome.result, std::to_string(parent));
}

TEST(IsolatedCall, InputErrorIsRethrownWithFileLineKeyAndMessage) {
  try {
    RunIsolated([]() -> std::string { throw InputError("a.yaml", 7, "parts[0].play", "too big"); },
                60.0);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "a.yaml");
    EXPECT_EQ(e.line(), std::optional<int>(7));
    EXPECT_EQ(e.key(), "parts[0].play");
    EXPECT_EQ(e.message(), "too big");
    EXPECT_STREQ(e.what(), "a.yaml:7: parts[0].play: too big");
  }
  try {
    RunIsolated([]() -> std::string { throw InputError("m.stl", std::nullopt, "", "empty"); }, 60.0);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_FALSE(e.line().has_value());
    EXPECT_STREQ(e.what(), "m.stl: empty");
  }
}

TEST(IsolatedCall, OtherExceptionsBecomeRuntimeErrors) {
  try {
    RunIsolated([]() -> std::string { throw std::logic_error("broken invariant"); }, 60.0);
    FAIL() << "no exception";
  } catch (const InputError&) {
    FAIL() << "not an input error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "broken invariant");
  }
}

TEST(IsolatedCall, AKilledChildIsACrashWithItsSignal) {
  const IsolatedOutcome outcome = RunIsolated(
      []() -> std::string {
        raise(SIGKILL);
        return "unreachable";
      },
      60.0);
  EXPECT_EQ(outcome.status, Status::kCrashed);
  EXPECT_EQ(outcome.signal, SIGKILL);
  EXPECT_NE(DescribeFailure(outcome).find("(signal 9)"), std::string::npos)
      << DescribeFailure(outcome);
}

TEST(IsolatedCall, ASegmentationFaultIsACrash) {
  // Under AddressSanitizer the child reports the fault and aborts: a crash either way.
  const IsolatedOutcome outcome = RunIsolated(
      []() -> std::string {
        raise(SIGSEGV);
        return "unreachable";
      },
      60.0);
  EXPECT_EQ(outcome.status, Status::kCrashed);
  EXPECT_TRUE(outcome.signal != 0 || outcome.exit_code != 0);
}

TEST(IsolatedCall, AnExitWithoutAnAnswerIsACrashWithItsCode) {
  const IsolatedOutcome outcome = RunIsolated(
      []() -> std::string {
        _exit(7);
      },
      60.0);
  EXPECT_EQ(outcome.status, Status::kCrashed);
  EXPECT_EQ(outcome.signal, 0);
  EXPECT_EQ(outcome.exit_code, 7);
  EXPECT_EQ(DescribeFailure(outcome), "exit code 7 without an answer");
}

TEST(IsolatedCall, AnEndlessLoopIsKilledAtTheLimitTimesTheScale) {
  SetIsolationTimeScale(0.5);
  const auto began = std::chrono::steady_clock::now();
  const IsolatedOutcome outcome = RunIsolated(
      []() -> std::string {
        for (;;) pause();
      },
      0.6);
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  SetIsolationTimeScale(1.0);
  EXPECT_EQ(outcome.status, Status::kTimedOut);
  EXPECT_DOUBLE_EQ(outcome.time_limit_s, 0.3);
  EXPECT_EQ(DescribeFailure(outcome), "no answer within 0.3 s");
  EXPECT_GE(waited, 0.3);
  EXPECT_LT(waited, 30.0);  // killed, not waited for
}

TEST(IsolatedCall, IsolationIsOnByDefaultAndCanBeTurnedOff) {
  EXPECT_TRUE(ParserIsolationEnabled());
  SetParserIsolation(false);
  EXPECT_FALSE(ParserIsolationEnabled());
  SetParserIsolation(true);
  EXPECT_TRUE(ParserIsolationEnabled());
}

}  // namespace
}  // namespace nudge
