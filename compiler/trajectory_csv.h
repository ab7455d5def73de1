// Reads a state trajectory from CSV: one row per time step. Without a header, one column per
// state component in declaration order; with a header row (`q[0],...,grip`), the components
// are picked by name, other columns are ignored, and an `episode` column splits the rows into
// several episodes (runs of consecutive rows with the same label).
#pragma once

#include <string>
#include <vector>

#include "model.h"

namespace tltl {

/// One episode of a file with an `episode` column: its label and its rows.
struct Episode {
  std::string label;           // the column's text (trimmed)
  std::size_t first_row = 0;   // index of its first row in Trajectory::states
  std::size_t rows = 0;        // at least 1
  std::size_t first_line = 0;  // the file line of its first row
};

struct Trajectory {
  std::size_t rows = 0;
  std::vector<double> states;  // rows x state_dim, row-major
  /// Empty when the file has no `episode` column (all rows are one trajectory); otherwise
  /// the episodes in file order, covering every row.
  std::vector<Episode> episodes;
};

/// Parses `text` (the contents of `file_name`) against `model`'s layout. On failure returns
/// false and sets `error` to `file:line: error: ...` naming the row and column. A leading
/// UTF-8 byte-order mark and blank lines are skipped; cells may be padded with spaces; values
/// must be finite numbers ("not a number", "out of range" and "states must be finite" also
/// in the first row, which is a header only when it names the components exactly or its
/// first cell does not start like a number).
///
/// With a header, each state component is read from the column of its name (a missing one
/// is an error naming it; a name twice is an error); a column named `episode` labels the
/// episodes, whose rows must be contiguous (a label that comes back after another one is an
/// error at that row); every other column is ignored, and when `note` is not null it is set
/// to one `file: note: ...` line naming them (empty when none is ignored).
bool ParseTrajectoryCsv(const std::string& file_name, const std::string& text, const Model& model,
                        Trajectory& out, std::string& error, std::string* note = nullptr);

}  // namespace tltl
