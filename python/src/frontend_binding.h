// The front end for the Python module: runs tltl::CompileSpec on a spec's text and keeps the
// checked model, its diagnostics, the emitted header and the extern "C" wrapper source.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "diagnostics.h"
#include "model.h"

namespace tltl::python {

/// One diagnostic with its location resolved (1-based line and column).
struct DiagnosticInfo {
  std::string file;
  int line = 0;
  int column = 0;
  std::string severity;  // "error", "warning" or "note"
  std::string message;
};

/// A spec after the front end. `ok` is false when there were errors; then `model` is
/// incomplete and only the diagnostics are meaningful.
struct CheckedSpec {
  std::string file_name;
  std::string text;
  bool ok = false;
  std::vector<DiagnosticInfo> diagnostics;
  std::string rendered;  // every diagnostic with source line and caret, as tltlc prints them
  Model model;

  /// The spec's name and layout as error messages show it: `task1 (q[3], dq[3], ee[2])`.
  std::string Layout() const;
  /// The header `tltlc emit` would write for this spec (namespace: the spec's name).
  std::string Header() const;
  /// A C++ file that includes `header_name` and exports every kernel as extern "C"
  /// (`tltl_py_<formula>`, `_batch`, `_grad`, `_grad_work_size`, `_smooth`, `_smooth_grad`,
  /// `_signal`, `_prefix` and their `_batch` forms, `_explain`, and `_monitor_new`, `_delete`,
  /// `_push`, `_reset`, `_constant`).
  std::string Wrapper(const std::string& header_name) const;
};

/// Runs the front end on `text`; `file_name` is the name in messages, and its stem the default
/// spec name unless `default_name` is non-empty.
std::shared_ptr<const CheckedSpec> CheckSpec(const std::string& text, const std::string& file_name,
                                             const std::string& default_name);

/// The ABI number the wrapper exports as `tltl_py_abi`; bump it when the wrapper changes.
inline constexpr int kWrapperAbi = 2;

}  // namespace tltl::python
