// The robustness over time of one formula from Python: f.signal(states), f.prefix(states)
// and f.explain(states), through NAME_signal, NAME_prefix (and their batch forms) and
// NAME_explain of a compiled spec, or through the reference interpreter.
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "formula.h"
#include "interpreter.h"

namespace py = pybind11;

namespace tltl::python {

py::array_t<double> Formula::Signal(const py::handle& states) const {
  return OverTime(states, /*prefix=*/false);
}

py::array_t<double> Formula::Prefix(const py::handle& states) const {
  return OverTime(states, /*prefix=*/true);
}

py::array_t<double> Formula::OverTime(const py::handle& states, bool prefix) const {
  StatesArray a = Convert(states);
  const double* s = a.data();
  const bool batch = a.ndim() == 3;
  const auto count = batch ? static_cast<std::size_t>(a.shape(0)) : 1;
  const auto n = static_cast<std::size_t>(a.shape(batch ? 1 : 0));
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim() - 1);  // drop the row width
  py::array_t<double> out(shape);
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    if (compiled() && batch) {
      (prefix ? k_.prefix_batch : k_.signal_batch)(s, n, count, o);
    } else if (compiled()) {
      (prefix ? k_.prefix : k_.signal)(s, n, o);
    } else {
      for (std::size_t j = 0; j < count; ++j) {
        Interpreter interp(spec_->model, s + j * n * dim_, n);
        const std::vector<double> v = prefix ? interp.Prefix(root()) : interp.Signal(root());
        std::copy(v.begin(), v.end(), o + j * n);
      }
    }
  }
  return out;
}

Explanation Formula::Explain(const py::handle& states) const {
  StatesArray a = Convert(states);
  if (a.ndim() != 2) {
    throw py::value_error(
        fmt::format("explain takes one trajectory, (n, {}) states for {}; call it per trajectory",
                    dim_, layout_));
  }
  const auto n = static_cast<std::size_t>(a.shape(0));
  Explanation x;
  {
    py::gil_scoped_release release;
    if (compiled()) {
      int flags = 0;
      k_.explain(a.data(), n, &x.value, &x.step, &x.atom, &flags);
      x.found = (flags & 1) != 0;
      x.negated = (flags & 2) != 0;
    } else {
      Interpreter interp(spec_->model, a.data(), n);
      x.value = interp.Robustness(root());
      const Witness w = interp.Explain(root());
      x.found = w.found;
      x.step = w.step;
      x.atom = w.atom;
      x.negated = w.negated;
    }
  }
  if (x.found && x.atom < spec_->model.atoms.size()) x.atom_text = spec_->model.atoms[x.atom].text;
  return x;
}

py::array_t<double, py::array::c_style> Formula::ConvertRow(const py::handle& row) const {
  StatesArray a =
      StatesArray::check_(row) ? py::reinterpret_borrow<StatesArray>(row) : ConvertSlow(row);
  if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != dim_) {
    throw py::value_error(
        fmt::format("expected a ({},) state row for {}, got {}", dim_, layout_, ShapeText(a)));
  }
  return a;
}

}  // namespace tltl::python
