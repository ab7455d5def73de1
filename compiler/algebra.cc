// The algebras of the recurrence emitter (recurrence.h): how the exact, batch and generic
// kernels spell values, constants, min/max, buffers and lane state.
#include <cctype>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "recurrence.h"

namespace tltl {

namespace {

// `k` as a factor: parenthesized unless it is one identifier or number.
std::string Factor(const std::string& k) {
  for (char c : k) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return "(" + k + ")";
  }
  return k;
}

// `work + terms`, leaving out zero terms: `work`, `work + 2 * n`, `work + 6`.
std::string WorkPlus(const std::vector<std::string>& terms) {
  std::string out = "work";
  for (const std::string& t : terms) {
    if (!t.empty()) out += " + " + t;
  }
  return out;
}

std::string Times(std::size_t k, const std::string& what) {
  if (k == 0) return "";
  return k == 1 ? what : fmt::format("{} * {}", k, what);
}

constexpr const char* kTri = "(n * (n + 1) / 2)";

}  // namespace

std::string Extent::Cpp(std::int64_t factor) const {
  if (terms.empty()) return std::to_string(factor * constant);
  const std::string sum = constant == 0 ? terms : fmt::format("{} + {}", terms, constant);
  return factor == 1 ? sum : fmt::format("{} * ({})", factor, sum);
}

void Extent::Add(const Extent& other) {
  constant += other.constant;
  if (!other.terms.empty()) terms += (terms.empty() ? "" : " + ") + other.terms;
}

// ---- ExactAlgebra -------------------------------------------------------------------------

std::string ExactAlgebra::Const(const std::string& c) const {
  return c[0] == '-' ? "(" + c + ")" : c;
}

std::string ExactAlgebra::Min(const std::string& a, const std::string& b, bool fast) const {
  return fmt::format("detail::min{}({}, {})", fast ? "_fast" : "", a, b);
}

std::string ExactAlgebra::Max(const std::string& a, const std::string& b, bool fast) const {
  return fmt::format("detail::max{}({}, {})", fast ? "_fast" : "", a, b);
}

std::string ExactAlgebra::Get(const std::string& buf, const std::string& k) const {
  return fmt::format("{}[{}]", buf, k);
}

std::string ExactAlgebra::Set(const std::string& buf, const std::string& k,
                              const std::string& v) const {
  return fmt::format("{}[{}] = {};", buf, k, v);
}

void ExactAlgebra::DeclareState(CodeWriter& code, const std::string& var,
                                const std::string& init) const {
  code.Linef("double {} = {};", var, init);
}

void ExactAlgebra::DeclareBuffer(CodeWriter& code, const std::string& var, const Extent& size,
                                 const Extent& offset, bool stack, const std::string& init) const {
  if (stack) {
    code.Linef("double {}[{}];", var, size.Cpp());
  } else {
    code.Linef("double* const {} = {};", var, WorkPlus({offset.IsZero() ? "" : offset.Cpp()}));
  }
  code.Linef("for (std::size_t k = 0; k < {}; ++k) {}[k] = {};", size.Cpp(), var, init);
}

void ExactAlgebra::BindArray(CodeWriter& code, const std::string& var, std::size_t index) const {
  code.Linef("double* const {} = {};", var, WorkPlus({Times(index, "n")}));
}

void ExactAlgebra::BindMatrix(CodeWriter& code, const std::string& var, std::size_t index,
                              std::size_t arrays) const {
  code.Linef("double* const {} = {};", var, WorkPlus({Times(arrays, "n"), Times(index, kTri)}));
}

void ExactAlgebra::BindRow(CodeWriter& code, const std::string& row, const std::string& matrix,
                           const std::string& offset) const {
  code.Linef("double* const {} = {} + {};", row, matrix, offset);
}

// ---- LaneAlgebra --------------------------------------------------------------------------

std::string LaneAlgebra::Get(const std::string& buf, const std::string& k) const {
  return fmt::format("{}[{} * {} + l]", buf, Factor(k), kLanes);
}

std::string LaneAlgebra::Set(const std::string& buf, const std::string& k,
                             const std::string& v) const {
  return fmt::format("{} = {};", Get(buf, k), v);
}

void LaneAlgebra::DeclareState(CodeWriter& code, const std::string& var,
                               const std::string& init) const {
  code.Linef("double {}[{}];", var, kLanes);
  code.Linef("for (std::size_t k = 0; k < {}; ++k) {}[k] = {};", kLanes, var, init);
}

void LaneAlgebra::DeclareBuffer(CodeWriter& code, const std::string& var, const Extent& size,
                                const Extent&, bool, const std::string& init) const {
  // Batch kernels keep their buffers on the stack: only formulas whose buffers fit it have
  // one (the others loop over the single kernel), so the sizes are constants.
  const std::string total = size.Cpp(kLanes);
  code.Linef("double {}[{}];", var, total);
  code.Linef("for (std::size_t k = 0; k < {}; ++k) {}[k] = {};", total, var, init);
}

// ---- GenericAlgebra -----------------------------------------------------------------------

std::string GenericAlgebra::Min(const std::string& a, const std::string& b, bool fast) const {
  return fmt::format("cx.min{}({}, {})", fast ? "_fast" : "", a, b);
}

std::string GenericAlgebra::Max(const std::string& a, const std::string& b, bool fast) const {
  return fmt::format("cx.max{}({}, {})", fast ? "_fast" : "", a, b);
}

std::string GenericAlgebra::Get(const std::string& buf, const std::string& k) const {
  return fmt::format("{}.get({})", buf, k);
}

std::string GenericAlgebra::Set(const std::string& buf, const std::string& k,
                                const std::string& v) const {
  return fmt::format("{}.set({}, {});", buf, k, v);
}

void GenericAlgebra::DeclareState(CodeWriter& code, const std::string& var,
                                  const std::string& init) const {
  code.Linef("gv {} = {};", var, init);
}

void GenericAlgebra::DeclareBuffer(CodeWriter& code, const std::string& var, const Extent& size,
                                   const Extent& offset, bool stack,
                                   const std::string& init) const {
  // Values and codes: 2 * size doubles.
  if (stack) {
    code.Linef("double {}_[{}];", var, size.Cpp(2));
    code.Linef("const gbuf {0}{{{0}_, {0}_ + {1}}};", var, size.Cpp());
  } else {
    const std::string v = WorkPlus({offset.IsZero() ? "" : offset.Cpp(2)});
    code.Linef("const gbuf {}{{{}, {} + {}}};", var, v, v, size.Cpp());
  }
  code.Linef("for (std::size_t k = 0; k < {}; ++k) {}.set(k, {});", size.Cpp(), var, init);
}

void GenericAlgebra::BindArray(CodeWriter& code, const std::string& var, std::size_t index) const {
  code.Linef("const gbuf {}{{{}, {}}};", var, WorkPlus({Times(2 * index, "n")}),
             WorkPlus({Times(2 * index + 1, "n")}));
}

void GenericAlgebra::BindMatrix(CodeWriter& code, const std::string& var, std::size_t index,
                                std::size_t arrays) const {
  code.Linef("const gbuf {}{{{}, {}}};", var,
             WorkPlus({Times(2 * arrays, "n"), Times(2 * index, "tri")}),
             WorkPlus({Times(2 * arrays, "n"), Times(2 * index + 1, "tri")}));
}

void GenericAlgebra::BindRow(CodeWriter& code, const std::string& row, const std::string& matrix,
                             const std::string& offset) const {
  code.Linef("const gbuf {0}{{{1}.v + {2}, {1}.c + {2}}};", row, matrix, offset);
}

}  // namespace tltl
