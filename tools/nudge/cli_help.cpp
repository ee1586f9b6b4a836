#include "tools/nudge/cli_help.h"

#include <algorithm>

namespace nudge::cli {
namespace {

std::string WithoutDashes(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != '-' && c != '_') out += c;
  return out;
}

/// Optimal string alignment distance (Damerau-Levenshtein without repeated edits of one
/// substring).
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

std::string HelpFormatter::make_option_name(const CLI::Option* option, bool is_positional) const {
  std::string name = CLI::Formatter::make_option_name(option, is_positional);
  // "--push-away,--no-push-away{false}" -> "--push-away, --no-push-away"
  for (std::size_t open = name.find('{'); open != std::string::npos; open = name.find('{')) {
    const std::size_t close = name.find('}', open);
    if (close == std::string::npos) break;
    name.erase(open, close - open + 1);
  }
  for (std::size_t comma = name.find(','); comma != std::string::npos; comma = name.find(',', comma + 2))
    if (comma + 1 < name.size() && name[comma + 1] != ' ') name.insert(comma + 1, " ");
  return name;
}

std::string NearestOption(const std::string& given, const std::vector<std::string>& known) {
  const std::string g = WithoutDashes(given);
  std::string best;
  std::size_t best_distance = 0;
  for (const std::string& k : known) {
    const std::string plain = WithoutDashes(k);
    const std::size_t distance = EditDistance(g, plain);
    const std::size_t allowed = std::max<std::size_t>(2, plain.size() / 3);
    if (distance > allowed) continue;
    if (best.empty() || distance < best_distance) {
      best = k;
      best_distance = distance;
    }
  }
  return best;
}

std::vector<std::string> LongOptionNames(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options())
    for (const std::string& l : option->get_lnames()) names.push_back("--" + l);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::vector<std::string> UnknownOptions(const CLI::App& command, int argc, const char* const* argv) {
  const std::vector<std::string> known = LongOptionNames(command);
  std::vector<std::string> out;
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    if (word == "--") break;
    if (word.rfind("--", 0) != 0 || word.size() < 3) continue;
    word = word.substr(0, word.find('='));
    if (!std::binary_search(known.begin(), known.end(), word)) out.push_back(word);
  }
  return out;
}

}  // namespace nudge::cli
