// The generated random specs the differential and gradient tests check their kernels on,
// compiled by the front end once each (the model holds the interpreter's meaning).
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>

#include "diagnostics.h"
#include "frontend.h"
#include "model.h"

namespace tltl::test {

struct LoadedSpec {
  std::unique_ptr<SourceFile> file;
  Model model;
};

/// The spec `name` of the generated folder (TLTL_GENERATED_SPEC_DIR), compiled on first use;
/// a read or compile error is a test failure.
inline const LoadedSpec& Load(const std::string& name) {
  static std::map<std::string, std::unique_ptr<LoadedSpec>> cache;
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<LoadedSpec>();
    std::string text, error;
    std::string path = std::string(TLTL_GENERATED_SPEC_DIR) + "/" + name;
    if (!ReadFile(path, text, error)) ADD_FAILURE() << path << ": " << error;
    slot->file = std::make_unique<SourceFile>(name, text);
    Diagnostics diags(*slot->file);
    if (!CompileSpec(*slot->file, diags, slot->model)) ADD_FAILURE() << diags.Render();
  }
  return *slot;
}

}  // namespace tltl::test
