// The registry of generated kernels the differential test calls: each registry_K.cc
// (written by tltl_random_specs) adds the kernels of one generated spec.
#pragma once

#include <cstddef>
#include <vector>

namespace tltl::test {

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
