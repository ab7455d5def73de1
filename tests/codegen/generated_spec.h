// The generated random specs the differential, gradient and over-time tests check their
// kernels on, compiled by the front end once each (the model holds the interpreter's
// meaning), how a kernel's value is compared with the interpreter's, and the trajectories
// on a coarse grid (ties) they run on.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "diagnostics.h"
#include "frontend.h"
#include "model.h"

namespace tltl::test {

struct LoadedSpec {
  std::unique_ptr<SourceFile> file;
  Model model;
};

/// The spec `name` of the generated folder (TLTL_GENERATED_SPEC_DIR), compiled on first use;
/// a read or compile error is a test failure.
inline const LoadedSpec& Load(const std::string& name) {
  static std::map<std::string, std::unique_ptr<LoadedSpec>> cache;
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<LoadedSpec>();
    std::string text, error;
    std::string path = std::string(TLTL_GENERATED_SPEC_DIR) + "/" + name;
    if (!ReadFile(path, text, error)) ADD_FAILURE() << path << ": " << error;
    slot->file = std::make_unique<SourceFile>(name, text);
    Diagnostics diags(*slot->file);
    if (!CompileSpec(*slot->file, diags, slot->model)) ADD_FAILURE() << diags.Render();
  }
  return *slot;
}

/// A kernel's value against the interpreter's: both NaN, equal, or within 1e-12 relative (the
/// atoms' arithmetic may be contracted differently).
inline bool Agree(double kernel, double oracle) {
  if (std::isnan(kernel) || std::isnan(oracle)) return std::isnan(kernel) && std::isnan(oracle);
  if (kernel == oracle) return true;
  return std::fabs(kernel - oracle) <= 1e-12 * std::max(std::fabs(kernel), std::fabs(oracle));
}

/// n rows of `dim` values on a grid of 0.25 in [-1.25, 1.25], so that atoms tie often.
inline std::vector<double> GridStates(std::mt19937_64& rng, std::size_t n, std::size_t dim) {
  std::uniform_int_distribution<int> grid(-5, 5);
  std::vector<double> s(n * dim);
  for (double& v : s) v = 0.25 * grid(rng);
  return s;
}

}  // namespace tltl::test
