#pragma once
// A repeatable option that takes one value per use ("--active a:1 --active b:2"): a vector
// option in CLI11 otherwise takes every word after it, so "--frame housing a.step" would
// take the positional a.step as a second instance.

#include <string>

#include <CLI/CLI.hpp>

namespace nudge::cli {

/// `option` (a vector option) shown as `type_name` and taking one value per use, every use
/// kept; returns it, for further settings.
inline CLI::Option* OneValuePerUse(CLI::Option* option, const std::string& type_name) {
  return option->type_name(type_name)->expected(1)->allow_extra_args(false)->take_all();
}

}  // namespace nudge::cli
