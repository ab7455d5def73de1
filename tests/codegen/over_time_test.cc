// The kernels over time against the reference interpreter and against the whole-trajectory
// kernel, on every random formula of the differential test: NAME_signal (rho on every
// suffix), NAME_prefix and NAME_monitor (rho on every prefix, the monitor checked after every
// push and after reset), their batch forms, and NAME_explain's witness (also by perturbing
// it). N from 1 to 40, ties (values on a coarse grid) and NaN states; the explanation also on
// tie-free trajectories.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "differential_registry.h"
#include "generated_spec.h"
#include "interpreter.h"
#include "model.h"

namespace tltl {
namespace {

using test::Agree;
using test::GridStates;
using test::Load;
using test::LoadedSpec;

// The same bits (any NaN equals any NaN: the payload of an input NaN is not the policy's).
bool SameBits(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

std::vector<double> SmoothStates(std::mt19937_64& rng, std::size_t n, std::size_t dim) {
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  std::vector<double> s(n * dim);
  for (double& v : s) v = u(rng);
  return s;
}

#ifdef TLTL_DIFFERENTIAL_TRIALS
constexpr int kTrials = TLTL_DIFFERENTIAL_TRIALS;
#else
constexpr int kTrials = 5;
#endif

TEST(OverTime, SignalPrefixAndMonitorAgreeWithTheInterpreterAndTheKernel) {
  const auto& entries = test::Registry();
  ASSERT_GE(entries.size(), static_cast<std::size_t>(TLTL_DIFF_MIN_KERNELS));
  std::mt19937_64 rng(20261217);
  std::size_t failures = 0, checked = 0, constant = 0;
  for (const test::KernelEntry& k : entries) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    ASSERT_NE(def, nullptr) << k.spec << ": " << k.formula;
    constant += k.monitor_constant ? 1 : 0;
    const std::size_t dim = spec.model.state_dim;
    for (int trial = 0; trial < kTrials && failures < 10; ++trial) {
      const std::size_t n = trial == 0 ? 1 : trial == 1 ? 2 : 1 + rng() % 40;
      std::vector<double> s = GridStates(rng, n, dim);
      if (trial == kTrials - 1 && !s.empty()) s[rng() % s.size()] = std::nan("");
      Interpreter interp(spec.model, s.data(), n);
      const std::vector<double> signal = interp.Signal(def->root);
      const std::vector<double> prefix = interp.Prefix(def->root);
      std::vector<double> ks(n, 7.0), kp(n, 7.0), km(n, 7.0);
      double again = 7.0;
      k.signal(s.data(), n, ks.data());
      k.prefix(s.data(), n, kp.data());
      k.monitor(s.data(), n, km.data(), &again);
      std::string problems;
      for (std::size_t t = 0; t < n; ++t) {
        const double suffix = k.single(s.data() + t * dim, n - t);
        const double head = k.single(s.data(), t + 1);
        if (!Agree(ks[t], signal[t]) || !SameBits(ks[t], suffix)) {
          problems += "  signal[" + std::to_string(t) + "] = " + std::to_string(ks[t]) +
                      ", interpreter " + std::to_string(signal[t]) + ", kernel on the suffix " +
                      std::to_string(suffix) + "\n";
        }
        if (!Agree(kp[t], prefix[t]) || !SameBits(kp[t], head)) {
          problems += "  prefix[" + std::to_string(t) + "] = " + std::to_string(kp[t]) +
                      ", interpreter " + std::to_string(prefix[t]) + ", kernel on the prefix " +
                      std::to_string(head) + "\n";
        }
        if (!SameBits(km[t], head)) {
          problems += "  monitor after row " + std::to_string(t) + " = " + std::to_string(km[t]) +
                      ", kernel on the prefix " + std::to_string(head) + "\n";
        }
      }
      if (!SameBits(again, k.single(s.data(), 1))) {
        problems += "  monitor after reset and one row = " + std::to_string(again) + "\n";
      }
      ++checked;
      if (problems.empty()) continue;
      ++failures;
      ADD_FAILURE() << k.spec << ": formula " << k.formula << " = " << def->text << ", n = " << n
                    << (k.monitor_constant ? " (constant-memory monitor)" : "") << "\n"
                    << problems;
    }
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GE(checked, entries.size() * kTrials);
  // The fragment is not empty: most random formulas get the constant-memory monitor.
  EXPECT_GT(constant, entries.size() / 4);
}

TEST(OverTime, BatchFormsEqualTheSingleOnes) {
  std::mt19937_64 rng(7);
  for (const test::KernelEntry& k : test::Registry()) {
    const LoadedSpec& spec = Load(k.spec);
    const std::size_t dim = spec.model.state_dim, n = 1 + rng() % 12, count = 3;
    const std::vector<double> s = GridStates(rng, n * count, dim);
    std::vector<double> signal(n * count), prefix(n * count), one(n);
    k.signal_batch(s.data(), n, count, signal.data());
    k.prefix_batch(s.data(), n, count, prefix.data());
    for (std::size_t j = 0; j < count; ++j) {
      k.signal(s.data() + j * n * dim, n, one.data());
      for (std::size_t t = 0; t < n; ++t) ASSERT_TRUE(SameBits(signal[j * n + t], one[t]));
      k.prefix(s.data() + j * n * dim, n, one.data());
      for (std::size_t t = 0; t < n; ++t) ASSERT_TRUE(SameBits(prefix[j * n + t], one[t]));
    }
  }
}

TEST(OverTime, EmptyTrajectoryWritesNothing) {
  for (const test::KernelEntry& k : test::Registry()) {
    double out = 5.0;
    k.signal(nullptr, 0, &out);
    k.prefix(nullptr, 0, &out);
    EXPECT_EQ(out, 5.0) << k.formula;
  }
}

// The witness names an atom value equal to the result (with its sign), or there is none and
// the value is +-rho_max; on tie-free trajectories it is the interpreter's witness.
TEST(OverTime, ExplainNamesTheDecidingAtom) {
  std::mt19937_64 rng(11);
  std::size_t failures = 0, found = 0;
  for (const test::KernelEntry& k : test::Registry()) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    const std::size_t dim = spec.model.state_dim;
    for (int trial = 0; trial < 3 && failures < 10; ++trial) {
      const std::size_t n = 1 + rng() % 30;
      std::vector<double> s = trial == 0 ? GridStates(rng, n, dim) : SmoothStates(rng, n, dim);
      Interpreter interp(spec.model, s.data(), n);
      const test::ExplainResult x = k.explain(s.data(), n);
      const Witness w = interp.Explain(def->root);
      const double value = k.single(s.data(), n);
      std::string problem;
      if (!SameBits(x.value, value)) problem = "value differs from the kernel's";
      if (x.found) {
        ++found;
        // (Agree: with FMA instructions the kernel rounds a product and a sum once.)
        const double atom = interp.AtomValue(x.atom, x.step);
        if (!(x.step < n) || !Agree(x.negated ? -atom : atom, value)) {
          problem = "the named atom value is not the result";
        }
        // (A Boolean field's atom is +-rho_max at every step: it ties even on smooth states. So
        // do two atoms that are each other's negation there, as x > 0.5 and abs(x) < 0.5 for
        // x > 0: either may be named, with its sign.)
        const bool boolean =
            spec.model.atoms[x.atom].boolean || (w.found && spec.model.atoms[w.atom].boolean);
        if (trial > 0 && w.found && !boolean &&
            (w.step != x.step || std::fabs(interp.AtomValue(w.atom, w.step)) != std::fabs(atom))) {
          problem = "a different witness than the interpreter's on a tie-free trajectory";
        }
      } else if (!std::isnan(value) && std::fabs(value) != spec.model.rho_max) {
        // Without a witness the value is a constant's: +-rho_max (on a tie with an atom, the
        // recurrences may select either).
        problem = "no witness, but the value is not +-rho_max";
      }
      if (problem.empty()) continue;
      ++failures;
      ADD_FAILURE() << k.spec << ": formula " << k.formula << " = " << def->text << ", n = " << n
                    << ": " << problem << " (kernel: step " << x.step << ", atom " << x.atom
                    << (x.negated ? ", negated" : "") << "; interpreter: step " << w.step
                    << ", atom " << w.atom << ")";
    }
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(found, 0u);
}

// The perturbation check: moving the named atom at the named step moves the value
// with it. On tie-free trajectories, each state component of the named row is moved by +h and
// by -h; where the atom changes, the kernel's value on the moved trajectory must be the moved
// atom's value (with its sign) on both sides. A side that keeps the old value is a kink (the
// critical path switched to a near-tied competitor: the kernel is not differentiable there),
// which may happen rarely; a side that is neither is a failure.
TEST(OverTime, PerturbingTheExplainedAtomMovesTheValueByTheSameAmount) {
  std::mt19937_64 rng(12);
  std::size_t failures = 0, moved = 0, kinks = 0;
  for (const test::KernelEntry& k : test::Registry()) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    const std::size_t dim = spec.model.state_dim;
    for (int trial = 0; trial < 2 && failures < 10; ++trial) {
      const std::size_t n = 1 + rng() % 30;
      const std::vector<double> s = SmoothStates(rng, n, dim);
      const test::ExplainResult x = k.explain(s.data(), n);
      if (!x.found || std::isnan(x.value)) continue;
      const double sign = x.negated ? -1.0 : 1.0;
      const double atom_before = Interpreter(spec.model, s.data(), n).AtomValue(x.atom, x.step);
      for (std::size_t j = 0; j < dim; ++j) {
        int sides = 0;
        bool atom_moved = false;
        std::string problem;
        for (const double h : {1e-6, -1e-6}) {
          std::vector<double> moved_states = s;
          moved_states[x.step * dim + j] += h;
          const double atom =
              Interpreter(spec.model, moved_states.data(), n).AtomValue(x.atom, x.step);
          if (atom == atom_before) continue;  // the atom does not read component j
          atom_moved = true;
          const double value = k.single(moved_states.data(), n);
          // (Agree: with FMA instructions the kernel rounds an atom's product and sum once,
          // the interpreter twice; the perturbation is 1e-6, far above that.)
          if (Agree(value, sign * atom)) {
            ++sides;
          } else if (value != x.value) {
            problem = "the value moved by another amount than the atom: " +
                      std::to_string(value - x.value) + " against " +
                      std::to_string(sign * (atom - atom_before));
          }
        }
        if (!atom_moved) continue;
        ++moved;
        if (problem.empty() && sides == 1) ++kinks;
        if (problem.empty() && sides == 0) problem = "the value did not move with the atom";
        if (problem.empty()) continue;
        ++failures;
        ADD_FAILURE() << k.spec << ": formula " << k.formula << " = " << def->text << ", n = " << n
                      << ", atom " << x.atom << " at step " << x.step << ", component " << j << ": "
                      << problem;
      }
    }
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(moved, 100u);
  EXPECT_LE(kinks * 50, moved) << kinks << " kinks in " << moved << " perturbations";
}

}  // namespace
}  // namespace tltl
