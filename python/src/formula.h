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
};

using StatesArray = pybind11::array_t<double, pybind11::array::c_style>;

/// A formula callable from Python: `f(states)`, `f.grad(states)`, `f.smooth(states, beta)`,
/// `f.smooth_grad(states, beta)`.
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

 private:
  /// `states` as float64 C-contiguous (at most one copy), checked against the layout.
  StatesArray Convert(const pybind11::handle& states) const;
  /// The conversion of anything but a float64 C-contiguous array.
  StatesArray ConvertSlow(const pybind11::handle& states) const;
  void RequireCompiled(const char* what) const;
  pybind11::tuple GradImpl(const StatesArray& a, bool smooth, double beta) const;

  std::shared_ptr<const CheckedSpec> spec_;
  std::size_t index_;
  std::shared_ptr<Library> library_;  // null: interpreted
  KernelTable k_;
  std::size_t dim_;
  std::string layout_;
};

/// Raises ValueError unless beta is finite and positive.
void CheckBeta(double beta);

}  // namespace tltl::python
