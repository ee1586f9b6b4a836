#pragma once
// Guards of the scene reader (core/scene/scene_file.h) against its YAML parser, yaml-cpp 0.7,
// which loops forever, allocates without end or crashes on some malformed texts (the fuzz
// target keeps finding them). The texts it is known to fail on are refused before it sees
// them, with an InputError naming the file and line; every other text is first parsed in a
// child process with a time limit (core/util/isolated_call.h), so that a failure found
// later is reported as bad input too, never as a hung or crashed nudge.

#include <string>

namespace nudge {

/// `file_text`, the text of the scene file `file`, as yaml-cpp is to parse it (each lone
/// carriage return a line feed, as YAML counts it and yaml-cpp does not). Throws InputError
/// when the text has a control character, a ',' that starts a line's value or nesting deeper
/// than 100 levels (with the prechecks on), or when yaml-cpp did not finish on it or crashed
/// in the child process. A YAML syntax error is left to the caller's parse, which reports
/// its line.
std::string TextYamlCppCanParse(const std::string& file, const std::string& file_text);

/// Whether the texts yaml-cpp is known to loop or crash on are refused before it sees them
/// (control characters; a ',' starting a line's value; nesting deeper than 100 levels):
/// default true. Tests turn it off to check that the parser's isolation
/// (core/util/isolated_call.h) still catches them.
void SetYamlPrechecks(bool enabled);

}  // namespace nudge
