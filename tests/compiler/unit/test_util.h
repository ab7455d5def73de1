// Helpers shared by the front-end unit tests: compile a spec from a string, look for a
// diagnostic by severity, phrase and line:column, evaluate a formula on a trajectory, and plan
// the kernels of a spec's only formula.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "diagnostics.h"
#include "frontend.h"
#include "interpreter.h"
#include "lower.h"
#include "model.h"

namespace tltl::testing {

/// A compiled spec: the source file (which the diagnostics refer to), its diagnostics and model.
struct Compiled {
  std::unique_ptr<SourceFile> file;
  std::unique_ptr<Diagnostics> diags;
  Model model;
  bool ok = false;

  std::string Render() const { return diags->Render(); }
  int Count(Severity severity) const {
    int n = 0;
    for (const Diagnostic& d : diags->all()) n += d.severity == severity ? 1 : 0;
    return n;
  }
};

inline Compiled Compile(std::string text, std::string name = "test.tltl") {
  Compiled c;
  c.file = std::make_unique<SourceFile>(std::move(name), std::move(text));
  c.diags = std::make_unique<Diagnostics>(*c.file);
  c.ok = CompileSpec(*c.file, *c.diags, c.model);
  return c;
}

/// Success when `c` has a diagnostic of `severity` whose message contains `phrase` and that
/// starts at 1-based `line`:`column`.
inline ::testing::AssertionResult HasDiag(const Compiled& c, Severity severity,
                                          std::string_view phrase, int line, int column) {
  for (const Diagnostic& d : c.diags->all()) {
    if (d.severity != severity || d.message.find(phrase) == std::string::npos) continue;
    auto [l, col] = c.file->LineColumn(d.range.begin);
    if (l == line && col == column) return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no diagnostic containing \"" << phrase << "\" at "
                                       << line << ":" << column << "; got:\n"
                                       << c.Render();
}

inline ::testing::AssertionResult HasError(const Compiled& c, std::string_view phrase, int line,
                                           int column) {
  return HasDiag(c, Severity::kError, phrase, line, column);
}

/// Compiles `source`, which must compile, and returns rho(formula, 0, N-1) over `rows` (each
/// row one state, in declaration order).
inline double Rho(const std::string& source, const std::vector<std::vector<double>>& rows,
                  const std::string& formula = "f") {
  Compiled c = Compile(source);
  if (!c.ok) {
    ADD_FAILURE() << "spec does not compile:\n" << source << "\n" << c.Render();
    return 0;
  }
  const FormulaDef* def = c.model.FindFormula(formula);
  if (def == nullptr) {
    ADD_FAILURE() << "no formula " << formula;
    return 0;
  }
  std::vector<double> states;
  for (const std::vector<double>& row : rows) {
    EXPECT_EQ(row.size(), c.model.state_dim);
    states.insert(states.end(), row.begin(), row.end());
  }
  Interpreter interp(c.model, states.data(), rows.size());
  return interp.Robustness(def->root);
}

/// A spec whose only formula is `f`, and the plan of its kernels (lower.h).
struct Planned {
  Compiled spec;
  FormulaPlan plan;
};

/// Compiles `header` + "formula f = " + `formula`, which must compile, and plans its kernels.
inline Planned Plan(const std::string& header, const std::string& formula) {
  Planned p{Compile(header + "formula f = " + formula + "\n"), {}};
  EXPECT_TRUE(p.spec.ok) << p.spec.Render();
  if (p.spec.ok) p.plan = LowerFormula(p.spec.model, p.spec.model.outputs[0]);
  return p;
}

}  // namespace tltl::testing
