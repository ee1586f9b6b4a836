#pragma once
// The hand-derived ground truth of a bundled scene: the "## Expected outcome" table of its
// README (| part | must move | minimal play (units) | play (units) |), which
// tools/generate_models.py writes next to each scene.yaml. Read by nudge-bench analysis
// and by the tests that check the planner and min-play against it. Header-only.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace nudge {

struct ExpectedPart {
  std::string name;
  bool must_move = false;
  double minimal_play = 0.0;
};

/// The cells of one Markdown table row ("| a | b |" -> {"a", "b"}), blanks trimmed.
inline std::vector<std::string> MarkdownRowCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream row(line.substr(line.rfind('|', 0) == 0 ? 1 : 0));
  std::string cell;
  while (std::getline(row, cell, '|')) {
    const auto b = cell.find_first_not_of(' ');
    const auto e = cell.find_last_not_of(' ');
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}

/// The table's rows in order; empty when the file or the section is missing. Rows whose
/// "must move" is not yes/no (the header, the rule) or whose minimal play is not a number
/// are skipped.
inline std::vector<ExpectedPart> ReadExpectedOutcome(const std::filesystem::path& readme) {
  std::ifstream in(readme);
  std::vector<ExpectedPart> out;
  std::string line;
  bool in_section = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      in_section = line == "## Expected outcome";
      continue;
    }
    if (!in_section || line.rfind("| ", 0) != 0) continue;
    const std::vector<std::string> cells = MarkdownRowCells(line);
    if (cells.size() < 3 || (cells[1] != "yes" && cells[1] != "no")) continue;
    try {
      out.push_back({cells[0], cells[1] == "yes", std::stod(cells[2])});
    } catch (const std::exception&) {
    }
  }
  return out;
}

/// The row of part `name`, or null.
inline const ExpectedPart* FindExpected(const std::vector<ExpectedPart>& rows, const std::string& name) {
  for (const ExpectedPart& row : rows)
    if (row.name == name) return &row;
  return nullptr;
}

}  // namespace nudge
