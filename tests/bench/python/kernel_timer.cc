// Times a spec's C++ kernels for tests/bench/python/bench_python.py: the single kernel on one
// trajectory and the batch kernel on `count` trajectories, called through function pointers
// (as the Python module calls them), median of repeated timings, in nanoseconds per call.
// Built by the script with -include <header> -DTLTL_NS=<spec> -DTLTL_F=<formula>.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#define TLTL_CAT2(a, b) a##b
#define TLTL_CAT(a, b) TLTL_CAT2(a, b)

namespace {

using Clock = std::chrono::steady_clock;

template <typename F>
double MedianNs(F&& run, int calls, int repeats) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    auto start = Clock::now();
    for (int i = 0; i < calls; ++i) run();
    t.push_back(std::chrono::duration<double, std::nano>(Clock::now() - start).count() / calls);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: kernel_timer N COUNT STATES_FILE REPEATS\n");
    return 2;
  }
  const std::size_t n = std::strtoul(argv[1], nullptr, 10);
  const std::size_t count = std::strtoul(argv[2], nullptr, 10);
  const int repeats = std::atoi(argv[4]);
  const std::size_t d = TLTL_NS::state_dim;
  std::vector<double> s(count * n * d);
  std::FILE* in = std::fopen(argv[3], "rb");
  if (!in || std::fread(s.data(), sizeof(double), s.size(), in) != s.size()) return 3;
  std::fclose(in);
  double (*volatile single)(const double*, std::size_t) noexcept = &TLTL_NS::TLTL_F;
  void (*volatile batch)(const double*, std::size_t, std::size_t, double*) noexcept =
      &TLTL_NS::TLTL_CAT(TLTL_F, _batch);
  std::vector<double> out(count);
  volatile double sink = 0;
  const double t_single = MedianNs([&] { sink = sink + single(s.data(), n); }, 20000, repeats);
  const double t_batch = MedianNs([&] { batch(s.data(), n, count, out.data()); }, 20, repeats);
  std::printf("%.1f %.1f\n", t_single, t_batch);
  return 0;
}
