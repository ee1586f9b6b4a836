// The main of every nudge test executable (instead of gtest_main): googletest's, except
// that a run in which every test selected skipped (GTEST_SKIP) and none failed exits with
// 77, which ctest reports as skipped (SKIP_RETURN_CODE, cmake/NudgeGtestSuites.cmake). A
// run with one test passed or failed exits as googletest's main does.
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const int status = RUN_ALL_TESTS();
  const testing::UnitTest& run = *testing::UnitTest::GetInstance();
  if (status == 0 && run.skipped_test_count() > 0 && run.successful_test_count() == 0 &&
      run.failed_test_count() == 0)
    return 77;
  return status;
}
