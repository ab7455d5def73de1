// Reading a trajectory from a file or standard input, as CSV or `.npy` (trajectory_input.h).
#include "trajectory_input.h"

#include <cstdio>

#include <fmt/format.h>

#include "diagnostics.h"
#include "npy_reader.h"
#include "read_file.h"

namespace tltl {

namespace {

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix.data(), suffix.size()) == 0;
}

// All of standard input, as bytes.
bool ReadStdin(std::string& text) {
  std::string buffer(1 << 16, '\0');
  text.clear();
  while (true) {
    const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), stdin);
    text.append(buffer.data(), n);
    if (n < buffer.size()) return !std::ferror(stdin);
  }
}

}  // namespace

bool ReadTrajectory(const std::string& path, const Model& model, Trajectory& out,
                    std::string& error, std::string& note) {
  note.clear();
  const bool from_stdin = path == "-";
  const std::string name = from_stdin ? "<stdin>" : EscapeControlBytes(path);
  std::string text, read_error;
  if (from_stdin ? !ReadStdin(text) : !ReadFile(path, text, read_error)) {
    error =
        fmt::format("{}: error: {}", name, from_stdin ? "cannot read standard input" : read_error);
    return false;
  }
  if (LooksLikeNpy(text) || (!from_stdin && EndsWith(path, ".npy"))) {
    return ParseNpy(name, text, model, out, error);
  }
  return ParseTrajectoryCsv(name, text, model, out, error, &note);
}

}  // namespace tltl
