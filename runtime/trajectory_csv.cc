// Trajectory CSV: formatting the states of a trajectory for `tltlc eval`.
#include "runtime/trajectory_csv.h"

#include <cmath>

#include "runtime/output_file.h"

namespace tltl::rt {

StatusOr<std::string> TrajectoryCsv(const Trajectory& trajectory,
                                    std::span<const std::string> columns) {
  if (columns.size() != trajectory.state_dim()) {
    return Status::Error(fmt::format("{} column names for a state of {} components", columns.size(),
                                     trajectory.state_dim()));
  }
  std::string text;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c > 0) text += ',';
    text += columns[c];
  }
  text += '\n';
  const std::size_t n = trajectory.state_dim();
  const double* states = trajectory.states_data();
  for (std::size_t t = 0; t < trajectory.num_states(); ++t) {
    for (std::size_t c = 0; c < n; ++c) {
      const double v = states[t * n + c];
      if (!std::isfinite(v)) {
        return Status::Error(fmt::format("state {}, column {} ({}) is {}; states must be finite", t,
                                         c + 1, columns[c], v));
      }
      if (c > 0) text += ',';
      fmt::format_to(std::back_inserter(text), "{}", v);
    }
    text += '\n';
  }
  return text;
}

Status WriteTrajectoryCsv(const std::string& path, const Trajectory& trajectory,
                          std::span<const std::string> columns) {
  StatusOr<std::string> text = TrajectoryCsv(trajectory, columns);
  if (!text.ok()) return Status::Error(fmt::format("{}: {}", path, text.status().message()));
  return WriteFileAtomically(path, *text);
}

}  // namespace tltl::rt
