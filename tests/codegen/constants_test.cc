// The spec constants of generated headers (`NS::constants::NAME`, issue 15): every `const` of
// the spec is emitted, bit for bit the value the compiler's model folded, as a double or an
// array of the vector's length. Headers built by tltl_add_specs; the model compiled here from
// the same spec files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

#include "constants.hpp"
#include "diagnostics.h"
#include "frontend.h"
#include "model.h"
#include "task1.hpp"
#include "task2.hpp"
#include "toast.hpp"

namespace {

// One emitted constant: its name and values.
struct Emitted {
  std::string name;
  bool is_vector;
  std::vector<double> values;
};

template <typename T>
Emitted Make(const char* name, const T& value) {
  if constexpr (std::is_array_v<T>) {
    return {name, true, std::vector<double>(std::begin(value), std::end(value))};
  } else {
    static_assert(std::is_same_v<T, double>);
    return {name, false, {value}};
  }
}
#define TLTL_EMITTED(ns, name) Make(#name, ns::constants::name)

// The constants of `spec` (a path under the source tree), as the compiler's model has them.
std::vector<tltl::ConstantDef> ModelConstants(const std::string& spec) {
  std::string text, error;
  const std::string path = std::string(TLTL_SOURCE_DIR) + "/" + spec;
  EXPECT_TRUE(tltl::ReadFile(path, text, error)) << error;
  tltl::SourceFile file(path, text);
  tltl::Diagnostics diags(file);
  tltl::Model model;
  EXPECT_TRUE(tltl::CompileSpec(file, diags, model)) << diags.Render();
  return model.constants;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every model constant is emitted (the list holds them all, in declaration order) with the
// same bits (-0.0 included).
void ExpectEqual(const std::string& spec, const std::vector<Emitted>& emitted) {
  const std::vector<tltl::ConstantDef> constants = ModelConstants(spec);
  ASSERT_EQ(constants.size(), emitted.size()) << spec;
  for (std::size_t k = 0; k < constants.size(); ++k) {
    const tltl::ConstantDef& c = constants[k];
    SCOPED_TRACE(spec + ": " + c.name);
    EXPECT_EQ(c.name, emitted[k].name);
    EXPECT_EQ(c.is_vector, emitted[k].is_vector);
    ASSERT_EQ(c.values.size(), emitted[k].values.size());
    for (std::size_t i = 0; i < c.values.size(); ++i) {
      EXPECT_TRUE(SameBits(c.values[i], emitted[k].values[i]))
          << "component " << i << ": model " << c.values[i] << ", header " << emitted[k].values[i];
    }
  }
}

TEST(SpecConstants, Task1) {
  ExpectEqual("examples/arm2d/task1.tltl",
              {TLTL_EMITTED(task1, goal), TLTL_EMITTED(task1, goal_r), TLTL_EMITTED(task1, o1),
               TLTL_EMITTED(task1, r1), TLTL_EMITTED(task1, o2), TLTL_EMITTED(task1, r2)});
}

TEST(SpecConstants, Task2) {
  ExpectEqual("examples/arm2d/task2.tltl",
              {TLTL_EMITTED(task2, g_r), TLTL_EMITTED(task2, g_g), TLTL_EMITTED(task2, g_b),
               TLTL_EMITTED(task2, goal_radius), TLTL_EMITTED(task2, o1), TLTL_EMITTED(task2, o2),
               TLTL_EMITTED(task2, o3), TLTL_EMITTED(task2, obstacle_radius)});
}

TEST(SpecConstants, Toast) {
  ExpectEqual("examples/toast/toast.tltl",
              {TLTL_EMITTED(toast, table_top), TLTL_EMITTED(toast, toaster_lo),
               TLTL_EMITTED(toast, toaster_hi), TLTL_EMITTED(toast, slot_lo),
               TLTL_EMITTED(toast, slot_hi), TLTL_EMITTED(toast, tilt)});
}

// Values that need 17 digits, a subnormal, the largest double, -0.0, folded expressions.
TEST(SpecConstants, ExactValues) {
  ExpectEqual("tests/golden/constants.tltl",
              {TLTL_EMITTED(constant_values, third), TLTL_EMITTED(constant_values, sum),
               TLTL_EMITTED(constant_values, tiny), TLTL_EMITTED(constant_values, huge),
               TLTL_EMITTED(constant_values, signs), TLTL_EMITTED(constant_values, ramp),
               TLTL_EMITTED(constant_values, derived), TLTL_EMITTED(constant_values, centre)});
  EXPECT_EQ(constant_values::constants::third, 1.0 / 3.0);
  EXPECT_EQ(constant_values::constants::sum, 0.1 + 0.2);
  EXPECT_TRUE(std::signbit(constant_values::constants::signs[0]));
  static_assert(std::size(constant_values::constants::ramp) == 14);
  static_assert(task1::constants::goal[0] == 0.6, "usable in constant expressions");
}

}  // namespace
