// The online monitor of one formula from Python: m = f.monitor(); m.push(row) returns the
// robustness of the rows pushed so far (NAME_monitor of a compiled spec; for an interpreted
// one, the interpreter on the kept rows).
#pragma once

#include <pybind11/pybind11.h>

#include <cstddef>
#include <memory>
#include <vector>

#include "formula.h"

namespace tltl::python {

class Monitor {
 public:
  /// A fresh monitor of `formula` (which it keeps alive, and its kernel library loaded).
  explicit Monitor(std::shared_ptr<const Formula> formula);
  ~Monitor();
  Monitor(const Monitor&) = delete;
  Monitor& operator=(const Monitor&) = delete;

  /// Takes the next state row, a (state_dim,) array; returns rho(phi, 0, t) after row t.
  double Push(const pybind11::handle& row);
  /// Forgets every row.
  void Reset();
  /// The rows pushed since the start or the last reset.
  std::size_t count() const { return count_; }
  /// True when the monitor keeps constant state (docs/codegen.md, "The kernels over time");
  /// an interpreted formula's monitor keeps every row.
  bool constant_memory() const;
  const Formula& formula() const { return *formula_; }

 private:
  std::shared_ptr<const Formula> formula_;
  void* kernel_ = nullptr;    // compiled: the NAME_monitor
  std::vector<double> rows_;  // interpreted: the rows so far
  std::size_t count_ = 0;
};

}  // namespace tltl::python
