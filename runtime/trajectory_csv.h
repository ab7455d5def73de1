// Trajectory CSV: the states of a trajectory in the format `tltlc eval` reads (one row per
// time step, one column per state component, a header naming the components).
#ifndef TLTL_RUNTIME_TRAJECTORY_CSV_H_
#define TLTL_RUNTIME_TRAJECTORY_CSV_H_

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "runtime/status.h"
#include "runtime/trajectory.h"

namespace tltl::rt {

/// Returns the column names of a state layout as docs/language.md spells them: a field `q`
/// of size 3 gives `q[0],q[1],q[2]`, a field of size 1 its plain name (`grip`). `fields` is a
/// generated header's `NAMESPACE::fields` table (or anything with `.name` and `.size`). A
/// vector field declared as `x[1]` is indistinguishable there and is named `x`.
template <class FieldTable>
std::vector<std::string> StateColumns(const FieldTable& fields) {
  std::vector<std::string> columns;
  for (const auto& field : fields) {
    if (field.size == 1) {
      columns.emplace_back(field.name);
      continue;
    }
    for (std::size_t i = 0; i < field.size; ++i) {
      columns.push_back(fmt::format("{}[{}]", field.name, i));
    }
  }
  return columns;
}

/// Returns the CSV text of the states s_0 .. s_N of `trajectory`: the header `columns`
/// joined by commas, then one row per state, each value in the shortest form that reads back
/// to the same double. Fails when columns.size() != trajectory.state_dim() or a state is not
/// finite (tltlc eval rejects those), naming the row and column.
StatusOr<std::string> TrajectoryCsv(const Trajectory& trajectory,
                                    std::span<const std::string> columns);

/// Writes TrajectoryCsv(trajectory, columns) to `path` (a temporary, then rename). Fails like
/// TrajectoryCsv and OutputFile.
Status WriteTrajectoryCsv(const std::string& path, const Trajectory& trajectory,
                          std::span<const std::string> columns);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_TRAJECTORY_CSV_H_
