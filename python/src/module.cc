// The compiled core of the Python module (`tltl._tltl`): the front end, the emitted header and
// wrapper source, formulas backed by a loaded kernel library or by the reference interpreter.
// The pure-Python package (python/tltl) builds the user-facing API on it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <memory>
#include <string>

#include "formula.h"
#include "frontend_binding.h"
#include "monitor.h"

namespace py = pybind11;
using tltl::python::CheckedSpec;
using tltl::python::Explanation;
using tltl::python::Formula;
using tltl::python::Library;
using tltl::python::Monitor;

namespace {

const char* ScaleKindName(tltl::ScaleKind k) {
  switch (k) {
    case tltl::ScaleKind::kExplicit:
      return "explicit";
    case tltl::ScaleKind::kNormalized:
      return "normalized";
    case tltl::ScaleKind::kBoolean:
      return "boolean";
    case tltl::ScaleKind::kUnit:
      return "unit";
  }
  return "unit";
}

// Text from the spec as a Python str; bytes that are not UTF-8 become U+FFFD.
py::str Utf8(const std::string& s) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
  if (!o) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(o);
}

}  // namespace

PYBIND11_MODULE(_tltl, m) {
  m.doc() = "tltl compiled core: front end, kernel loading, interpreter (use the tltl package)";
  m.attr("WRAPPER_ABI") = tltl::python::kWrapperAbi;

  py::class_<CheckedSpec, std::shared_ptr<CheckedSpec>>(m, "CheckedSpec")
      .def_readonly("ok", &CheckedSpec::ok)
      .def_property_readonly("rendered", [](const CheckedSpec& s) { return Utf8(s.rendered); })
      .def_property_readonly("text", [](const CheckedSpec& s) { return Utf8(s.text); })
      .def_property_readonly("file_name", [](const CheckedSpec& s) { return Utf8(s.file_name); })
      .def_property_readonly("diagnostics",
                             [](const CheckedSpec& s) {
                               py::list out;
                               for (const auto& d : s.diagnostics) {
                                 out.append(py::make_tuple(Utf8(d.file), d.line, d.column,
                                                           d.severity, Utf8(d.message)));
                               }
                               return out;
                             })
      .def_property_readonly("name", [](const CheckedSpec& s) { return s.model.name; })
      .def_property_readonly("state_dim", [](const CheckedSpec& s) { return s.model.state_dim; })
      .def_property_readonly("layout", &CheckedSpec::Layout)
      .def_property_readonly("rho_max", [](const CheckedSpec& s) { return s.model.rho_max; })
      .def_property_readonly(
          "fields",
          [](const CheckedSpec& s) {
            py::list out;
            for (const auto& f : s.model.fields) {
              py::object lo = py::none(), hi = py::none();
              if (f.has_bounds) lo = py::float_(f.lo), hi = py::float_(f.hi);
              out.append(py::make_tuple(f.name, f.offset, f.size, f.is_vector, lo, hi, f.boolean));
            }
            return out;
          })
      .def_property_readonly(
          "atoms",
          [](const CheckedSpec& s) {
            py::list out;
            for (const auto& a : s.model.atoms) {
              out.append(py::make_tuple(Utf8(a.text), a.scale, ScaleKindName(a.scale_kind)));
            }
            return out;
          })
      .def_property_readonly("formulas",
                             [](const CheckedSpec& s) {
                               py::list out;
                               for (const auto& f : s.model.outputs)
                                 out.append(py::make_tuple(f.name, f.text));
                               return out;
                             })
      .def_property_readonly("constants",
                             [](const CheckedSpec& s) {
                               py::list out;
                               for (const auto& c : s.model.constants) {
                                 out.append(py::make_tuple(c.name, c.is_vector, c.values));
                               }
                               return out;
                             })
      .def(
          "header", [](const CheckedSpec& s) { return py::bytes(s.Header()); },
          "The header tltlc emit writes for this spec (bytes).")
      .def(
          "wrapper",
          [](const CheckedSpec& s, const std::string& header_name) {
            return py::bytes(s.Wrapper(header_name));
          },
          py::arg("header_name"), "The extern \"C\" wrapper source that includes header_name.");

  m.def(
      "check_spec",
      [](const py::bytes& text_bytes, const std::string& file_name,
         const std::string& default_name) {
        std::string text = text_bytes;
        std::shared_ptr<const CheckedSpec> s;
        {
          py::gil_scoped_release release;
          s = tltl::python::CheckSpec(text, file_name, default_name);
        }
        return std::const_pointer_cast<CheckedSpec>(s);
      },
      py::arg("text"), py::arg("file_name"), py::arg("default_name") = "",
      "Runs the front end; the result's `ok` says whether it succeeded.");

  py::class_<Library, std::shared_ptr<Library>>(m, "Library")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("path", &Library::path)
      .def("abi",
           [](const Library& l) { return reinterpret_cast<int (*)()>(l.Symbol("tltl_py_abi"))(); })
      .def("state_dim", [](const Library& l) {
        return reinterpret_cast<std::size_t (*)()>(l.Symbol("tltl_py_state_dim"))();
      });

  py::class_<Formula, std::shared_ptr<Formula>>(m, "Formula")
      .def(py::init([](std::shared_ptr<CheckedSpec> s, std::size_t i, std::shared_ptr<Library> l) {
             if (!s->ok || i >= s->model.outputs.size()) throw py::index_error("no such formula");
             return std::make_shared<Formula>(s, i, std::move(l));
           }),
           py::arg("spec"), py::arg("index"), py::arg("library"))
      .def(py::init([](std::shared_ptr<CheckedSpec> s, std::size_t i) {
             if (!s->ok || i >= s->model.outputs.size()) throw py::index_error("no such formula");
             return std::make_shared<Formula>(s, i);
           }),
           py::arg("spec"), py::arg("index"))
      .def_property_readonly("name", &Formula::name)
      .def_property_readonly("text", &Formula::text)
      .def_property_readonly("compiled", &Formula::compiled)
      .def("__repr__", &Formula::Repr)
      .def("__call__", &Formula::Call, py::arg("states"),
           "Robustness of (n, state_dim) states (a float) or of each of (count, n, state_dim) "
           "trajectories (a (count,) array, through the batch kernel).")
      .def("grad", &Formula::Grad, py::arg("states"),
           "(robustness, gradient): the exact robustness and its subgradient, shaped like states.")
      .def("smooth", &Formula::Smooth, py::arg("states"), py::arg("beta"),
           "The smooth (log-sum-exp) robustness of temperature beta.")
      .def("smooth_grad", &Formula::SmoothGrad, py::arg("states"), py::arg("beta"),
           "(smooth robustness, its gradient).")
      .def("signal", &Formula::Signal, py::arg("states"),
           "The robustness signal: out[t] = rho of the suffix states[t:], for every t ((n,) for "
           "(n, state_dim) states, (count, n) for (count, n, state_dim)).")
      .def("prefix", &Formula::Prefix, py::arg("states"),
           "The prefix robustness: out[t] = rho of states[:t+1], for every t (shaped as signal).")
      .def("explain", &Formula::Explain, py::arg("states"),
           "The robustness of (n, state_dim) states and the atom, step and sign that decided it.")
      .def(
          "monitor",
          [](std::shared_ptr<Formula> f) {
            return std::make_shared<Monitor>(std::const_pointer_cast<const Formula>(f));
          },
          "A fresh online monitor: push(row) returns the robustness of the rows so far.");

  py::class_<Explanation>(m, "Explanation",
                          "What decided a robustness value: the atom `atom` (its source text "
                          "`atom_text`) read at step `step`, negated or not; `found` is false "
                          "when a constant decided it or the value is NaN.")
      .def_readonly("value", &Explanation::value)
      .def_readonly("found", &Explanation::found)
      .def_readonly("step", &Explanation::step)
      .def_readonly("atom", &Explanation::atom)
      .def_property_readonly("atom_text", [](const Explanation& x) { return Utf8(x.atom_text); })
      .def_readonly("negated", &Explanation::negated)
      .def("__repr__", [](const Explanation& x) {
        if (!x.found) return fmt::format("<tltl.Explanation value={} (no atom)>", x.value);
        return fmt::format("<tltl.Explanation value={}: {}`{}` at step {}>", x.value,
                           x.negated ? "minus " : "", x.atom_text, x.step);
      });

  py::class_<Monitor, std::shared_ptr<Monitor>>(
      m, "Monitor",
      "The online monitor of a formula: push(row) takes the next (state_dim,) state row and "
      "returns the robustness of the rows so far, equal to the formula on them.")
      .def("push", &Monitor::Push, py::arg("row"))
      .def("reset", &Monitor::Reset, "Forgets every row.")
      .def_property_readonly("count", &Monitor::count)
      .def_property_readonly("constant_memory", &Monitor::constant_memory)
      .def("__repr__", [](const Monitor& mon) {
        return fmt::format("<tltl.Monitor of {} after {} rows ({})>", mon.formula().name(),
                           mon.count(), mon.constant_memory() ? "constant memory" : "keeps rows");
      });
}
