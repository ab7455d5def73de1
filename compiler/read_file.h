// Reading a whole file into memory, for the layers above the model (the front end reads specs,
// the tools trajectories).
#pragma once

#include <string>

namespace tltl {

/// Reads a whole file; false (with `error` set) when it cannot be read or is a directory.
bool ReadFile(const std::string& path, std::string& text, std::string& error);

}  // namespace tltl
