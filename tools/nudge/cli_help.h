#pragma once
// The command line's help and its answer to a mistyped option (issue 22's CLI polish):
// a help formatter that shows a flag with its negation as "--push-away, --no-push-away"
// (CLI11 2.1 prints "--push-away,--no-push-away{false}" next to "(default on)"), and the
// nearest known option to an unknown one ("did you mean --time-limit?").

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace nudge::cli {

/// CLI11's formatter with the negated flags' "{false}" left out of the option names.
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option_name(const CLI::Option* option, bool is_positional) const override;
};

/// The option of `known` (long names with their dashes: "--time-limit") nearest to
/// `given` ("--timelimit"): the one with the fewest edits (insertions, deletions,
/// substitutions, transpositions of neighbours) after the dashes of both are left out, at
/// most a third of its length (and at least 2); "" when none is that near.
std::string NearestOption(const std::string& given, const std::vector<std::string>& known);

/// The long names ("--seed") of `command`'s options, help and version flags included.
std::vector<std::string> LongOptionNames(const CLI::App& command);

/// The words of argv that start with "--" and name no option of `command` (the part
/// before '=' of "--x=1"), in order.
std::vector<std::string> UnknownOptions(const CLI::App& command, int argc, const char* const* argv);

}  // namespace nudge::cli
