#include "core/util/input_error.h"

namespace nudge {
namespace {

std::string format(const std::string& file, const std::optional<int>& line,
                   const std::string& key, const std::string& message) {
  std::string out;
  out.append(file);
  if (line) out.append(":").append(std::to_string(*line));
  if (!out.empty()) out.append(": ");
  if (!key.empty()) out.append(key).append(": ");
  out.append(message);
  return out;
}

}  // namespace

InputError::InputError(std::string file, std::optional<int> line, std::string key,
                       std::string message)
    : std::runtime_error(format(file, line, key, message)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      message_(std::move(message)) {}

}  // namespace nudge
