// The time loops of past-time formulas (lower.cc, PlanPasses; docs/codegen.md, "Past-time
// operators"): how many loops a formula runs, in which direction, which loop computes each
// operator and which values are stored for a later loop; which formulas run as their time
// mirror (FormulaPlan::reversed), which with pre-passes (FormulaPlan::pre), and which `tltlc
// emit` refuses (UnsupportedPast). The
// values themselves are the differential test's (tests/codegen).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lower.h"
#include "test_util.h"

namespace tltl {
namespace {

constexpr const char* kHeader = "state x, y\n";

using testing::Compile;
using testing::Planned;

// The plan of the spec's only formula `f`.
Planned Plan(const std::string& formula) { return testing::Plan(kHeader, formula); }

// The loop of the first node (children first) with operator `op`, or -1.
int LoopOf(const Planned& p, FormulaOp op) {
  for (NodeId id : p.plan.kernel.nodes) {
    if (p.spec.model.formulas.node(id).op == op) return p.plan.pass_of[id];
  }
  return -1;
}

std::vector<bool> Directions(const FormulaPlan& plan) {
  std::vector<bool> forward;
  for (const TimePass& pass : plan.passes) forward.push_back(pass.forward);
  return forward;
}

TEST(TimeLoops, FutureFormulasRunOneSweep) {
  const Planned p = Plan("G (x > 0 -> F (y > 0))");
  ASSERT_EQ(p.plan.passes.size(), 1u);
  EXPECT_FALSE(p.plan.has_forward());
  EXPECT_TRUE(p.plan.stored.empty());
  EXPECT_EQ(DescribePasses(p.plan), "");
}

TEST(TimeLoops, PastUnderFutureRunsAForwardPassBeforeTheSweep) {
  const Planned p = Plan("G (x > 0 -> O (y > 0))");
  ASSERT_EQ(p.plan.passes.size(), 2u);
  EXPECT_EQ(Directions(p.plan), (std::vector<bool>{true, false}));
  EXPECT_EQ(LoopOf(p, FormulaOp::kOnce), 0);
  EXPECT_EQ(LoopOf(p, FormulaOp::kImplies), 0);  // a connective runs as early as it can
  EXPECT_EQ(LoopOf(p, FormulaOp::kAlways), 1);
  ASSERT_EQ(p.plan.stored.size(), 1u);  // the implication, which G reads
  EXPECT_EQ(p.spec.model.formulas.node(p.plan.stored[0]).op, FormulaOp::kImplies);
  EXPECT_EQ(DescribePasses(p.plan), ", after a forward pass (past-time operators)");
}

TEST(TimeLoops, PastOverFutureRunsABackwardPassFirst) {
  const Planned p = Plan("G (x > 0 -> O (F[0,5] (y > 0)))");
  ASSERT_EQ(p.plan.passes.size(), 3u);
  EXPECT_EQ(Directions(p.plan), (std::vector<bool>{false, true, false}));
  EXPECT_EQ(LoopOf(p, FormulaOp::kEventually), 0);
  EXPECT_EQ(LoopOf(p, FormulaOp::kOnce), 1);
  EXPECT_EQ(LoopOf(p, FormulaOp::kImplies), 1);
  EXPECT_EQ(LoopOf(p, FormulaOp::kAlways), 2);
  ASSERT_EQ(p.plan.passes[0].stored.size(), 1u);  // F[0,5], which O reads
  ASSERT_EQ(p.plan.passes[1].stored.size(), 1u);  // the implication, which G reads
  EXPECT_TRUE(p.plan.passes[2].stored.empty());
  EXPECT_TRUE(p.plan.needs_work());
  EXPECT_NE(DescribePasses(p.plan).find("after 2 passes over the steps"), std::string::npos);
}

TEST(TimeLoops, APastRootIsStoredForTheSweep) {
  const Planned p = Plan("H (x > 0)");
  ASSERT_EQ(p.plan.passes.size(), 2u);
  ASSERT_EQ(p.plan.stored.size(), 1u);
  EXPECT_EQ(p.plan.stored[0], p.plan.kernel.root);
}

TEST(TimeLoops, StateFormulasRunInEveryLoopThatReadsThem) {
  // The sweep's F and the forward pass's O both read x > 0.
  const Planned p = Plan("F (x > 0) && G (O (x > 0))");
  ASSERT_EQ(p.plan.passes.size(), 2u);
  EXPECT_EQ(p.plan.passes[0].inputs.atoms.size(), 1u);
  EXPECT_EQ(p.plan.passes[1].inputs.atoms.size(), 1u);
}

TEST(TimeLoops, PastOperatorsInTheColumnEvaluationAreOneLoop) {
  const Planned p = Plan("(F (x > 0)) U (O (F (y > 0)))");
  EXPECT_FALSE(p.plan.linear);
  EXPECT_FALSE(p.plan.reversed);
  EXPECT_EQ(p.plan.passes.size(), 1u);
  EXPECT_TRUE(p.plan.kernel.past_unsupported.empty());
}

TEST(TimeLoops, AnSLeftOperandThatReadsBackRunsAsTheTimeMirror) {
  for (const char* formula : {"(O (x > 0)) S (y > 0)", "G ((x > 0 S y > 0) S (y > 0.5))",
                              "F ((H[0,2] (x > 0)) S[1,4] (y > 0))"}) {
    const Planned p = Plan(formula);
    EXPECT_TRUE(p.plan.reversed) << formula;
    EXPECT_FALSE(p.plan.linear) << formula;  // the mirror's column evaluation
    ASSERT_NE(p.plan.mirror, nullptr);
    EXPECT_EQ(&PlannedModel(p.spec.model, p.plan), p.plan.mirror.get());
    EXPECT_EQ(UnsupportedPast(p.spec.model, p.spec.model.outputs[0].root), "") << formula;
    EXPECT_NE(DescribePasses(p.plan).find("time mirror"), std::string::npos);
    EXPECT_FALSE(p.plan.monitor.constant) << formula;
  }
}

TEST(TimeLoops, MirroredHorizonIsTheFormulasOwn) {
  // F[0,3] reads rows 0..3 and the S below it reads only earlier rows: horizon 3 (the mirror,
  // O[0,3] over S's mirror U, would read to the end).
  const Planned p = Plan("F[0,3] ((O (x > 0)) S (y > 0))");
  EXPECT_TRUE(p.plan.reversed);
  EXPECT_EQ(p.plan.horizon, 3);
}

TEST(TimeLoops, PastSafeLeftOperandsNeedNoMirror) {
  for (const char* formula : {"(Y (F (x > 0))) S (y > 0)", "(F[0,2] (Y (x > 0))) S (y > 0)",
                              "(H[1,1] (G (x > 0))) S (y > 0)"}) {
    const Planned p = Plan(formula);
    EXPECT_FALSE(p.plan.reversed) << formula;
    EXPECT_TRUE(p.plan.linear) << formula;
    EXPECT_TRUE(p.plan.has_forward()) << formula;
  }
}

TEST(TimeLoops, AnSBesideAUThatReadsAheadIsPreEvaluated) {
  // The S reads back and the U reads ahead: neither the formula nor its mirror has kernels, so
  // the S runs first, through its own time mirror, into the array the formula reads it from.
  const Planned p = Plan("((O (x > 0)) S (y > 0)) && (F (x > 0)) U (y > 0)");
  EXPECT_FALSE(p.plan.reversed);
  ASSERT_EQ(p.plan.pre.size(), 1u);
  const PrePass& pre = p.plan.pre[0];
  EXPECT_EQ(p.spec.model.formulas.node(pre.node).op, FormulaOp::kSince);
  EXPECT_TRUE(pre.plan->reversed);
  EXPECT_TRUE(p.plan.kernel.pre_evaluated[pre.node]);
  EXPECT_TRUE(p.plan.kernel.window_independent[pre.node]);
  ASSERT_LT(pre.array, p.plan.column_arrays.size());
  EXPECT_EQ(p.plan.column_arrays[pre.array], pre.node);
  EXPECT_FALSE(p.plan.pre_reads_end);  // a past formula: the prefix in one evaluation
  // Only the atoms below the S are in the main evaluation (the O is the pre-pass's).
  for (NodeId id : p.plan.kernel.nodes) {
    EXPECT_NE(p.spec.model.formulas.node(id).op, FormulaOp::kOnce);
  }
  EXPECT_EQ(p.plan.kernel.atoms.size(), 2u);
  // The pre-pass's work memory follows the main evaluation's, and its tape its tape.
  EXPECT_EQ(p.plan.pre_work.At(10), static_cast<long double>(10 * p.plan.column_arrays.size()));
  EXPECT_EQ(p.plan.work_doubles.At(10), p.plan.pre_work.At(10) + pre.plan->work_doubles.At(10));
  EXPECT_GT(p.plan.tape_ops.At(10), pre.plan->tape_ops.At(10));
  EXPECT_NE(DescribePasses(p.plan).find("1 pre-pass"), std::string::npos);
  EXPECT_FALSE(p.plan.monitor.constant);
}

TEST(TimeLoops, PreEvaluatedFutureValuesAreTheWholeWindows) {
  // An S over a future operator has values that depend on the window's end: the prefix kernel
  // evaluates each prefix, and the class is the pre-pass's when it is the larger (cubic: the
  // mirror's bounded U has a temporal left operand).
  const Planned future = Plan("((O (F (y > 0))) S (y > 0)) -> (G (x > 0)) U (y > 0)");
  ASSERT_EQ(future.plan.pre.size(), 1u);
  EXPECT_TRUE(future.plan.pre_reads_end);
  EXPECT_NE(OverTimeCostLine(future.plan).find("per suffix or prefix"), std::string::npos);
  const Planned cubic = Plan("(F ((H (x > 0)) S[0,2] (y > 0))) U (x < 0.5)");
  ASSERT_EQ(cubic.plan.pre.size(), 1u);
  EXPECT_EQ(cubic.plan.pre[0].plan->kernel.kind, KernelClass::kCubic);
  EXPECT_EQ(cubic.plan.kernel.kind, KernelClass::kCubic);
  // Two S sub-formulas, each with a pre-pass of its own; an S in an S left operand is its
  // outer S's.
  EXPECT_EQ(Plan("(((O (x > 0)) S (y > 0)) || F ((O (y > 0)) S (x > 0.25))) && (F (x > 0)) U "
                 "(y > 0)")
                .plan.pre.size(),
            2u);
  EXPECT_EQ(Plan("(((O (x > 0)) S (y > 0)) S (x > 0.5)) && (F (x > 0)) U (y > 0)").plan.pre.size(),
            1u);
}

TEST(TimeLoops, AUInAnSLeftOperandIsPreEvaluatedInMirroredTime) {
  // The S's own left operand has the U that reads ahead: the formula's mirror runs, with the
  // U's mirror (an S) in a pre-pass, itself run as its mirror (the U, over the rows forward).
  const Planned p = Plan("((O (x > 0)) && ((F (x > 0)) U (y > 0))) S (x < 0.5)");
  EXPECT_TRUE(p.plan.reversed);
  ASSERT_EQ(p.plan.pre.size(), 1u);
  EXPECT_EQ(p.spec.model.formulas.node(p.plan.pre[0].node).op, FormulaOp::kUntil);
  EXPECT_TRUE(p.plan.pre[0].plan->reversed);
  EXPECT_NE(DescribePasses(p.plan).find("time mirror over the reversed rows"), std::string::npos);
  EXPECT_NE(DescribePasses(p.plan).find("1 pre-pass (a `U` or `T` sub-formula"), std::string::npos);
}

TEST(TimeLoops, AFutureValueInAULeftOperandIsPreEvaluatedPerWindowEnd) {
  // The S reads a future value and the U's left operand reads it on windows that end at every
  // step: its pre-pass runs once per window end, on the rows up to it, into its column.
  const Planned p = Plan("(((O (F (x > 0))) S (y > 0)) && F (x > 0)) U (y > 0)");
  ASSERT_EQ(p.plan.pre.size(), 1u);
  const PrePass& pre = p.plan.pre[0];
  EXPECT_TRUE(pre.per_column);
  EXPECT_TRUE(p.plan.kernel.pre_per_column[pre.node]);
  EXPECT_FALSE(p.plan.kernel.window_independent[pre.node]);  // a column node
  EXPECT_FALSE(p.plan.pre_reads_end);                        // its columns are the prefixes' own
  EXPECT_EQ(p.plan.kernel.kind, KernelClass::kCubic);
  // n runs of the pre-pass: its tape n times over.
  EXPECT_GE(p.plan.tape_ops.At(20), 20 * pre.plan->tape_ops.At(20));
  EXPECT_NE(DescribePasses(p.plan).find("once per window end"), std::string::npos);
}

TEST(TimeLoops, EveryFormulaHasKernels) {
  const auto why = [](const std::string& formula) {
    const testing::Compiled spec = Compile(std::string(kHeader) + "formula f = " + formula + "\n");
    EXPECT_TRUE(spec.ok) << spec.Render();
    return UnsupportedPast(spec.model, spec.model.outputs[0].root);
  };
  // Directly, as the time mirror (T's mirror too), with pre-passes in either time, and pre-passes
  // with pre-passes of their own.
  for (const char* formula :
       {"G (x > 0 -> O (F (y > 0)))", "(O (x > 0)) S (y > 0)", "((O (x > 0)) S (y > 0)) T (x > 0)",
        "(x > 0) T ((O (x > 0)) S (y > 0))", "((O (x > 0)) S (y > 0)) && (F (x > 0)) U (y > 0)",
        "((O (x > 0)) && ((F (x > 0)) U (y > 0))) S (x < 0.5)",
        "(((O (F (x > 0))) S (y > 0)) && F (x > 0)) U (y > 0)",
        "((((O (F (x > 0))) S (y > 0)) && F (x > 0)) U (y > 0)) S ((F (x > 0.25)) U (y < 0.5))",
        "(((O ((((O (F (x > 0))) S (y > 0)) && F (x > 0)) U (y > 0))) S (x < 0.5)) && X (y > 0)) U "
        "(x > 0.5)"}) {
    EXPECT_EQ(why(formula), "") << formula;
  }
  const Planned nested =
      Plan("((((O (F (x > 0))) S (y > 0)) && F (x > 0)) U (y > 0)) S ((F (x > 0.25)) U (y < 0.5))");
  EXPECT_TRUE(nested.plan.reversed);
  std::size_t inner = 0;
  for (const PrePass& pre : nested.plan.pre) inner += pre.plan->pre.size();
  EXPECT_GE(inner, 1u);  // a pre-pass with a pre-pass
}

}  // namespace
}  // namespace tltl
