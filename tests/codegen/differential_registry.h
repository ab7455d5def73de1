// The registry of generated kernels the differential test calls: each registry_K.cc
// (written by tltl_random_specs) adds the kernels of one generated spec.
#pragma once

#include <cstddef>
#include <vector>

namespace tltl::test {

/// What NAME_explain returned, copied out of the header's own Explanation type.
struct ExplainResult {
  double value;
  bool found;
  std::size_t step, atom;
  bool negated;
};

struct KernelEntry {
  const char* spec;     // file name of the spec, in the generated folder
  const char* formula;  // the formula's name
  double (*single)(const double* states, std::size_t n);
  void (*batch)(const double* states, std::size_t n, std::size_t count, double* out);
  // The gradient and smooth kernels (docs/gradients.md).
  double (*grad)(const double* states, std::size_t n, double* grad, double* work);
  double (*smooth)(const double* states, std::size_t n, double beta);
  double (*smooth_grad)(const double* states, std::size_t n, double beta, double* grad,
                        double* work);
  std::size_t (*grad_work_size)(std::size_t n);
  // The kernels over time: out[t] for t < n.
  void (*signal)(const double* states, std::size_t n, double* out);
  void (*prefix)(const double* states, std::size_t n, double* out);
  void (*signal_batch)(const double* states, std::size_t n, std::size_t count, double* out);
  void (*prefix_batch)(const double* states, std::size_t n, std::size_t count, double* out);
  // A fresh NAME_monitor fed rows 0..n-1 (out[t] after row t), then reset and fed row 0 again
  // (`again`).
  void (*monitor)(const double* states, std::size_t n, double* out, double* again);
  bool monitor_constant;  // NAME_monitor keeps constant memory
  ExplainResult (*explain)(const double* states, std::size_t n);
};

/// Every registered kernel.
inline std::vector<KernelEntry>& Registry() {
  static std::vector<KernelEntry> entries;
  return entries;
}

struct Registrar {
  Registrar(const KernelEntry* entries, std::size_t count) {
    Registry().insert(Registry().end(), entries, entries + count);
  }
};

}  // namespace tltl::test
