// The front end as one call: lex, parse, analyze and normalize a spec.
#pragma once

#include <string>
#include <string_view>

#include "diagnostics.h"
#include "model.h"
#include "read_file.h"  // ReadFile, for the callers that read a spec

namespace tltl {

/// Compiles `file` into `model`, reporting to `diags`. The spec's default name is derived
/// from the file name (see DefaultSpecName). Returns false when there were errors.
bool CompileSpec(const SourceFile& file, Diagnostics& diags, Model& model);

/// The file's stem (the name without its last extension) as a C++ identifier:
/// `tests/task-1.tltl` gives `task_1`, `my.spec.tltl` gives `my_spec`; a stem that does not
/// start with a letter gets the prefix `spec_`.
std::string DefaultSpecName(std::string_view path);

}  // namespace tltl
