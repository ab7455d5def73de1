// Reads a state trajectory from a NumPy `.npy` file without a library: the magic `\x93NUMPY`,
// a version (1.0, 2.0 or 3.0), the header's length (2 bytes little-endian in 1.0, 4 in 2.0 and
// 3.0), a Python dict literal `{'descr': '<f8', 'fortran_order': False, 'shape': (n, d), }`,
// then the raw data. Accepted: 2-D float64 or float32, little- or big-endian, C or Fortran
// order, with d the spec's state width.
#pragma once

#include <string>
#include <string_view>

#include "model.h"
#include "trajectory_csv.h"

namespace tltl {

/// True when `bytes` starts with the `.npy` magic.
bool LooksLikeNpy(std::string_view bytes);

/// Parses `bytes` (the contents of `file_name`) against `model`'s layout into `out` (one
/// trajectory of shape[0] rows, no episodes). On failure returns false and sets `error` to
/// `file: error: ...` naming what is wrong: the magic, the version, the header (not a dict,
/// a missing or unknown key, a bad value), the dtype, the shape (not 2-D, a width other than
/// the state's, no rows), data cut short or left over, or a NaN or infinite value (by its
/// row and column, 1-based, and its index `[i, j]`). The declared shape is checked against
/// the file's size before anything is allocated.
bool ParseNpy(const std::string& file_name, std::string_view bytes, const Model& model,
              Trajectory& out, std::string& error);

}  // namespace tltl
