// The code generator: emits a self-contained C++17 header with one robustness kernel per
// formula (single trajectory, batch, work-memory variant) and a spec type for templates.
#pragma once

#include <string>

#include "model.h"

namespace tltl {

struct EmitOptions {
  std::string ns;           // namespace; empty: the spec's name
  std::string source_name;  // the spec's file name as shown in the banner (no directories)
  std::string source_text;  // the spec's text, copied into the banner
};

/// The header for `model`. Deterministic: the same model and options give the same bytes.
std::string EmitHeader(const Model& model, const EmitOptions& options);

/// A double as a C++ literal that reads back as the same value (`0.5`, `2.0`, `(-1e-05)`).
std::string CppDouble(double v);

/// `text` as the body of a C++ string literal (quotes, backslashes, controls escaped).
std::string CppStringBody(std::string_view text);

}  // namespace tltl
