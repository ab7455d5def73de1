// Plans one formula's kernel: which formula and scalar nodes it needs, which nodes do not
// depend on the window's end (so one value per time step serves every window), whether the
// formula runs in one linear backward sweep or needs the quadratic column evaluation, and
// what one time step costs.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model.h"

namespace tltl {

enum class KernelClass {
  kLinear,     // one backward sweep: O(N * |phi|) time, O(|phi|) state, no work memory
  kQuadratic,  // column by column: O(N^2 * |phi|) time, O(N * |phi|) work memory
  kCubic,      // as quadratic, and some U/T has temporal operands on both sides (or bounds
               // with a temporal left operand): O(N^3) time, O(N^2) work memory
};

/// Operation counts of one time step of the linear sweep (per trajectory). PlanKernel fills in
/// the atoms' arithmetic; the code generator adds the formula recurrences it emits.
struct StepCost {
  int sqrt = 0;
  int minmax = 0;          // min and max, in arithmetic and in the formula recurrences
  int addsub = 0;          // + - and negation
  int muldiv = 0;          // * / and squares, scaling included
  int transcendental = 0;  // exp log sin cos tan atan2 pow abs
  int state_doubles = 0;   // doubles the sweep keeps between steps
};

struct KernelPlan {
  NodeId root = 0;
  std::vector<NodeId> nodes;             // formula nodes the root reaches, children first
  std::vector<NodeId> atoms;             // atom indices used, ascending
  std::vector<NodeId> scalars;           // scalar nodes the atoms need, children first
  std::vector<bool> window_independent;  // by formula node id: no temporal operator below
  std::vector<bool> left_safe;           // by formula node id: a U/T left operand the sweep handles
  KernelClass kind = KernelClass::kLinear;
  StepCost cost;
  bool reads_state = false;
};

/// Plans the kernel of the formula rooted at `root`.
KernelPlan PlanKernel(const Model& model, NodeId root);

/// "linear", "quadratic" or "cubic", with the time and memory it costs, for headers and docs.
std::string DescribeClass(KernelClass kind);

/// Largest bounded-operator buffer (in doubles, over all bounded operators of a formula) the
/// linear kernel keeps on the stack; beyond it the buffers live in caller work memory.
inline constexpr std::int64_t kMaxStackBuffer = 512;

}  // namespace tltl
