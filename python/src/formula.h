// One formula of a spec as a Python callable: validates and converts the states array, then
// runs a compiled kernel (loaded from a shared library) or the reference interpreter, with
// the GIL released.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <memory>
#include <string>

#include "frontend_binding.h"

namespace tltl::python {

/// A loaded shared library (dlclose when the last kernel using it goes away).
class Library {
 public:
  /// Opens `path`; throws std::runtime_error with dlerror's text on failure.
  explicit Library(const std::string& path);
  ~Library();
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  /// The symbol `name`; throws std::runtime_error when it is missing.
  void* Symbol(const std::string& name) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  void* handle_ = nullptr;
};

/// The entry points of one formula in a wrapper library.
struct KernelTable {
  double (*value)(const double*, std::size_t) = nullptr;
  void (*batch)(const double*, std::size_t, std::size_t, double*) = nullptr;
  std::size_t (*grad_work_size)(std::size_t) = nullptr;
  double (*grad)(const double*, std::size_t, double*, double*) = nullptr;
  double (*smooth)(const double*, std::size_t, double) = nullptr;
  double (*smooth_grad)(const double*, std::size_t, double, double*, double*) = nullptr;
  // The kernels over time (docs/codegen.md, "The kernels over time").
  void (*signal)(const double*, std::size_t, double*) = nullptr;
  void (*prefix)(const double*, std::size_t, double*) = nullptr;
  void (*signal_batch)(const double*, std::size_t, std::size_t, double*) = nullptr;
  void (*prefix_batch)(const double*, std::size_t, std::size_t, double*) = nullptr;
  // NAME_explain: the value, the step and the atom; flags bit 0 found, bit 1 negated.
  void (*explain)(const double*, std::size_t, double*, std::size_t*, std::size_t*, int*) = nullptr;
  // NAME_monitor on the heap: new (nullptr when out of memory), delete, push, reset.
  void* (*monitor_new)() = nullptr;
  void (*monitor_delete)(void*) = nullptr;
  double (*monitor_push)(void*, const double*) = nullptr;
  void (*monitor_reset)(void*) = nullptr;
  int (*monitor_constant)() = nullptr;  // NAME_monitor::constant_memory
};

/// What NAME_explain (or the interpreter's witness) says decided a value.
struct Explanation {
  double value = 0;
  bool found = false;  // false: a constant decided it, or the value is NaN
  std::size_t step = 0;
  std::size_t atom = 0;
  std::string atom_text;  // the atom's source text ("" when not found)
  bool negated = false;   // the value is minus the atom's
};

using StatesArray = pybind11::array_t<double, pybind11::array::c_style>;

/// A formula callable from Python: `f(states)`, `f.grad(states)`, `f.smooth(states, beta)`,
/// `f.smooth_grad(states, beta)`, `f.signal(states)`, `f.prefix(states)`, `f.explain(states)`
/// (the monitor: monitor.h).
class Formula {
 public:
  /// A compiled formula: the kernels `tltl_py_<name>*` of `library`.
  Formula(std::shared_ptr<const CheckedSpec> spec, std::size_t index,
          std::shared_ptr<Library> library);
  /// An interpreted formula (values only).
  Formula(std::shared_ptr<const CheckedSpec> spec, std::size_t index);

  const std::string& name() const;
  const std::string& text() const;
  bool compiled() const { return library_ != nullptr; }
  std::string Repr() const;

  /// rho(states) for (n, d) states (a float), or each trajectory of (count, n, d) (an array).
  pybind11::object Call(const pybind11::handle& states) const;
  /// (value, gradient) with the gradient in the shape of the states.
  pybind11::tuple Grad(const pybind11::handle& states) const;
  /// The smooth robustness of temperature beta (float or (count,) array).
  pybind11::object Smooth(const pybind11::handle& states, double beta) const;
  /// (smooth value, its gradient).
  pybind11::tuple SmoothGrad(const pybind11::handle& states, double beta) const;

  // The kernels over time (over_time.cc).
  /// rho(phi, t, n-1) for every t: (n,) for (n, d) states, (count, n) for (count, n, d).
  pybind11::array_t<double> Signal(const pybind11::handle& states) const;
  /// rho(phi, 0, t) for every t, shaped as Signal.
  pybind11::array_t<double> Prefix(const pybind11::handle& states) const;
  /// The value of (n, d) states and the atom, step and sign that decided it.
  Explanation Explain(const pybind11::handle& states) const;
  /// One state row, float64: a (d,) array of real numbers.
  pybind11::array_t<double, pybind11::array::c_style> ConvertRow(const pybind11::handle& row) const;

  const CheckedSpec& spec() const { return *spec_; }
  const KernelTable& kernels() const { return k_; }
  std::size_t state_dim() const { return dim_; }
  /// The formula's root in the spec's model (for the interpreter).
  NodeId root() const;

 private:
  /// `states` as float64 C-contiguous (at most one copy), checked against the layout.
  StatesArray Convert(const pybind11::handle& states) const;
  /// The conversion of anything but a float64 C-contiguous array.
  StatesArray ConvertSlow(const pybind11::handle& states) const;
  /// Signal or Prefix.
  pybind11::array_t<double> OverTime(const pybind11::handle& states, bool prefix) const;
  void RequireCompiled(const char* what) const;
  pybind11::tuple GradImpl(const StatesArray& a, bool smooth, double beta) const;

  std::shared_ptr<const CheckedSpec> spec_;
  std::size_t index_;
  std::shared_ptr<Library> library_;  // null: interpreted
  KernelTable k_;
  std::size_t dim_;
  std::string layout_;
};

/// An array's shape as Python prints it: `(5, 8)`, `(8,)`.
std::string ShapeText(const pybind11::array& a);

/// Raises ValueError unless beta is finite and positive.
void CheckBeta(double beta);

}  // namespace tltl::python
