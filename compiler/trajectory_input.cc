// Reading a trajectory from a file or standard input, as CSV or `.npy` (trajectory_input.h).
#include "trajectory_input.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "diagnostics.h"
#include "npy_reader.h"

namespace tltl {

namespace {

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix.data(), suffix.size()) == 0;
}

// A whole file, as bytes; false with `error` set (a directory is an error: an ifstream would
// read it as an empty file). The front end's ReadFile does the same; the tools layer does not
// depend on the front end.
bool ReadWholeFile(const std::string& path, std::string& text, std::string& error) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    error = "is a directory";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = std::string("cannot open file: ") + std::strerror(errno);
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    error = "cannot read file";
    return false;
  }
  text = buffer.str();
  return true;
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
  if (from_stdin ? !ReadStdin(text) : !ReadWholeFile(path, text, read_error)) {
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
