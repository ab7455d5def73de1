// One formula as a Python callable: conversion, shape checks and the kernel calls.
#include "formula.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "interpreter.h"

namespace py = pybind11;

namespace tltl::python {

std::string ShapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    if (i > 0) s += ", ";
    s += std::to_string(a.shape(i));
  }
  return s + (a.ndim() == 1 ? ",)" : ")");
}

namespace {

template <typename F>
F Lookup(const Library& lib, const std::string& name) {
  return reinterpret_cast<F>(lib.Symbol(name));
}

}  // namespace

Library::Library(const std::string& path) : path_(path) {
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw std::runtime_error(fmt::format("cannot load {}: {}", path, dlerror()));
}

Library::~Library() {
  if (handle_) dlclose(handle_);
}

void* Library::Symbol(const std::string& name) const {
  dlerror();
  void* p = dlsym(handle_, name.c_str());
  if (!p) throw std::runtime_error(fmt::format("{} has no symbol {}", path_, name));
  return p;
}

Formula::Formula(std::shared_ptr<const CheckedSpec> spec, std::size_t index,
                 std::shared_ptr<Library> library)
    : spec_(std::move(spec)), index_(index), library_(std::move(library)) {
  dim_ = spec_->model.state_dim;
  layout_ = spec_->Layout();
  const std::string base = "tltl_py_" + name();
  k_.value = Lookup<decltype(k_.value)>(*library_, base);
  k_.batch = Lookup<decltype(k_.batch)>(*library_, base + "_batch");
  k_.grad_work_size = Lookup<decltype(k_.grad_work_size)>(*library_, base + "_grad_work_size");
  k_.grad = Lookup<decltype(k_.grad)>(*library_, base + "_grad");
  k_.smooth = Lookup<decltype(k_.smooth)>(*library_, base + "_smooth");
  k_.smooth_grad = Lookup<decltype(k_.smooth_grad)>(*library_, base + "_smooth_grad");
  k_.signal = Lookup<decltype(k_.signal)>(*library_, base + "_signal");
  k_.prefix = Lookup<decltype(k_.prefix)>(*library_, base + "_prefix");
  k_.signal_batch = Lookup<decltype(k_.signal_batch)>(*library_, base + "_signal_batch");
  k_.prefix_batch = Lookup<decltype(k_.prefix_batch)>(*library_, base + "_prefix_batch");
  k_.explain = Lookup<decltype(k_.explain)>(*library_, base + "_explain");
  k_.monitor_new = Lookup<decltype(k_.monitor_new)>(*library_, base + "_monitor_new");
  k_.monitor_delete = Lookup<decltype(k_.monitor_delete)>(*library_, base + "_monitor_delete");
  k_.monitor_push = Lookup<decltype(k_.monitor_push)>(*library_, base + "_monitor_push");
  k_.monitor_reset = Lookup<decltype(k_.monitor_reset)>(*library_, base + "_monitor_reset");
  k_.monitor_constant =
      Lookup<decltype(k_.monitor_constant)>(*library_, base + "_monitor_constant");
}

Formula::Formula(std::shared_ptr<const CheckedSpec> spec, std::size_t index)
    : spec_(std::move(spec)), index_(index) {
  dim_ = spec_->model.state_dim;
  layout_ = spec_->Layout();
}

const std::string& Formula::name() const { return spec_->model.outputs[index_].name; }
NodeId Formula::root() const { return spec_->model.outputs[index_].root; }
const std::string& Formula::text() const { return spec_->model.outputs[index_].text; }

std::string Formula::Repr() const {
  return fmt::format("<tltl formula {}.{} = {} ({})>", spec_->model.name, name(), text(),
                     compiled() ? "compiled" : "interpreted");
}

StatesArray Formula::Convert(const py::handle& states) const {
  // (A default-constructed array_t would allocate an empty numpy array: build it only once.)
  StatesArray a = StatesArray::check_(states)
                      ? py::reinterpret_borrow<StatesArray>(states)  // float64, C order: no copy
                      : ConvertSlow(states);
  if (a.ndim() != 2 && a.ndim() != 3) {
    throw py::value_error(
        fmt::format("expected (n, {0}) or (count, n, {0}) states for {1}, got {2}", dim_, layout_,
                    ShapeText(a)));
  }
  if (static_cast<std::size_t>(a.shape(a.ndim() - 1)) != dim_) {
    throw py::value_error(
        fmt::format("expected (..., {}) states for {}, got {}", dim_, layout_, ShapeText(a)));
  }
  return a;
}

StatesArray Formula::ConvertSlow(const py::handle& states) const {
  py::array any = py::array::ensure(states);
  if (!any) {
    throw py::value_error(fmt::format("states for {} must be an array of numbers, got {}", layout_,
                                      std::string(py::str(py::type::of(states)))));
  }
  const char kind = any.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::value_error(fmt::format("states for {} must be real numbers, got dtype {}", layout_,
                                      std::string(py::str(any.dtype()))));
  }
  StatesArray a = StatesArray::ensure(any);  // the one copy: to float64, C order
  if (!a) throw py::error_already_set();
  return a;
}

void Formula::RequireCompiled(const char* what) const {
  if (compiled()) return;
  PyErr_SetString(PyExc_NotImplementedError,
                  fmt::format("{} of {}: the reference interpreter computes values only; use "
                              "tltl.compile(...) for the {} kernel",
                              what, name(), what)
                      .c_str());
  throw py::error_already_set();
}

py::object Formula::Call(const py::handle& states) const {
  StatesArray a = Convert(states);
  const double* s = a.data();
  if (a.ndim() == 2) {
    const auto n = static_cast<std::size_t>(a.shape(0));
    double r;
    {
      py::gil_scoped_release release;
      if (compiled()) {
        r = k_.value(s, n);
      } else {
        Interpreter interp(spec_->model, s, n);
        r = interp.Robustness(spec_->model.outputs[index_].root);
      }
    }
    return py::float_(r);
  }
  const auto count = static_cast<std::size_t>(a.shape(0));
  const auto n = static_cast<std::size_t>(a.shape(1));
  py::array_t<double> out(static_cast<py::ssize_t>(count));
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    if (compiled()) {
      k_.batch(s, n, count, o);
    } else {
      for (std::size_t j = 0; j < count; ++j) {
        Interpreter interp(spec_->model, s + j * n * dim_, n);
        o[j] = interp.Robustness(spec_->model.outputs[index_].root);
      }
    }
  }
  return out;
}

py::tuple Formula::GradImpl(const StatesArray& a, bool smooth, double beta) const {
  const double* s = a.data();
  const bool batch = a.ndim() == 3;
  const auto count = batch ? static_cast<std::size_t>(a.shape(0)) : 1;
  const auto n = static_cast<std::size_t>(a.shape(batch ? 1 : 0));
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
  py::array_t<double> grad(shape);
  py::array_t<double> values(static_cast<py::ssize_t>(count));
  double* g = grad.mutable_data();
  double* v = values.mutable_data();
  {
    py::gil_scoped_release release;
    std::vector<double> work(k_.grad_work_size(n));
    for (std::size_t j = 0; j < count; ++j) {
      const std::size_t off = j * n * dim_;
      v[j] = smooth ? k_.smooth_grad(s + off, n, beta, g + off, work.data())
                    : k_.grad(s + off, n, g + off, work.data());
    }
  }
  if (batch) return py::make_tuple(values, grad);
  return py::make_tuple(py::float_(v[0]), grad);
}

py::tuple Formula::Grad(const py::handle& states) const {
  RequireCompiled("grad");
  return GradImpl(Convert(states), false, 0);
}

py::object Formula::Smooth(const py::handle& states, double beta) const {
  RequireCompiled("smooth");
  CheckBeta(beta);
  StatesArray a = Convert(states);
  const double* s = a.data();
  if (a.ndim() == 2) {
    const auto n = static_cast<std::size_t>(a.shape(0));
    double r;
    {
      py::gil_scoped_release release;
      r = k_.smooth(s, n, beta);
    }
    return py::float_(r);
  }
  const auto count = static_cast<std::size_t>(a.shape(0));
  const auto n = static_cast<std::size_t>(a.shape(1));
  py::array_t<double> out(static_cast<py::ssize_t>(count));
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t j = 0; j < count; ++j) o[j] = k_.smooth(s + j * n * dim_, n, beta);
  }
  return out;
}

py::tuple Formula::SmoothGrad(const py::handle& states, double beta) const {
  RequireCompiled("smooth_grad");
  CheckBeta(beta);
  return GradImpl(Convert(states), true, beta);
}

void CheckBeta(double beta) {
  if (!(beta > 0) || std::isinf(beta)) {
    throw py::value_error(fmt::format("beta must be finite and positive, got {}", beta));
  }
}

}  // namespace tltl::python
