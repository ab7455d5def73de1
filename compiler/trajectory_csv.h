// Reads a state trajectory from CSV: one row per time step, one column per state component
// in declaration order, an optional header row naming the components (`q[0],...,grip`).
#pragma once

#include <string>
#include <vector>

#include "model.h"

namespace tltl {

struct Trajectory {
  std::size_t rows = 0;
  std::vector<double> states;  // rows x state_dim, row-major
};

/// Parses `text` (the contents of `file_name`) against `model`'s layout. On failure returns
/// false and sets `error` to `file:line: error: ...` naming the row and column. Blank lines
/// are skipped; cells may be padded with spaces; values must be finite numbers.
bool ParseTrajectoryCsv(const std::string& file_name, const std::string& text, const Model& model,
                        Trajectory& out, std::string& error);

}  // namespace tltl
