// Times a spec's C++ kernels for tests/bench/python/bench_python.py: the single kernel on one
// trajectory and the batch kernel on `count` trajectories, called through function pointers
// (as the Python module calls them), median and minimum of repeated timings, in nanoseconds per
// call. Built by the script with -include <header> -DTLTL_NS=<spec> -DTLTL_F=<formula>. With a
// LIBRARY argument it times the module's kernel library (tltl.compile's) instead: the same
// machine code the Python calls run.
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#define TLTL_CAT2(a, b) a##b
#define TLTL_CAT(a, b) TLTL_CAT2(a, b)
#define TLTL_STR2(a) #a
#define TLTL_STR(a) TLTL_STR2(a)

namespace {

using Clock = std::chrono::steady_clock;

// {median, minimum} nanoseconds per call over `repeats` timings of `calls` calls.
template <typename F>
std::vector<double> TimeNs(F&& run, int calls, int repeats) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    auto start = Clock::now();
    for (int i = 0; i < calls; ++i) run();
    t.push_back(std::chrono::duration<double, std::nano>(Clock::now() - start).count() / calls);
  }
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t[0]};
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage =
      "usage: kernel_timer N COUNT STATES_FILE REPEATS [LIBRARY]\n"
      "Times the single kernel on the first of COUNT trajectories of N steps (raw doubles in\n"
      "STATES_FILE) and the batch kernel on all, REPEATS timings each; prints the single's\n"
      "median and minimum (ns), then the batch's. LIBRARY: time tltl.compile's library.\n";
  if (argc == 2 && std::string(argv[1]) == "--help") {
    std::fputs(usage, stdout);
    return 0;
  }
  if (argc != 5 && argc != 6) {
    std::fputs(usage, stderr);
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
  if (argc == 6) {  // the kernels of the module's library instead of this program's own
    void* lib = dlopen(argv[5], RTLD_NOW);
    if (!lib) return 4;
    const std::string base = std::string("tltl_py_") + TLTL_STR(TLTL_F);
    single =
        reinterpret_cast<double (*)(const double*, std::size_t) noexcept>(dlsym(lib, base.c_str()));
    batch = reinterpret_cast<void (*)(const double*, std::size_t, std::size_t, double*) noexcept>(
        dlsym(lib, (base + "_batch").c_str()));
    if (!single || !batch) return 4;
  }
  std::vector<double> out(count);
  volatile double sink = 0;
  const auto t_single = TimeNs([&] { sink = sink + single(s.data(), n); }, 20000, repeats);
  const auto t_batch = TimeNs([&] { batch(s.data(), n, count, out.data()); }, 20, repeats);
  std::printf("%.1f %.1f %.1f %.1f\n", t_single[0], t_single[1], t_batch[0], t_batch[1]);
  return 0;
}
