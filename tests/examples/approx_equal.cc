// approx_equal A B: exit 0 when the decimal numbers A and B agree to a relative 1e-12 (the
// generated kernels' documented agreement with the reference interpreter), else 1 with a
// message. Used by eval_episodes.cmake, since CMake has no floating-point arithmetic.
#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: approx_equal A B\n");
    return 2;
  }
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double a = std::strtod(argv[1], &end_a);
  const double b = std::strtod(argv[2], &end_b);
  if (*end_a != '\0' || *end_b != '\0' || end_a == argv[1] || end_b == argv[2]) {
    std::fprintf(stderr, "approx_equal: not numbers: '%s' '%s'\n", argv[1], argv[2]);
    return 2;
  }
  if (a == b || std::abs(a - b) <= 1e-12 * std::fmax(1.0, std::fmax(std::abs(a), std::abs(b)))) {
    return 0;
  }
  std::fprintf(stderr, "approx_equal: %s and %s differ by %g\n", argv[1], argv[2], a - b);
  return 1;
}
