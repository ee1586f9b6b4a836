#include "core/study/study_grid.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "core/util/input_error.h"
#include "core/util/rng.h"
#include "core/util/number_format.h"

namespace nudge {
namespace {

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  for (const char c : text) {
    if (c == ',') {
      out.push_back(current);
      current.clear();
    } else if (c != ' ') {
      current.push_back(c);
    }
  }
  out.push_back(current);
  return out;
}

}  // namespace

std::uint64_t VariantId(const std::string& variant) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : variant) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint64_t TrialSeed(std::uint64_t study_seed, double play, const std::string& variant, int run) {
  return DeriveSeed(study_seed, std::bit_cast<std::uint64_t>(play), VariantId(variant),
                    static_cast<std::uint64_t>(run));
}

std::size_t TrialCount(const StudyGrid& grid) {
  return grid.plays.size() * grid.variants.size() * static_cast<std::size_t>(grid.runs);
}

std::size_t GridIndex(const StudyGrid& grid, const StudyTrialKey& key) {
  return (key.play_index * grid.variants.size() + key.variant_index) * static_cast<std::size_t>(grid.runs) +
         static_cast<std::size_t>(key.run);
}

std::vector<StudyTrialKey> ShardTrials(const StudyGrid& grid, const Shard& shard) {
  std::vector<StudyTrialKey> out;
  std::size_t k = 0;
  for (std::size_t p = 0; p < grid.plays.size(); ++p)
    for (std::size_t v = 0; v < grid.variants.size(); ++v)
      for (int r = 0; r < grid.runs; ++r, ++k)
        if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) == shard.index - 1)
          out.push_back({p, v, r});
  return out;
}

std::optional<Shard> ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  auto number = [](const std::string& s) -> std::optional<int> {
    int v = 0;
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
    return v;
  };
  const auto i = number(text.substr(0, slash));
  const auto n = number(text.substr(slash + 1));
  if (!i || !n || *n < 1 || *i < 1 || *i > *n) return std::nullopt;
  return Shard{*i, *n};
}

std::string ToString(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

std::vector<double> ParsePlayList(const std::string& text, const std::string& key) {
  const std::vector<std::string> items = SplitCommas(text);
  std::vector<double> out;
  std::set<double> seen;
  for (const std::string& item : items) {
    if (item.empty())
      throw InputError("command line", std::nullopt, key,
                       "expected a comma-separated list of plays > 0, got \"" + text + "\"");
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end != item.c_str() + item.size() || !std::isfinite(v) || !(v > 0.0))
      throw InputError("command line", std::nullopt, key,
                       "expected a finite play > 0 (scene units), got \"" + item + "\"");
    if (!seen.insert(v).second)
      throw InputError("command line", std::nullopt, key, "play " + item + " is given twice");
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> ParseNameList(const std::string& text, const std::string& key) {
  const std::vector<std::string> items = SplitCommas(text);
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const std::string& item : items) {
    if (item.empty())
      throw InputError("command line", std::nullopt, key,
                       "expected a comma-separated list of names, got \"" + text + "\"");
    if (!seen.insert(item).second)
      throw InputError("command line", std::nullopt, key, "\"" + item + "\" is given twice");
    out.push_back(item);
  }
  return out;
}

std::string PlayLevelText(double play) {
  std::string text;
  for (int precision = 1; precision <= 17; ++precision) {
    text = FormatSignificant(play, precision);
    if (std::strtod(text.c_str(), nullptr) == play) break;
  }
  return text;
}

}  // namespace nudge
