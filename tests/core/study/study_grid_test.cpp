// Trial grid, seeds and shards of a study (core/study/study_grid.h).

#include <set>

#include <gtest/gtest.h>

#include "core/util/input_error.h"
#include "core/util/rng.h"
#include "core/study/study_grid.h"

namespace nudge {
namespace {

TEST(StudyGrid, VariantIdIsFnv1a) {
  // FNV-1a 64-bit reference values (Fowler, Noll, Vo test vectors).
  EXPECT_EQ(VariantId(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(VariantId("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(VariantId("foobar"), 0x85944171f73967e8ull);
}

TEST(StudyGrid, SeedIsTheTrialsOwn) {
  // Written out from the documented formula.
  EXPECT_EQ(TrialSeed(9, 2.5, "+alg2", 3), DeriveSeed(9, std::uint64_t{0x4004000000000000ull}, VariantId("+alg2"), 3));
  // Same trial in two grids ordered differently: same seed; neighbours differ.
  std::set<std::uint64_t> seeds;
  for (const double play : {3.0, 2.0, 1.5})
    for (const char* v : {"naive", "+alg2", "configured"})
      for (int run = 0; run < 4; ++run) seeds.insert(TrialSeed(1, play, v, run));
  EXPECT_EQ(seeds.size(), 36u);
  EXPECT_NE(TrialSeed(1, 3.0, "naive", 0), TrialSeed(2, 3.0, "naive", 0));
}

TEST(StudyGrid, ShardsPartitionTheGridRoundRobin) {
  StudyGrid grid;
  grid.plays = {3, 2, 1};
  grid.variants = {"a", "b"};
  grid.runs = 5;
  ASSERT_EQ(TrialCount(grid), 30u);
  for (const int n : {1, 2, 3, 7, 31}) {
    std::set<std::size_t> all;
    std::size_t total = 0;
    for (int i = 1; i <= n; ++i) {
      const std::vector<StudyTrialKey> keys = ShardTrials(grid, {i, n});
      // Round robin: sizes differ by at most one.
      EXPECT_LE(keys.size(), 30u / n + 1);
      EXPECT_GE(keys.size(), 30u / n);
      for (const StudyTrialKey& k : keys) {
        EXPECT_EQ(static_cast<int>(GridIndex(grid, k) % n), i - 1);
        all.insert(GridIndex(grid, k));
      }
      total += keys.size();
    }
    EXPECT_EQ(total, 30u) << n;
    EXPECT_EQ(all.size(), 30u) << n;
  }
  // Grid order: plays, then variants, then runs.
  EXPECT_EQ(GridIndex(grid, {1, 0, 2}), 12u);
  EXPECT_EQ(GridIndex(grid, {2, 1, 4}), 29u);
}

TEST(StudyGrid, ParseShard) {
  EXPECT_EQ(ParseShard("1/1"), (Shard{1, 1}));
  EXPECT_EQ(ParseShard("3/4"), (Shard{3, 4}));
  for (const char* bad : {"0/2", "3/2", "1/0", "1", "/2", "a/b", "-1/2", "1/2/3", ""})
    EXPECT_FALSE(ParseShard(bad).has_value()) << bad;
  EXPECT_EQ(ToString(Shard{2, 5}), "2/5");
}

TEST(StudyGrid, ParsePlayListNamesTheOption) {
  EXPECT_EQ(ParsePlayList("15,10,7", "--plays"), (std::vector<double>{15, 10, 7}));
  EXPECT_EQ(ParsePlayList("2.5", "--plays"), (std::vector<double>{2.5}));
  for (const char* bad : {"", "1,", ",1", "-1", "0", "1,x", "nan", "inf", "2,2"}) {
    try {
      ParsePlayList(bad, "--plays");
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "--plays") << bad;
    }
  }
  EXPECT_THROW(ParseNameList("a,,b", "--variants"), InputError);
  EXPECT_THROW(ParseNameList("a,a", "--variants"), InputError);
}

TEST(StudyGrid, PlayTextRoundTrips) {
  EXPECT_EQ(PlayLevelText(2.5), "2.5");
  EXPECT_EQ(PlayLevelText(15), "15");
  EXPECT_EQ(PlayLevelText(0.1), "0.1");
  EXPECT_EQ(std::stod(PlayLevelText(1.0 / 3.0)), 1.0 / 3.0);
}

}  // namespace
}  // namespace nudge
