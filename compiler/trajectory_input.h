// Reads the trajectory that `tltlc eval` and `tltlc plot` take: a file path or `-` for
// standard input, holding a CSV (trajectory_csv.h) or a NumPy `.npy` array (npy_reader.h),
// told apart by the `.npy` magic bytes (or a `.npy` file name).
#pragma once

#include <string>

#include "model.h"
#include "trajectory_csv.h"

namespace tltl {

/// Reads and parses `path` ("-": standard input, named `<stdin>` in messages) against
/// `model`'s layout. On failure returns false with `error` set to the whole message
/// (`file: error: ...` or `file:line: error: ...`). `note` is set to a line to print on
/// standard error (the CSV columns that were ignored), or cleared.
bool ReadTrajectory(const std::string& path, const Model& model, Trajectory& out,
                    std::string& error, std::string& note);

}  // namespace tltl
