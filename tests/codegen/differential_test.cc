// The correctness bar of the code generator: every generated kernel (single and batch)
// against the reference interpreter, on seeded random trajectories with N from 1 to 60,
// ties (values on a coarse grid) and NaN states; and for the formulas of finite horizon H,
// every kernel kind on N below, at and above H + 1 with NaN rows past H, and on trajectories
// whose rows past H lie on a page that cannot be read; and every linear formula on the block
// boundaries of its sweep (n = 1..40 and around multiples of 16). Any mismatch prints the
// formula and the trajectory.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "diagnostics.h"
#include "differential_registry.h"
#include "frontend.h"
#include "generated_spec.h"
#include "horizon.h"
#include "interpreter.h"
#include "kernel_plan.h"
#include "lower.h"
#include "model.h"

namespace tltl {
namespace {

using test::Agree;
using test::GridStates;
using test::Load;
using test::LoadedSpec;

std::string Show(const std::vector<double>& states, std::size_t n, std::size_t dim) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    out += "  ";
    for (std::size_t c = 0; c < dim; ++c) {
      out += (c ? ", " : "") + std::to_string(states[i * dim + c]);
    }
    out += "\n";
  }
  return out;
}

// Trajectory sets per formula: N = 1, N = 2, then random N in [1, 60]; the last ones hold NaN.
// The sanitizer build runs fewer (it is there for memory errors, not for more cases).
#ifdef TLTL_DIFFERENTIAL_TRIALS
constexpr int kTrials = TLTL_DIFFERENTIAL_TRIALS;
#else
constexpr int kTrials = 6;
#endif

TEST(Differential, KernelsAgreeWithTheInterpreter) {
  const auto& entries = test::Registry();
  ASSERT_GE(entries.size(), static_cast<std::size_t>(TLTL_DIFF_MIN_KERNELS));
  std::mt19937_64 rng(20261213);
  std::size_t checked = 0, failures = 0;
  for (const test::KernelEntry& k : entries) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    ASSERT_NE(def, nullptr) << k.spec << ": " << k.formula;
    const std::size_t dim = spec.model.state_dim;
    for (int trial = 0; trial < kTrials && failures < 10; ++trial) {
      std::size_t n = trial == 0 ? 1 : trial == 1 ? 2 : 1 + rng() % 60;
      const std::size_t count = 11;  // one batch of 8 lanes and a remainder of 3
      std::vector<double> all;
      std::vector<double> expected(count);
      std::vector<std::vector<double>> trajectories;
      for (std::size_t j = 0; j < count; ++j) {
        std::vector<double> s = GridStates(rng, n, dim);
        if (trial == kTrials - 1 && j % 2 == 0) s[rng() % s.size()] = std::nan("");
        Interpreter interp(spec.model, s.data(), n);
        expected[j] = interp.Robustness(def->root);
        all.insert(all.end(), s.begin(), s.end());
        trajectories.push_back(std::move(s));
      }
      std::vector<double> batch(count, 12345.0);
      k.batch(all.data(), n, count, batch.data());
      for (std::size_t j = 0; j < count; ++j) {
        double single = k.single(trajectories[j].data(), n);
        ++checked;
        if (Agree(single, expected[j]) && Agree(batch[j], expected[j])) continue;
        ++failures;
        ADD_FAILURE() << k.spec << ": formula " << k.formula << " = " << def->text
                      << "\n  interpreter " << expected[j] << ", kernel " << single << ", batch "
                      << batch[j] << ", n = " << n << ", trajectory:\n"
                      << Show(trajectories[j], n, dim);
      }
    }
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GE(checked, static_cast<std::size_t>(TLTL_DIFF_MIN_KERNELS) * kTrials * 11);
}

// The same bits (any NaN equals any NaN).
bool SameBits(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The horizon of a registered formula (kInfiniteHorizon for most).
std::int64_t HorizonOf(const test::KernelEntry& k) {
  const LoadedSpec& spec = Load(k.spec);
  return FormulaHorizons(spec.model.formulas)[spec.model.FindFormula(k.formula)->root];
}

// What every kernel kind but the signal returns for one trajectory of n rows.
struct AllKernels {
  double single = 0, grad = 0, smooth = 0, smooth_grad = 0;
  std::vector<double> gradient, smooth_gradient, prefix, monitor;
  test::ExplainResult explain{};
};

AllKernels RunAll(const test::KernelEntry& k, const double* s, std::size_t n, std::size_t dim) {
  AllKernels r;
  r.single = k.single(s, n);
  std::vector<double> work(k.grad_work_size(n) + 1);
  r.gradient.assign(n * dim, 7.0);
  r.grad = k.grad(s, n, r.gradient.data(), work.data());
  r.smooth = k.smooth(s, n, 10.0);
  r.smooth_gradient.assign(n * dim, 7.0);
  r.smooth_grad = k.smooth_grad(s, n, 10.0, r.smooth_gradient.data(), work.data());
  r.prefix.assign(n, 7.0);
  k.prefix(s, n, r.prefix.data());
  r.monitor.assign(n, 7.0);
  double again = 0;
  k.monitor(s, n, r.monitor.data(), &again);
  r.explain = k.explain(s, n);
  return r;
}

// `full` (n rows) is `cut` (H + 1 rows) with rows past H that do not count: the same values,
// the same gradient on rows 0..H and zero past them, prefix and monitor held after row H.
std::string CompareCut(const AllKernels& full, const AllKernels& cut, std::size_t dim) {
  std::string out;
  auto check = [&](bool ok, const std::string& what) {
    if (!ok) out += "  " + what + "\n";
  };
  check(SameBits(full.single, cut.single),
        "value " + std::to_string(full.single) + ", on rows 0..H " + std::to_string(cut.single));
  check(SameBits(full.grad, cut.grad), "grad's value");
  check(SameBits(full.smooth, cut.smooth), "smooth value");
  check(SameBits(full.smooth_grad, cut.smooth_grad), "smooth_grad's value");
  const std::size_t rows = cut.prefix.size();
  for (std::size_t k = 0; k < full.gradient.size(); ++k) {
    const bool past = k >= rows * dim;
    const double want = past ? (std::isnan(cut.grad) ? cut.grad : 0.0) : cut.gradient[k];
    const double smooth_want =
        past ? (std::isnan(cut.smooth_grad) ? cut.smooth_grad : 0.0) : cut.smooth_gradient[k];
    check(SameBits(full.gradient[k], want), "gradient[" + std::to_string(k) + "]");
    check(SameBits(full.smooth_gradient[k], smooth_want),
          "smooth gradient[" + std::to_string(k) + "]");
  }
  for (std::size_t t = 0; t < full.prefix.size(); ++t) {
    const std::size_t at = std::min(t, rows - 1);
    check(SameBits(full.prefix[t], cut.prefix[at]), "prefix[" + std::to_string(t) + "]");
    check(SameBits(full.monitor[t], cut.monitor[at]), "monitor after row " + std::to_string(t));
  }
  check(SameBits(full.explain.value, cut.explain.value) &&
            full.explain.found == cut.explain.found && full.explain.step == cut.explain.step &&
            full.explain.atom == cut.explain.atom && full.explain.negated == cut.explain.negated,
        "explanation");
  return out;
}

// Every formula of finite horizon H (up to 50): N below H + 1, exactly H + 1 (the window [0, H]
// ends at N - 1) and above, the rows past H all NaN. The interpreter reads no row past H
// either (its value is the one on rows 0..H), and the kernels agree with it and with
// themselves on rows 0..H, bit for bit.
TEST(Differential, FiniteHorizonsCutOffTheTrajectory) {
  std::mt19937_64 rng(20261217);
  std::size_t failures = 0, finite = 0;
  for (const test::KernelEntry& k : test::Registry()) {
    const std::int64_t h = HorizonOf(k);
    if (h == kInfiniteHorizon || h > 50) continue;
    ++finite;
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    const std::size_t dim = spec.model.state_dim, cut = static_cast<std::size_t>(h) + 1;
    const std::size_t ns[] = {1 + rng() % cut, cut, cut + 1, cut + 2 + rng() % 20};
    for (std::size_t n : ns) {
      if (failures >= 10) break;
      const std::size_t count = 11;  // one batch of 8 lanes and a remainder of 3
      std::vector<double> all;
      for (std::size_t j = 0; j < count; ++j) {
        std::vector<double> s = GridStates(rng, n, dim);
        for (std::size_t i = cut * dim; i < s.size(); ++i) s[i] = std::nan("");
        all.insert(all.end(), s.begin(), s.end());
      }
      std::vector<double> batch(count, 12345.0);
      k.batch(all.data(), n, count, batch.data());
      std::string problems;
      for (std::size_t j = 0; j < count; ++j) {
        const double* s = all.data() + j * n * dim;
        const std::size_t m = std::min(n, cut);
        const double oracle = Interpreter(spec.model, s, n).Robustness(def->root);
        const double oracle_cut = Interpreter(spec.model, s, m).Robustness(def->root);
        const AllKernels full = RunAll(k, s, n, dim);
        if (!SameBits(oracle, oracle_cut)) problems += "  the interpreter reads past H\n";
        if (!Agree(full.single, oracle)) {
          problems += "  kernel " + std::to_string(full.single) + ", interpreter " +
                      std::to_string(oracle) + "\n";
        }
        if (!SameBits(batch[j], full.single)) problems += "  batch differs from single\n";
        const std::vector<double> prefix = Interpreter(spec.model, s, n).Prefix(def->root);
        for (std::size_t t = 0; t < n; ++t) {
          if (!Agree(full.prefix[t], prefix[t])) {
            problems += "  prefix[" + std::to_string(t) + "] against the interpreter\n";
          }
        }
        if (n > cut) problems += CompareCut(full, RunAll(k, s, cut, dim), dim);
        if (!problems.empty()) {
          problems += "  (trajectory " + std::to_string(j) + ")\n" + Show(all, n, dim);
          break;
        }
      }
      if (problems.empty()) continue;
      ++failures;
      ADD_FAILURE() << k.spec << ": formula " << k.formula << " = " << def->text << ", horizon "
                    << h << ", n = " << n << "\n"
                    << problems;
    }
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(finite, 50u);  // the random specs have many bounded formulas
}

// Rows past the horizon are not read at all: trajectories whose row H + 1 would start on a
// page that cannot be read (PROT_NONE), with N far past H. A kernel that read it would crash.
TEST(Differential, FiniteHorizonKernelsReadNoRowPastIt) {
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  std::mt19937_64 rng(5);
  std::size_t checked = 0;
  for (const test::KernelEntry& k : test::Registry()) {
    const std::int64_t h = HorizonOf(k);
    if (h == kInfiniteHorizon || h > 50) continue;
    const LoadedSpec& spec = Load(k.spec);
    const std::size_t dim = spec.model.state_dim, cut = static_cast<std::size_t>(h) + 1;
    const std::size_t n = cut + 100, lanes = 8;
    // Trajectories 0..7, n rows apart; the last one's rows past H would be on the guard page.
    const std::size_t doubles = (lanes - 1) * n * dim + cut * dim;
    const std::size_t bytes = (doubles * sizeof(double) + page - 1) / page * page;
    void* map =
        mmap(nullptr, bytes + page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    ASSERT_NE(map, MAP_FAILED);
    char* const guard = static_cast<char*>(map) + bytes;
    ASSERT_EQ(mprotect(guard, page, PROT_NONE), 0);
    double* const base = reinterpret_cast<double*>(guard) - doubles;
    for (std::size_t i = 0; i < doubles; ++i) base[i] = 0.25 * static_cast<int>(rng() % 11) - 1.25;
    const double* const last = base + (lanes - 1) * n * dim;
    const AllKernels full = RunAll(k, last, n, dim);
    const AllKernels cut_rows = RunAll(k, last, cut, dim);
    const std::string problems = CompareCut(full, cut_rows, dim);
    EXPECT_TRUE(problems.empty()) << k.formula << ":\n" << problems;
    double out[lanes];
    k.batch(base, n, lanes, out);
    EXPECT_TRUE(SameBits(out[lanes - 1], full.single)) << k.formula;
    munmap(map, bytes + page);
    ++checked;
  }
  EXPECT_GT(checked, 50u);
}

// One NaN at every position of short trajectories: every row (the last one included, which
// the left operand of U/T never reads, docs/codegen.md "The NaN flag") and every column. The
// single, batch, signal and prefix kernels agree with the interpreter, NaN or not.
TEST(Differential, OneNanAtEveryPosition) {
  std::mt19937_64 rng(20261218);
  std::size_t failures = 0, checked = 0, nan_values = 0;
  for (const test::KernelEntry& k : test::Registry()) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    const std::size_t dim = spec.model.state_dim;
    for (std::size_t n : {1, 2, 3, 5, 9}) {
      if (failures >= 10) break;
      // One trajectory per (row, column) with the NaN there, one batch call for all.
      const std::vector<double> base = GridStates(rng, n, dim);
      const std::size_t count = n * dim;
      std::vector<double> all;
      for (std::size_t at = 0; at < count; ++at) {
        std::vector<double> s = base;
        s[at] = std::nan("");
        all.insert(all.end(), s.begin(), s.end());
      }
      std::vector<double> batch(count, 12345.0);
      k.batch(all.data(), n, count, batch.data());
      std::vector<double> signal(n), prefix(n);
      for (std::size_t at = 0; at < count && failures < 10; ++at) {
        const double* s = all.data() + at * n * dim;
        Interpreter interp(spec.model, s, n);
        const double expected = interp.Robustness(def->root);
        const std::vector<double> want_signal = interp.Signal(def->root);
        const std::vector<double> want_prefix = interp.Prefix(def->root);
        k.signal(s, n, signal.data());
        k.prefix(s, n, prefix.data());
        const double single = k.single(s, n);
        ++checked;
        if (std::isnan(expected)) ++nan_values;
        std::string problems;
        if (!Agree(single, expected)) problems += "  kernel " + std::to_string(single) + "\n";
        if (!Agree(batch[at], expected)) problems += "  batch " + std::to_string(batch[at]) + "\n";
        for (std::size_t t = 0; t < n; ++t) {
          if (!Agree(signal[t], want_signal[t])) {
            problems += "  signal[" + std::to_string(t) + "] " + std::to_string(signal[t]) +
                        ", interpreter " + std::to_string(want_signal[t]) + "\n";
          }
          if (!Agree(prefix[t], want_prefix[t])) {
            problems += "  prefix[" + std::to_string(t) + "] " + std::to_string(prefix[t]) +
                        ", interpreter " + std::to_string(want_prefix[t]) + "\n";
          }
        }
        if (problems.empty()) continue;
        ++failures;
        ADD_FAILURE() << k.spec << ": formula " << k.formula << " = " << def->text
                      << "\n  interpreter " << expected << ", n = " << n << ", NaN at row "
                      << at / dim << ", column " << at % dim << "\n"
                      << problems << "trajectory:\n"
                      << Show(std::vector<double>(s, s + n * dim), n, dim);
      }
    }
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(checked, 10000u);
  EXPECT_GT(nan_values, 1000u);  // and many of them are not NaN (a row the value does not read)
  EXPECT_LT(nan_values, checked);
}

// The linear sweep computes its atoms kBlockSteps (16) steps at a time (docs/codegen.md, "Atoms
// in blocks"): every linear formula on every n from 1 to 40 and around multiples of the block
// (47..49, 63..65, 79..81), with a NaN at a random step of the last trajectory for every third
// n. The single kernel against the interpreter; the batch's 8 lanes and its remainder, and every
// suffix of the signal, against the single kernel bit for bit.
TEST(Differential, BlockBoundariesOfTheLinearSweep) {
  static_assert(kBlockSteps == 16, "the lengths below are around multiples of 16");
  std::vector<std::size_t> ns;
  for (std::size_t n = 1; n <= 40; ++n) ns.push_back(n);
  for (std::size_t m : {3, 4, 5}) {
    for (std::size_t n : {m * 16 - 1, m * 16, m * 16 + 1}) ns.push_back(n);
  }
  std::mt19937_64 rng(20261218);
  std::size_t failures = 0, linear = 0, blocked = 0;
  for (const test::KernelEntry& k : test::Registry()) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    // (Only the linear sweep has blocks: a formula whose kernels are its time mirror's column
    // evaluation is not one, though its own kernel plan may be linear.)
    const FormulaPlan plan = LowerFormula(spec.model, *def);
    if (!plan.linear) continue;
    ++linear;
    if (plan.block_steps > 0) ++blocked;
    const std::size_t dim = spec.model.state_dim;
    for (std::size_t n : ns) {
      if (failures >= 10) break;
      const std::size_t count = 9;  // one batch of 8 lanes and a remainder of 1
      std::vector<double> all;
      for (std::size_t j = 0; j < count; ++j) {
        const std::vector<double> s = GridStates(rng, n, dim);
        all.insert(all.end(), s.begin(), s.end());
      }
      if (n % 3 == 0) all[(count - 1) * n * dim + rng() % (n * dim)] = std::nan("");
      std::vector<double> batch(count, 12345.0), signal(n, 12345.0);
      k.batch(all.data(), n, count, batch.data());
      std::string problems;
      for (std::size_t j = 0; j < count && problems.empty(); ++j) {
        const double* s = all.data() + j * n * dim;
        const double single = k.single(s, n);
        if (j == 0 || j == count - 1) {
          const double oracle = Interpreter(spec.model, s, n).Robustness(def->root);
          if (!Agree(single, oracle)) {
            problems += "  kernel " + std::to_string(single) + ", interpreter " +
                        std::to_string(oracle) + "\n";
          }
        }
        if (!SameBits(batch[j], single)) problems += "  batch differs from single\n";
        k.signal(s, n, signal.data());
        for (std::size_t t = 0; t < n; ++t) {
          if (!SameBits(signal[t], k.single(s + t * dim, n - t))) {
            problems += "  signal[" + std::to_string(t) + "] differs from the suffix's value\n";
            break;
          }
        }
        if (!problems.empty()) problems += "  (trajectory " + std::to_string(j) + ")\n";
      }
      if (problems.empty()) continue;
      ++failures;
      ADD_FAILURE() << k.spec << ": formula " << k.formula << " = " << def->text << ", n = " << n
                    << "\n"
                    << problems;
    }
  }
  EXPECT_EQ(failures, 0u);
  // The atoms of edges.tltl and functions.tltl (27 formulas) and of some random specs; the
  // sanitizer build has only the first random spec (11 more), the default build 6 (45 in all).
  EXPECT_GE(blocked, 35u);
  EXPECT_GT(linear, blocked);
}

TEST(Differential, EmptyTrajectoryIsNaN) {
  for (const test::KernelEntry& k : test::Registry()) {
    EXPECT_TRUE(std::isnan(k.single(nullptr, 0))) << k.formula;
    double out[3] = {0, 0, 0};
    k.batch(nullptr, 0, 3, out);
    for (double v : out) EXPECT_TRUE(std::isnan(v)) << k.formula;
  }
}

}  // namespace
}  // namespace tltl
