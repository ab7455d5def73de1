// The generated header as a reader sees it (issue 11): lines within 100 columns, no
// artefacts, the kernels before the helpers, a key above each kernel, helpers only when used,
// `--kernels exact|grad|all`; the names table's role prefixes; the escaping of every text
// copied into the header.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "codegen.h"
#include "names.h"
#include "test_util.h"

namespace tltl {
namespace {

using testing::Compile;

std::string Emit(const std::string& spec, KernelSet set = KernelSet::kAll) {
  testing::Compiled c = Compile(spec);
  EXPECT_TRUE(c.ok) << c.Render();
  EmitOptions options;
  options.source_name = "test.tltl";
  options.source_text = spec;
  options.kernels = set;
  return EmitHeader(c.model, options);
}

std::vector<std::string> GoldenSpecs() {
  std::vector<std::string> specs;
  for (const char* dir : {"examples", "tests/golden"}) {
    const std::filesystem::path root = std::filesystem::path(TLTL_SOURCE_DIR) / dir;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (entry.path().extension() == ".tltl") specs.push_back(entry.path().string());
    }
  }
  return specs;
}

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(HeaderLayout, GoldenHeadersKeepTo100ColumnsAndHaveNoArtefacts) {
  const std::vector<std::string> specs = GoldenSpecs();
  ASSERT_GE(specs.size(), 8u);
  for (const std::string& path : specs) {
    const std::string header = Emit(Read(path));
    std::istringstream lines(header);
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
      ++number;
      EXPECT_LE(line.size(), 100u) << path << ":" << number << ": " << line;
    }
    EXPECT_FALSE(std::regex_search(header, std::regex(R"((^|[^0-9])0 \* n)"))) << path;
    EXPECT_EQ(header.find("static_cast<void>"), std::string::npos) << path;
    EXPECT_EQ(header.find(" - 0.0;"), std::string::npos) << path;
  }
}

TEST(HeaderLayout, KernelsComeFirstUnderTheirKeyAndHelpersAfterThem) {
  const std::string header = Emit(
      "spec t\nstate ee[2]\nconst goal = [0.6, 0.6]\n"
      "formula reach = F G (dist(ee, goal) < 0.2)\n");
  const std::size_t key = header.find("// Key (variables of the kernels");
  const std::size_t kernel = header.find("inline double reach(");
  const std::size_t helpers = header.find("// ---- helpers");
  ASSERT_NE(key, std::string::npos);
  ASSERT_NE(kernel, std::string::npos);
  ASSERT_NE(helpers, std::string::npos);
  EXPECT_LT(key, kernel);
  EXPECT_LT(kernel, helpers);
  EXPECT_NE(header.find("//   p0       dist(ee, goal) < 0.2"), std::string::npos) << header;
  EXPECT_NE(header.find("//   s[0]     ee[0]"), std::string::npos) << header;
  EXPECT_NE(header.find("//   g1       G p0"), std::string::npos) << header;
  EXPECT_NE(header.find("//   g2       F g1"), std::string::npos) << header;
}

TEST(HeaderLayout, HelpersOnlyWhenUsed) {
  const std::string plain = Emit("spec t\nstate x\nformula f = F (x > 0)\n");
  EXPECT_EQ(plain.find("lane_sqrt"), std::string::npos);
  EXPECT_EQ(plain.find("#include <cstring>"), std::string::npos);
  const std::string roots = Emit("spec t\nstate x\nformula f = F (sqrt(x) > 0)\n");
  EXPECT_NE(roots.find("inline double lane_sqrt(double x) noexcept {"), std::string::npos);
}

TEST(HeaderLayout, KernelSetsShortenTheHeader) {
  const std::string spec = "spec t\nstate x\nformula f = F G (x > 0)\n";
  const std::string all = Emit(spec, KernelSet::kAll);
  const std::string grad = Emit(spec, KernelSet::kGrad);
  const std::string exact = Emit(spec, KernelSet::kExact);
  EXPECT_NE(all.find("f_smooth_grad("), std::string::npos);
  EXPECT_NE(grad.find("inline double f_grad("), std::string::npos);
  EXPECT_EQ(grad.find("f_smooth"), std::string::npos);
  EXPECT_NE(exact.find("inline void f_batch("), std::string::npos);
  EXPECT_EQ(exact.find("_grad"), std::string::npos);
  EXPECT_EQ(exact.find("struct gv"), std::string::npos);
  EXPECT_LT(exact.size() * 2, all.size());
}

TEST(Names, RolePrefixesAreDistinctAndDigitFree) {
  std::set<std::string> seen;
  std::set<std::string_view> shared = {"c"};  // kShiftRight and kColumn: never in one kernel
  for (int r = static_cast<int>(Role::kArith); r <= static_cast<int>(Role::kBlockArith); ++r) {
    const std::string prefix(RolePrefix(static_cast<Role>(r)));
    EXPECT_NE(prefix, "unknown_role");
    EXPECT_EQ(prefix.find_first_of("0123456789"), std::string::npos) << prefix;
    if (!shared.count(prefix)) {
      EXPECT_TRUE(seen.insert(prefix).second) << prefix;
    }
  }
  EXPECT_EQ(LocalName(Role::kWindow, 7), "w7");
  EXPECT_EQ(LocalName(Role::kLaneArith, 7), "lane_a7");
}

TEST(Names, TheCheckAcceptsNamesNextToTheGeneratedOnes) {
  testing::Compiled c = Compile(
      "spec t\nstate x\nformula f = F (x > 0)\nformula f_gradient = G (x < 1)\n"
      "formula grad = x > 0\nformula batch = x < 0\n");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_TRUE(CheckNames(c.model, "t", *c.diags)) << c.Render();
  EXPECT_TRUE(CheckNames(c.model, "outer::inner", *c.diags)) << c.Render();
}

TEST(Names, TheCheckRejectsCollisions) {
  testing::Compiled c = Compile("spec t\nstate x\nformula f = F (x > 0)\nformula f_grad = x < 1\n");
  ASSERT_TRUE(c.ok) << c.Render();
  EXPECT_FALSE(CheckNames(c.model, "t", *c.diags));
  EXPECT_NE(c.Render().find("is also the gradient kernel of formula `f`"), std::string::npos)
      << c.Render();
  testing::Compiled d = Compile("spec t\nstate x\nformula f = F (x > 0)\n");
  EXPECT_TRUE(CheckNames(d.model, "f", *d.diags)) << d.Render();  // f::f is fine
  EXPECT_FALSE(CheckNames(d.model, "NULL", *d.diags));
  EXPECT_FALSE(CheckNames(d.model, "a::std", *d.diags));
}

TEST(Escaping, CommentTextCannotLeaveItsComment) {
  EXPECT_EQ(CppCommentText("a\rb"), "a\\x0db");
  EXPECT_EQ(CppCommentText("a\nint x;"), "a\\x0aint x;");
  EXPECT_EQ(CppCommentText("# why?"
                           "?/"),
            "# why? ?/");  // split: no trigraph here
  EXPECT_EQ(CppCommentText("ends in \\"), "ends in \\ (backslash)");
  EXPECT_EQ(CppCommentText("bell\a esc\x1b"), "bell\\x07 esc\\x1b");
}

TEST(Escaping, StringBodiesHaveNoTrigraphs) {
  EXPECT_EQ(CppStringBody("a?"
                          "?=b"),
            "a?\\?=b");
  EXPECT_EQ(CppStringBody("q\"\\\n"), "q\\\"\\\\\\n");
}

TEST(Escaping, ACarriageReturnInACommentStaysInTheBanner) {
  const std::string header =
      Emit("spec t\nstate x\n# note\r int injected = 1;\nformula f = F (x > 0)\n");
  EXPECT_EQ(header.find("\r"), std::string::npos);
  EXPECT_NE(header.find("//   # note\\x0d int injected = 1;"), std::string::npos) << header;
}

}  // namespace
}  // namespace tltl
