// Finding and running gnuplot (gnuplot.h): fork and exec, no shell.
#include "gnuplot.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

namespace tltl {

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string dirs = path;
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + program;
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = end + 1;
  }
  return "";
}

bool RunGnuplot(const std::string& gnuplot, const std::string& script, std::string& output,
                std::string& error) {
  const char* tmpdir = std::getenv("TMPDIR");
  std::string temp = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/tltlc-plot.XXXXXX";
  int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    error = fmt::format("cannot create a temporary file for the gnuplot script: {}",
                        std::strerror(errno));
    return false;
  }
  bool written = ::write(fd, script.data(), script.size()) == static_cast<ssize_t>(script.size());
  written = ::close(fd) == 0 && written;
  if (!written) {
    ::unlink(temp.c_str());
    error = "cannot write the gnuplot script to a temporary file";
    return false;
  }
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) {
    ::unlink(temp.c_str());
    error = fmt::format("cannot create a pipe: {}", std::strerror(errno));
    return false;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(pipe_fds[1], 1);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    ::execl(gnuplot.c_str(), "gnuplot", temp.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  if (pid < 0) {
    ::close(pipe_fds[0]);
    ::unlink(temp.c_str());
    error = fmt::format("cannot start gnuplot: {}", std::strerror(errno));
    return false;
  }
  output.clear();
  char buffer[1 << 15];
  while (true) {
    const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ::unlink(temp.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = WIFEXITED(status) ? fmt::format("gnuplot ({}) failed with exit status {}", gnuplot,
                                            WEXITSTATUS(status))
                              : fmt::format("gnuplot ({}) was killed by a signal", gnuplot);
    return false;
  }
  if (output.empty()) {
    error = fmt::format("gnuplot ({}) wrote no picture", gnuplot);
    return false;
  }
  return true;
}

}  // namespace tltl
