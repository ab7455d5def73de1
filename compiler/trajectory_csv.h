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
/// false and sets `error` to `file:line: error: ...` naming the row and column. A leading
/// UTF-8 byte-order mark and blank lines are skipped; cells may be padded with spaces; values
/// must be finite numbers ("not a number", "out of range" and "states must be finite" also
/// in the first row, which is a header only when its first cell does not start like a number).
bool ParseTrajectoryCsv(const std::string& file_name, const std::string& text, const Model& model,
                        Trajectory& out, std::string& error);

}  // namespace tltl
