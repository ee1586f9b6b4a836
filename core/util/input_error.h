#pragma once
// Errors in what a user gave nudge: a scene file, a mesh, a command-line value.
//
// Every message names where the problem is: the file, the YAML line when there is
// one, and the key or part, formatted as `file:line: key: message`
// (`file: key: message` without a line, `file: message` without a key).

#include <optional>
#include <stdexcept>
#include <string>

namespace nudge {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::optional<int> line, std::string key, std::string message);

  const std::string& file() const { return file_; }
  const std::optional<int>& line() const { return line_; }
  const std::string& key() const { return key_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::optional<int> line_;
  std::string key_;
  std::string message_;
};

}  // namespace nudge
