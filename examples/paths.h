// The end-effector paths of scored episodes as gnuplot data, and the state offsets of a
// spec's fields looked up by name (instead of literal offsets).
#ifndef TLTL_EXAMPLES_PATHS_H_
#define TLTL_EXAMPLES_PATHS_H_

#include <cstddef>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "runtime/policy_run.h"

namespace tltl::examples {

/// Returns the offset of the field `name` in a generated header's `NAMESPACE::fields` table,
/// or nothing when the spec has no such field.
template <class FieldTable>
constexpr std::optional<std::size_t> FieldOffset(const FieldTable& fields, std::string_view name) {
  for (const auto& field : fields) {
    if (std::string_view(field.name) == name) return field.offset;
  }
  return std::nullopt;
}

/// Returns one line `R v1 v2 ...` per state of every episode R, with the state components
/// `columns` (shortest round-trip values), and two blank lines after each episode (a gnuplot
/// data block per episode, `index R`).
inline std::string PathsText(const rt::PolicyRuns& runs, std::span<const std::size_t> columns) {
  std::string text;
  for (std::size_t r = 0; r < runs.trajectories.size(); ++r) {
    const rt::Trajectory& t = runs.trajectories[r];
    for (std::size_t s = 0; s < t.num_states(); ++s) {
      fmt::format_to(std::back_inserter(text), "{}", r);
      for (const std::size_t c : columns)
        fmt::format_to(std::back_inserter(text), " {}", t.state(s)[static_cast<Eigen::Index>(c)]);
      text += '\n';
    }
    text += "\n\n";
  }
  return text;
}

}  // namespace tltl::examples

#endif  // TLTL_EXAMPLES_PATHS_H_
