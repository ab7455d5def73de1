// Window-reduction benchmark: which sliding-window min should tltlc generate for G[0,h] p?
//
// Times, per step of the backward sweep, five ways to compute rho(G[0,h] (x < 1), i) =
// min over [i, min(i+h, n-1)] of (1 - x_t):
//   generated  — the tltlc kernel from windows.tltl (plain scan over a shifted buffer);
//   scan       — the same plain scan written by hand (a control for the generated code);
//   scan_tuned — still O(h) per step, but written to run fast: a mirrored ring buffer (no
//                shift), 8 independent min chains compiled to vminsd, NaN tracked apart;
//   deque      — Lemire's monotonic deque in a fixed-size ring buffer (amortized O(1));
//   vanherk    — van Herk/Gil-Werman, streaming blocks of h+1: O(1), 3 min per step, no branch.
// Before timing, every algorithm is checked step by step against a brute-force reference and
// against the generated kernel (random, tied, monotone and NaN data); any mismatch aborts.
// Results and the recommendation: docs/window-benchmark.md. Not a ctest test.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "windows.hpp"

namespace {

constexpr std::size_t kSteps = 5000;  // N, steps per trajectory
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The kernels' NaN-propagating min (GCC compiles it to a compare and a branch on the data).
using windows::detail::min;

// The generated kernel for G[0,H] (x < 1), as its spec struct.
template <std::size_t H>
struct Generated;
template <>
struct Generated<1> : windows::g1_spec {};
template <>
struct Generated<3> : windows::g3_spec {};
template <>
struct Generated<7> : windows::g7_spec {};
template <>
struct Generated<15> : windows::g15_spec {};
template <>
struct Generated<31> : windows::g31_spec {};
template <>
struct Generated<63> : windows::g63_spec {};
template <>
struct Generated<255> : windows::g255_spec {};
template <>
struct Generated<1023> : windows::g1023_spec {};

// The hand-written algorithms below all sweep i = n-1 .. 0 like the kernel and return the value
// at step 0. With kStore they also write the value at every step i to out[i] (for the checks;
// the timed versions do not store, like the kernel, which only keeps `result`).

// (a) Plain scan, as generated: shift an (H+1)-buffer by one, reduce all of it. O(H) per step.
template <std::size_t H, bool kStore>
double Scan(const double* x, std::size_t n, double* out) noexcept {
  if (n == 0) return kNaN;
  double b[H + 1];
  for (std::size_t k = 0; k <= H; ++k) b[k] = kInf;  // beyond the end: the window is truncated
  double result = 0;
  for (std::size_t i = n; i-- > 0;) {
    const double p = 1.0 - x[i];
    for (std::size_t k = H; k > 0; --k) b[k] = b[k - 1];
    b[0] = p;
    double r = b[0];
    for (std::size_t k = 1; k <= H; ++k) r = min(r, b[k]);
    if constexpr (kStore) out[i] = r;
    result = r;
  }
  return result;
}

// (a') Plain scan, tuned: the same O(H) work, but each value is written twice, at j and j+W,
// so the window is always the contiguous buf[j..j+W) (no shift); the reduction runs 8
// independent chains of a plain min (vminsd; it ignores NaN), and a NaN is tracked apart by its
// index as in the deque. GCC 12 keeps the 8 chains scalar (it does not vectorize them), so
// explicit SIMD would be faster still; this is a portable tuned scan, not the limit.
template <std::size_t H, bool kStore>
double ScanTuned(const double* x, std::size_t n, double* out) noexcept {
  if (n == 0) return kNaN;
  constexpr std::size_t kW = H + 1;
  constexpr std::size_t kLanes = 8;
  constexpr std::size_t kBody = kW / kLanes * kLanes;
  double buf[2 * kW];
  for (std::size_t k = 0; k < 2 * kW; ++k) buf[k] = kInf;
  std::size_t j = 0;
  std::size_t nan_at = std::numeric_limits<std::size_t>::max();  // latest NaN's index, or none
  double result = 0;
  for (std::size_t i = n; i-- > 0;) {
    const double p = 1.0 - x[i];
    j = j == 0 ? kW - 1 : j - 1;
    buf[j] = p;
    buf[j + kW] = p;
    nan_at = p != p ? i : nan_at;
    const double* const w = buf + j;
    double acc[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) acc[l] = kInf;
    for (std::size_t k = 0; k < kBody; k += kLanes) {
      for (std::size_t l = 0; l < kLanes; ++l) acc[l] = w[k + l] < acc[l] ? w[k + l] : acc[l];
    }
    double r = kInf;
    for (std::size_t k = kBody; k < kW; ++k) r = w[k] < r ? w[k] : r;
    if constexpr (kBody > 0) {
      for (std::size_t l = 0; l < kLanes; ++l) r = acc[l] < r ? acc[l] : r;
    }
    r = nan_at <= i + H ? kNaN : r;
    if constexpr (kStore) out[i] = r;
    result = r;
  }
  return result;
}

// (b) Monotonic deque (Lemire, "Streaming maximum-minimum filter using no more than three
// comparisons per element", 2006), in a ring buffer of bit_ceil(H+1) slots on the stack. The
// front holds the oldest (largest) time index and the window's min; from front to back the time
// indices decrease and the values strictly increase, so a new value pops every back entry >= it. A
// NaN is tracked apart (its index), since comparisons with NaN would break the deque's invariant:
// while a NaN is in the window the result is NaN, and once it leaves, every entry it shielded has
// too.
template <std::size_t H, bool kStore>
double Deque(const double* x, std::size_t n, double* out) noexcept {
  if (n == 0) return kNaN;
  constexpr std::size_t kCap = std::bit_ceil(H + 1);
  constexpr std::size_t kMask = kCap - 1;
  double val[kCap];
  std::size_t idx[kCap];
  std::size_t head = 0;                                          // front: val[head & kMask]
  std::size_t tail = 0;                                          // one past the back
  std::size_t nan_at = std::numeric_limits<std::size_t>::max();  // latest NaN's index, or none
  double result = 0;
  for (std::size_t i = n; i-- > 0;) {
    const double p = 1.0 - x[i];
    // The window lost index i + H + 1; only the front can hold it.
    if (head != tail && idx[head & kMask] > i + H) ++head;
    while (head != tail && val[(tail - 1) & kMask] >= p) --tail;
    val[tail & kMask] = p;
    idx[tail & kMask] = i;
    ++tail;
    nan_at = p != p ? i : nan_at;
    const double r = nan_at <= i + H ? kNaN : val[head & kMask];
    if constexpr (kStore) out[i] = r;
    result = r;
  }
  return result;
}

// (c) van Herk/Gil-Werman, streaming. Steps are cut into blocks of W = H+1 in sweep order. At
// position j of the current block, buf[0..j] holds the block's values so far (run = their min)
// and buf[j+1..W-1] the previous block's suffix mins (min over its positions j+1..W-1, which are
// exactly its times still in the window); buf[W] = +inf. So the window min is
// min(run, buf[j+1]). When a block is complete, one backward pass turns it into suffix mins.
// Per step: 2 min, plus 1 min amortized for the pass; W+1 doubles of state. The mins are plain
// (vminsd, no branch; they ignore NaN) and a NaN is tracked apart by its index, as in the deque;
// with the kernels' branching min it measured up to 3x slower, and data-dependent.
template <std::size_t H, bool kStore>
double VanHerk(const double* x, std::size_t n, double* out) noexcept {
  if (n == 0) return kNaN;
  constexpr std::size_t kW = H + 1;
  double buf[kW + 1];
  for (std::size_t k = 0; k <= kW; ++k) buf[k] = kInf;  // no previous block: truncated window
  double run = kInf;
  std::size_t j = 0;
  std::size_t nan_at = std::numeric_limits<std::size_t>::max();  // latest NaN's index, or none
  double result = 0;
  for (std::size_t i = n; i-- > 0;) {
    const double p = 1.0 - x[i];
    buf[j] = p;
    nan_at = p != p ? i : nan_at;
    run = p < run ? p : run;
    double r = buf[j + 1] < run ? buf[j + 1] : run;
    if (++j == kW) {
      for (std::size_t k = kW - 1; k-- > 0;) buf[k] = buf[k + 1] < buf[k] ? buf[k + 1] : buf[k];
      run = kInf;
      j = 0;
    }
    r = nan_at <= i + H ? kNaN : r;
    if constexpr (kStore) out[i] = r;
    result = r;
  }
  return result;
}

// Brute force, from the definition: min over [i, min(i+h, n-1)] of 1 - x_t.
void Reference(const double* x, std::size_t n, std::size_t h, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    double r = 1.0 - x[i];
    for (std::size_t t = i + 1; t <= i + h && t < n; ++t) r = min(r, 1.0 - x[t]);
    out[i] = r;
  }
}

bool Same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

[[noreturn]] void Fail(const char* what, std::size_t h, std::size_t n, std::size_t i, double got,
                       double want) {
  std::fprintf(stderr, "window_bench: %s disagrees for h=%zu n=%zu at step %zu: %.17g vs %.17g\n",
               what, h, n, i, got, want);
  std::abort();
}

enum class Data { kRandom, kIncreasing, kDecreasing };
const char* DataName(Data d) {
  switch (d) {
    case Data::kRandom:
      return "random";
    case Data::kIncreasing:
      return "increasing";
    case Data::kDecreasing:
      return "decreasing";
  }
  return "?";
}

// x in [-1, 1]: uniform random, or linearly increasing / decreasing in time. With increasing
// x, p = 1 - x decreases in time and the deque holds the whole window (its largest state, one
// expiry per step); with decreasing x every new value empties it (size 1, one pop per step).
std::vector<double> MakeData(Data d, std::size_t n, std::uint64_t seed) {
  std::vector<double> x(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double ramp =
        n > 1 ? -1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(n - 1) : 0;
    x[i] = d == Data::kRandom ? u(rng) : d == Data::kIncreasing ? ramp : -ramp;
  }
  return x;
}

// Checks every algorithm for window H against the reference on one trajectory, and the
// generated kernel on the whole trajectory and on some of its suffixes (rho at step i of x is
// the kernel's result on x[i..n)).
template <std::size_t H>
void CheckOne(const std::vector<double>& x, std::mt19937_64& rng) {
  using G = Generated<H>;
  const std::size_t n = x.size();
  constexpr double kUnset = -777.0;  // far outside 1 - x for every x the checks use
  std::vector<double> want(n), got(n, kUnset), work(G::work_size(n) + 1);
  Reference(x.data(), n, H, want.data());
  auto check = [&](const char* name, double last) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!Same(got[i], want[i])) Fail(name, H, n, i, got[i], want[i]);
    }
    if (n > 0 && !Same(last, want[0])) Fail(name, H, n, 0, last, want[0]);
    std::fill(got.begin(), got.end(), kUnset);  // a step left unwritten must not pass
  };
  check("scan", Scan<H, true>(x.data(), n, got.data()));
  check("scan_tuned", ScanTuned<H, true>(x.data(), n, got.data()));
  check("deque", Deque<H, true>(x.data(), n, got.data()));
  check("vanherk", VanHerk<H, true>(x.data(), n, got.data()));
  if (n == 0) {
    if (!std::isnan(G::robustness(x.data(), 0, work.data()))) Fail("generated", H, 0, 0, 0, kNaN);
    return;
  }
  // Suffix starts: all of them for short trajectories, else both ends and 8 random ones.
  std::vector<std::size_t> starts;
  if (n <= 300) {
    for (std::size_t i = 0; i < n; ++i) starts.push_back(i);
  } else {
    for (std::size_t i : {std::size_t{0}, std::size_t{1}, n - 2, n - 1}) starts.push_back(i);
    for (int k = 0; k < 8; ++k) starts.push_back(rng() % n);
  }
  for (std::size_t i : starts) {
    const double g = G::robustness(x.data() + i, n - i, work.data());
    if (!Same(g, want[i])) Fail("generated", H, n, i, g, want[i]);
  }
  // The allocating 2-argument form, once.
  const double g2 = G::robustness(x.data(), n);
  if (!Same(g2, want[0])) Fail("generated (2-argument)", H, n, 0, g2, want[0]);
}

template <std::size_t H>
void Check() {
  std::mt19937_64 rng(H * 7919 + 1);
  std::vector<std::size_t> lengths = {0,     1,         2,         3,         H,     H + 1,
                                      H + 2, 2 * H + 1, 2 * H + 2, 3 * H + 5, kSteps};
  for (int k = 0; k < 4; ++k) lengths.push_back(1 + rng() % (4 * H + 8));
  for (std::size_t n : lengths) {
    for (Data d : {Data::kRandom, Data::kIncreasing, Data::kDecreasing}) {
      CheckOne<H>(MakeData(d, n, rng()), rng);
    }
    // Ties (a coarse grid) and NaN states (about 1 in 64 steps).
    std::vector<double> tied(n), nans(n);
    for (std::size_t i = 0; i < n; ++i) {
      tied[i] = static_cast<double>(static_cast<int>(rng() % 5) - 2) * 0.5;
      nans[i] = rng() % 64 == 0 ? kNaN : tied[i] + 0.25;
    }
    CheckOne<H>(tied, rng);
    CheckOne<H>(nans, rng);
  }
}

enum class Algo { kGenerated, kScan, kScanTuned, kDeque, kVanHerk };
const char* AlgoName(Algo a) {
  switch (a) {
    case Algo::kGenerated:
      return "generated";
    case Algo::kScan:
      return "scan";
    case Algo::kScanTuned:
      return "scan_tuned";
    case Algo::kDeque:
      return "deque";
    case Algo::kVanHerk:
      return "vanherk";
  }
  return "?";
}

template <std::size_t H, Algo A>
double Run(const double* x, std::size_t n, double* work) noexcept {
  if constexpr (A == Algo::kGenerated) return Generated<H>::robustness(x, n, work);
  if constexpr (A == Algo::kScan) return Scan<H, false>(x, n, nullptr);
  if constexpr (A == Algo::kScanTuned) return ScanTuned<H, false>(x, n, nullptr);
  if constexpr (A == Algo::kDeque) return Deque<H, false>(x, n, nullptr);
  if constexpr (A == Algo::kVanHerk) return VanHerk<H, false>(x, n, nullptr);
}

template <std::size_t H, Algo A>
void BM_Window(benchmark::State& state, Data d) {
  const std::vector<double> x = MakeData(d, kSteps, 42);
  std::vector<double> work(Generated<H>::work_size(kSteps) + 1);  // allocated once, untimed
  // The timed data too: this algorithm must give the kernel's result.
  const double want = Generated<H>::robustness(x.data(), kSteps, work.data());
  const double got = Run<H, A>(x.data(), kSteps, work.data());
  if (!Same(got, want)) Fail(AlgoName(A), H, kSteps, 0, got, want);
  for (auto _ : state) {
    double r = Run<H, A>(x.data(), kSteps, work.data());
    benchmark::DoNotOptimize(r);
  }
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(kSteps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);  // s/step
}

template <std::size_t H>
void CheckAndRegister() {
  Check<H>();
  for (Data d : {Data::kRandom, Data::kIncreasing, Data::kDecreasing}) {
    auto add = [&](auto algo_tag) {
      constexpr Algo kA = decltype(algo_tag)::value;
      const std::string name =
          std::string("window/") + AlgoName(kA) + "/" + DataName(d) + "/h:" + std::to_string(H);
      benchmark::RegisterBenchmark(name.c_str(), BM_Window<H, kA>, d);
    };
    add(std::integral_constant<Algo, Algo::kGenerated>{});
    add(std::integral_constant<Algo, Algo::kScan>{});
    add(std::integral_constant<Algo, Algo::kScanTuned>{});
    add(std::integral_constant<Algo, Algo::kDeque>{});
    add(std::integral_constant<Algo, Algo::kVanHerk>{});
  }
}

}  // namespace

int main(int argc, char** argv) {
  CheckAndRegister<1>();
  CheckAndRegister<3>();
  CheckAndRegister<7>();
  CheckAndRegister<15>();
  CheckAndRegister<31>();
  CheckAndRegister<63>();
  CheckAndRegister<255>();
  CheckAndRegister<1023>();
  std::fprintf(stderr, "window_bench: all algorithms agree with the generated kernels.\n");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
