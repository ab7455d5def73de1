// Writing the episodes of RunPolicy as CSV files.
#include "runtime/policy_run.h"

#include <filesystem>
#include <system_error>

#include "runtime/output_file.h"
#include "runtime/trajectory_csv.h"

namespace tltl::rt {

Status WritePolicyRuns(const std::string& dir, const PolicyRuns& runs,
                       std::span<const std::string> columns) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    // Only the last component: a missing parent is more likely a typo than a wish.
    if (!fs::create_directory(dir, ec) || ec) {
      return Status::Error(fmt::format("cannot create directory {}: {}", dir,
                                       ec ? ec.message() : "it exists and is not a directory"));
    }
  }
  for (std::size_t r = 0; r < runs.trajectories.size(); ++r) {
    const std::string path = (fs::path(dir) / fmt::format("episode_{}.csv", r)).string();
    if (Status s = WriteTrajectoryCsv(path, runs.trajectories[r], columns); !s.ok()) return s;
  }
  if (runs.robustness.empty()) return Status::Ok();
  std::string text = "episode,robustness\n";
  for (std::size_t r = 0; r < runs.robustness.size(); ++r) {
    fmt::format_to(std::back_inserter(text), "{},{}\n", r, runs.robustness[r]);
  }
  return WriteFileAtomically((fs::path(dir) / "robustness.csv").string(), text);
}

}  // namespace tltl::rt
