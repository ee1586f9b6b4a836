#include "core/scene/yaml_guards.h"

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "core/util/input_error.h"
#include "core/util/isolated_call.h"

namespace nudge {
namespace {

/// yaml-cpp 0.7 loops forever on more malformed input than the ',' lines below (runs of
/// anchors and quotes: the fuzz target keeps finding them) and could crash, so the text is
/// first parsed in a child process with a time limit (core/util/isolated_call.h): 10 s, plus 1 s
/// per 100 kB, for what takes milliseconds. Only text that parser finishes on is parsed in
/// this process. A YAML syntax error is left to that second parse, which reports its line.
void CheckYamlParserFinishes(const std::string& file, const std::string& text) {
  if (!ParserIsolationEnabled()) return;
  const IsolatedOutcome outcome = RunIsolated(
      [&] {
        try {
          YAML::LoadAll(text);
        } catch (const YAML::Exception&) {
        }
        return std::string();
      },
      10.0 + static_cast<double>(text.size()) / 1e5);
  if (outcome.status == IsolatedOutcome::Status::kFinished) return;
  const std::string what =
      outcome.status == IsolatedOutcome::Status::kTimedOut ? "did not finish" : "crashed";
  throw InputError(file, std::nullopt, "",
                   "the YAML parser (yaml-cpp) " + what + " on this file (" +
                       DescribeFailure(outcome) +
                       "): it is not well-formed YAML; check its quotes, tags (!name), anchors (&name), "
                       "aliases (*name) and brackets");
}

/// YAML allows no control characters but tab, line feed and carriage return (YAML 1.2,
/// 5.1: c-printable); yaml-cpp 0.7 reads some and then loops or allocates without end (the
/// fuzzer's NUL bytes before a ','; a 7-byte file that took 3 GB in 10 s). Returns the
/// 1-based line and column (in bytes) of the first one, and the byte.
struct ControlCharacter {
  int line = 0, column = 0;
  unsigned char byte = 0;
};
std::optional<ControlCharacter> FirstControlCharacter(const std::string& text) {
  int line = 1, column = 0;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
    } else if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F) {
      return ControlCharacter{line, column, c};
    }
  }
  return std::nullopt;
}

/// yaml-cpp 0.7 loops forever on a ',' that begins a line's content outside any [list] or
/// {map}, also after node properties or a quoted value (found by the fuzzer: ",):",
/// "  g: [0]\n,parts:", "&obj,", "!fr, mms", "\"\",clr", "\"a\"\"b\", Y" never return). In block context a
/// value cannot start with ',' (it only separates the entries of a flow collection), and a
/// quoted value that begins a line cannot be followed by one, so such a line is refused
/// before yaml-cpp sees it. (A continuation line of a multi-line value starting with ',' is
/// refused too: scene files have none.) Quotes and comments are skipped; an anchor (&name)
/// or a tag (!name, !<uri>) at the start of a line's content is stepped over. Returns the
/// 1-based line of the offending ',', if any.
std::optional<int> LineStartingWithComma(const std::string& text) {
  enum class Content { kStart, kAfterQuoted, kOther };  // of this line, so far
  int line = 1, flow_depth = 0;
  char quote = 0;                // the open quote, or 0
  bool quote_at_start = false;   // the open quote began the line's content
  Content content = Content::kStart;
  char previous = '\n';
  const std::size_t n = text.size();
  // Where a property token starting at i + 1 ends (its last character).
  const auto property_end = [&](std::size_t i) {
    if (text[i] == '!' && i + 1 < n && text[i + 1] == '<') {
      const std::size_t close = text.find_first_of(">\n", i + 2);
      return close == std::string::npos ? n - 1 : (text[close] == '>' ? close : close - 1);
    }
    std::size_t j = i;
    while (j + 1 < n && std::strchr(" \t\r\n,[]{}", text[j + 1]) == nullptr) ++j;
    return j;
  };
  for (std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0; i < n; ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      content = Content::kStart;
      previous = c;
      continue;
    }
    const bool blank = c == ' ' || c == '\t' || c == '\r';
    if (quote != 0) {
      if (c == quote) {  // '' inside '...' reopens at once: harmless here
        quote = 0;
        content = quote_at_start ? Content::kAfterQuoted : Content::kOther;
        previous = c;
        continue;
      }
      if (c == '\\' && quote == '"') ++i;
    } else if (blank) {
    } else if (c == ',' && flow_depth == 0 && content != Content::kOther) {
      return line;
    } else if (c == '#' && (std::isspace(static_cast<unsigned char>(previous)) || content == Content::kStart)) {
      while (i + 1 < n && text[i + 1] != '\n') ++i;
      continue;
    } else if ((c == '&' || c == '!') && flow_depth == 0 && content == Content::kStart) {
      i = property_end(i);
      previous = text[i];
      continue;
    } else if ((c == '"' || c == '\'') &&
               (content != Content::kOther || std::strchr(" \t[{,:-?", previous) != nullptr)) {
      quote = c;
      // A quote right after a quoted value that starts the line (`"a""b", c`) counts as
      // starting it too: yaml-cpp loops on a ',' after that as well.
      quote_at_start = content != Content::kOther;
      content = Content::kOther;
    } else {
      if (c == '[' || c == '{') {
        ++flow_depth;
      } else if ((c == ']' || c == '}') && flow_depth > 0) {
        --flow_depth;
      }
      content = Content::kOther;
    }
    previous = c;
  }
  return std::nullopt;
}

/// yaml-cpp 0.7 reads nested lists and maps by recursion, a few stack frames a level: a file
/// nested 100,000 deep ("[[[[..." or "- - - - ...") overflowed the stack, and all the user
/// learnt was that the parser crashed. A scene nests 8 deep at most
/// (parts[i].pose.rotation.axis_angle.axis[j] under the top map), so deeper than
/// kMaxYamlNesting is refused before the parser runs. The depth at a place is the [ and {
/// open there (outside quotes and comments) plus the block levels: the indentations of the
/// lines enclosing it (a stack, as the parser keeps them) and each "- " or "? " that starts
/// a line's content (an entry nested in the line's own entry). Returns the 1-based line
/// where the depth first exceeds the limit.
constexpr int kMaxYamlNesting = 100;
std::optional<int> LineNestedTooDeep(const std::string& text) {
  std::vector<std::size_t> indents;
  int line = 1, flow_depth = 0;
  char quote = 0;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++line) {
    std::size_t j = i;
    int depth = 0;
    if (quote == 0 && flow_depth == 0) {
      while (j < n && text[j] == ' ') ++j;
      if (j < n && text[j] != '\n' && text[j] != '\r' && text[j] != '#') {
        while (!indents.empty() && indents.back() >= j - i) indents.pop_back();
        indents.push_back(j - i);
      }
      depth = static_cast<int>(indents.size());
      while (j + 1 < n && (text[j] == '-' || text[j] == '?') && text[j + 1] == ' ') {
        ++depth;
        j += 2;
        while (j < n && text[j] == ' ') ++j;
      }
    } else {
      depth = static_cast<int>(indents.size());
    }
    if (depth > kMaxYamlNesting) return line;
    char previous = ' ';
    for (; j < n && text[j] != '\n'; ++j) {
      const char c = text[j];
      if (quote != 0) {
        if (c == quote) quote = 0;
        else if (c == '\\' && quote == '"') ++j;
      } else if (c == '#' && (previous == ' ' || previous == '\t')) {
        while (j + 1 < n && text[j + 1] != '\n') ++j;
      } else if ((c == '"' || c == '\'') && std::strchr(" \t[{,:-?", previous) != nullptr) {
        quote = c;
      } else if (c == '[' || c == '{') {
        if (depth + ++flow_depth > kMaxYamlNesting) return line;
      } else if ((c == ']' || c == '}') && flow_depth > 0) {
        --flow_depth;
      }
      previous = c;
    }
    i = j + 1;
  }
  return std::nullopt;
}

std::atomic<bool> g_yaml_prechecks{true};

/// Refuses the texts yaml-cpp is known to loop on or crash on (the checks above).
void RefuseWhatYamlCppLoopsOn(const std::string& file, const std::string& text) {
  if (const std::optional<ControlCharacter> control = FirstControlCharacter(text)) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", control->byte);
    throw InputError(file, control->line, "",
                     "column " + std::to_string(control->column) + ": the control character " + byte +
                         " is not allowed in YAML (only tab, line feed and carriage return are); is "
                         "this a scene file?");
  }
  if (const std::optional<int> line = LineStartingWithComma(text))
    throw InputError(file, line, "",
                     "a ',' cannot start a line outside a [list] or {map}, nor follow an anchor, a "
                     "tag or a quoted value that starts it (it only separates their entries)");
  if (const std::optional<int> line = LineNestedTooDeep(text))
    throw InputError(file, line, "",
                     "lists and maps are nested more than " + std::to_string(kMaxYamlNesting) +
                         " levels deep here (a scene needs 8 at most): nudge's YAML parser cannot "
                         "read deeper nesting");
}

/// YAML counts a lone carriage return as a line break (YAML 1.2, 5.4), as files from old
/// Macs end their lines, but yaml-cpp 0.7 does not (such a scene was one line, and "illegal
/// map value" all it said). Each lone CR becomes a line feed, so the lines stay the file's.
std::string WithLineFeeds(std::string text) {
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) text[i] = '\n';
  return text;
}

}  // namespace

std::string TextYamlCppCanParse(const std::string& file, const std::string& file_text) {
  const std::string text = WithLineFeeds(file_text);
  if (g_yaml_prechecks.load()) RefuseWhatYamlCppLoopsOn(file, text);
  CheckYamlParserFinishes(file, text);
  return text;
}

void SetYamlPrechecks(bool enabled) { g_yaml_prechecks.store(enabled); }

}  // namespace nudge
