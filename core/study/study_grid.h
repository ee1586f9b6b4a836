#pragma once
// The trials of a study (`nudge study`): every (play level, variant, run index), the
// seed of each, and which trials a shard runs.
//
// Seed of a trial: DeriveSeed(study_seed, bits(play), VariantId(variant), run) with
// bits(play) the IEEE 754 bit pattern of the play level (a double) and VariantId the
// 64-bit FNV-1a hash of the variant's name: a function of the trial's own identity only,
// so it does not change when play levels or variants are added, removed or reordered, or
// when the study is sharded.
//
// Grid order: play levels in the order given, then variants in the order given, then run
// 0..runs-1; trial k of that order belongs to shard (k mod N) + 1 of N (round robin, so
// every shard gets a mix of easy and hard cells).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nudge {

struct StudyGrid {
  std::vector<double> plays;          ///< > 0, scene units, distinct
  std::vector<std::string> variants;  ///< distinct
  int runs = 0;                       ///< >= 1
  std::uint64_t seed = 1;             ///< the study seed
};

/// One trial of the grid.
struct StudyTrialKey {
  std::size_t play_index = 0;
  std::size_t variant_index = 0;
  int run = 0;
  bool operator==(const StudyTrialKey&) const = default;
};

/// I of N (1 <= index <= count).
struct Shard {
  int index = 1;
  int count = 1;
  bool operator==(const Shard&) const = default;
};

/// FNV-1a (64-bit) of the name.
std::uint64_t VariantId(const std::string& variant);
/// The trial's seed (see the header comment).
std::uint64_t TrialSeed(std::uint64_t study_seed, double play, const std::string& variant, int run);

std::size_t TrialCount(const StudyGrid& grid);
/// Position of a key in grid order.
std::size_t GridIndex(const StudyGrid& grid, const StudyTrialKey& key);
/// Every trial of `shard`, in grid order.
std::vector<StudyTrialKey> ShardTrials(const StudyGrid& grid, const Shard& shard);

/// "I/N" with 1 <= I <= N; nullopt otherwise.
std::optional<Shard> ParseShard(const std::string& text);
std::string ToString(const Shard& shard);

/// "15,10,7": a comma-separated list of finite numbers > 0, at least one, no repeats.
/// Throws InputError naming `key` (e.g. "--plays") and what is wrong.
std::vector<double> ParsePlayList(const std::string& text, const std::string& key);
/// A comma-separated list of names, at least one, no repeats, no empty names; throws
/// InputError naming `key`.
std::vector<std::string> ParseNameList(const std::string& text, const std::string& key);

/// Shortest decimal text that reads back as `play` ("2.5", "0.1").
std::string PlayLevelText(double play);

}  // namespace nudge
