// Running gnuplot for `tltlc plot`: finding it on PATH and running a script, with the picture
// read back from its standard output (so tltlc writes the output file itself, safely).
#pragma once

#include <string>

namespace tltl {

/// The path of an executable `program` in a directory of $PATH, or "" when there is none.
std::string FindOnPath(const std::string& program);

/// Runs `gnuplot` (a path) on `script` (saved to a temporary file, removed afterwards), its
/// standard error passed through. Returns false with `error` set when it cannot start, fails
/// (a non-zero exit status) or writes nothing; otherwise `output` holds its standard output.
bool RunGnuplot(const std::string& gnuplot, const std::string& script, std::string& output,
                std::string& error);

}  // namespace tltl
