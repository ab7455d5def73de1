// The online monitor from Python (monitor.h): one NAME_monitor on the heap per Monitor.
#include "monitor.h"

#include <new>

#include "interpreter.h"

namespace py = pybind11;

namespace tltl::python {

Monitor::Monitor(std::shared_ptr<const Formula> formula) : formula_(std::move(formula)) {
  if (!formula_->compiled()) return;
  kernel_ = formula_->kernels().monitor_new();
  if (!kernel_) throw std::bad_alloc();
}

Monitor::~Monitor() {
  if (kernel_) formula_->kernels().monitor_delete(kernel_);
}

double Monitor::Push(const py::handle& row) {
  const auto a = formula_->ConvertRow(row);
  const double* r = a.data();
  double value;
  {
    py::gil_scoped_release release;
    if (kernel_) {
      value = formula_->kernels().monitor_push(kernel_, r);
    } else {
      rows_.insert(rows_.end(), r, r + formula_->state_dim());
      Interpreter interp(formula_->spec().model, rows_.data(), count_ + 1);
      value = interp.Robustness(formula_->root());
    }
  }
  ++count_;
  return value;
}

void Monitor::Reset() {
  if (kernel_) formula_->kernels().monitor_reset(kernel_);
  rows_.clear();
  count_ = 0;
}

bool Monitor::constant_memory() const {
  return kernel_ && formula_->kernels().monitor_constant() != 0;
}

}  // namespace tltl::python
