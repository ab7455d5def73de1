// The code generator: emits a self-contained C++17 header with the robustness kernels of every
// formula of a spec (single trajectory, batch, work-memory form, gradient and smooth kernels)
// and a spec type for templates. The lowering (lower.h) plans every kernel first, the names
// table (names.h) owns every identifier, and the printers (emit_kernels.h) only print.
#pragma once

#include <string>
#include <string_view>

#include "diagnostics.h"
#include "emit_kernels.h"
#include "model.h"

namespace tltl {

struct EmitOptions {
  std::string ns;           // namespace; empty: the spec's name
  std::string source_name;  // the spec's file name as shown in the banner (no directories)
  std::string source_text;  // the spec's text, copied into the banner
  KernelSet kernels = KernelSet::kAll;
};

/// The back end's checks of a spec before emitting (the names table's check, names.h); the
/// errors go to `diags`. EmitHeader may only be called on a model that passes them.
bool CheckEmittable(const Model& model, const EmitOptions& options, Diagnostics& diags);

/// The header for `model`. Deterministic: the same model and options give the same bytes.
std::string EmitHeader(const Model& model, const EmitOptions& options);

/// A double as a C++ literal that reads back as the same value (`0.5`, `2.0`, `(-1e-05)`).
std::string CppDouble(double v);

/// `text` as the body of a C++ string literal (quotes, backslashes, controls and `??`
/// trigraph starts escaped).
std::string CppStringBody(std::string_view text);

/// `text` as the text of one `//` comment line: line breaks, other control bytes and `??`
/// trigraph starts escaped, and a trailing backslash marked, so that it cannot leave the
/// comment.
std::string CppCommentText(std::string_view text);

}  // namespace tltl
