// Writes the specs of the differential test: seeded random formulas over every operator and
// bound (temporal operators inside U/T left operands, X and WX chains, nested bounded
// operators, `<->` and `xor`, past-time formulas under future operators), and
// an exhaustive set of every formula up to depth 2 over two atoms. For each spec it also
// writes a registry source that lists the generated kernels for the test to call.
//
//   tltl_random_specs OUT_DIR FILES FORMULAS_PER_FILE SEED
//
// writes OUT_DIR/random_K.tltl and OUT_DIR/registry_K.cc for K < FILES, and
// OUT_DIR/exhaustive.tltl with OUT_DIR/registry_exhaustive.cc, and OUT_DIR/functions.tltl (random
// formulas over atoms that use every function) with OUT_DIR/registry_functions.cc, and
// OUT_DIR/edges.tltl with OUT_DIR/registry_edges.cc: the back end's edge cases (formulas that
// read no state, square-root atoms under wide windows and under a top layer of && and ||
// (square roots after the sweep), names next to the generated suffixes, huge time bounds and
// sums over wide vectors).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

// The states of every spec: x, y unbounded or bounded (so some atoms are normalized), and in
// two flavors a Boolean field g (its atoms are +-rho_max, infinite in one of them).
struct Flavor {
  const char* header;
  std::vector<std::string> atoms;
};

Flavor MakeFlavor(int k) {
  Flavor f;
  switch (k % 4) {
    case 0:  // unnormalized, rho_max infinite
      f.header = "state x, y\noption normalize = off\n";
      f.atoms = {"x < 0",       "x > 0.5",   "y <= 0",       "y >= -0.5",
                 "x + y < 0.5", "x - y > 0", "abs(x) < 0.5", "dist([x, y], [0.5, 0]) < 1"};
      break;
    case 1:  // finite rho_max that atoms can exceed: exercises the empty-window constants
      f.header = "state x, y, g : bool\noption normalize = off\noption rho_max = 0.75\n";
      f.atoms = {"x < 0",           "x > 0.5",   "y <= 0", "y >= -0.5",
                 "2 * x + y < 0.5", "x - y > 0", "g",      "!g"};
      break;
    case 3:  // a Boolean field with rho_max infinite: its atoms are +-inf
      f.header = "state x, g : bool, y\noption normalize = off\n";
      f.atoms = {"x < 0", "g", "!g", "y >= -0.5", "x - y > 0", "g && y < 0.5"};
      break;
    default:  // normalized bounded fields and an explicit scale
      f.header = "state x in [-1, 1], y in [-1, 1]\noption rho_max = 2\n";
      f.atoms = {"x < 0", "x > 0.5", "y <= 0", "y >= -0.5", "x * y < 0.25", "x < y scale 4"};
      break;
  }
  return f;
}

class FormulaGen {
 public:
  FormulaGen(std::uint64_t seed, const Flavor& flavor, int wide = 0)
      : rng_(seed), flavor_(flavor), wide_(wide) {}

  std::string Formula(int depth) {
    if (depth <= 0) return Leaf();
    int pick = Uniform(0, 18);
    auto sub = [&] { return Formula(depth - 1 - Uniform(0, 1)); };
    switch (pick) {
      case 0:
        return Leaf();
      case 1:
        return "(!" + sub() + ")";
      case 2:
        return "(" + sub() + " && " + sub() + ")";
      case 3:
        return "(" + sub() + " || " + sub() + ")";
      case 4:
        return "(" + sub() + " -> " + sub() + ")";
      case 5:
        return "(X " + sub() + ")";
      case 6:
        return "(F " + sub() + ")";
      case 7:
        return "(G " + sub() + ")";
      case 8:
        return "(F" + Bounds() + " " + sub() + ")";
      case 9:
        return "(G" + Bounds() + " " + sub() + ")";
      case 10:
      case 11:
        return "(" + sub() + " U " + sub() + ")";
      case 12:
        return "(" + sub() + " U" + Bounds() + " " + sub() + ")";
      case 13:
      case 14:
        return "(" + sub() + " T " + sub() + ")";
      case 15:
        return "(WX " + sub() + ")";
      case 16:
        return "(" + sub() + " <-> " + sub() + ")";
      case 17:
        return "(" + sub() + " xor " + sub() + ")";
      default:
        return Uniform(0, 1) ? "(X (X " + sub() + "))" : "(WX (X " + sub() + "))";
    }
  }

  // A top layer of && and || (and ! and ->, which stop it) over unbounded F/G of atoms, of
  // their && and ||, and of conjunctions under G (disjunctions under F), next to any formula
  // over the same atoms: where the value kernel sweeps square-root atoms on their arguments
  // and takes the roots after the loop (argument_sweep.h), and where it must not (an atom or
  // a node shared with the rest of the formula, a bounded window, a ! above).
  std::string TopLayer(int depth) {
    if (depth <= 0) return Hoistable(2);
    auto sub = [&] { return TopLayer(depth - 1); };
    switch (Uniform(0, 8)) {
      case 0:
      case 1:
        return "(" + sub() + " && " + sub() + ")";
      case 2:
        return "(" + sub() + " || " + sub() + ")";
      case 3:
        return "(" + sub() + " && " + Formula(depth) + ")";
      case 4:
        return Uniform(0, 1) ? "(!" + sub() + ")" : "(" + sub() + " -> " + sub() + ")";
      default:
        return Hoistable(depth);
    }
  }

  std::string Hoistable(int depth) {
    if (depth <= 0) return Leaf();
    auto sub = [&] { return Hoistable(depth - 1 - Uniform(0, 1)); };
    switch (Uniform(0, 9)) {
      case 0:
      case 1:
        return "(G " + sub() + ")";
      case 2:
        return "(F " + sub() + ")";
      case 3:
        return "(G (" + Leaf() + " && " + Leaf() + " && " + sub() + "))";
      case 4:
        return "(F (" + sub() + " || " + Leaf() + "))";
      case 5:
        return "(F (G " + Leaf() + "))";
      case 6: {
        const std::string l = Leaf();
        switch (Uniform(0, 3)) {  // one atom's && or ||: flattened (0, 1), or a leaf (2, 3)
          case 0:
            return "(G (" + l + " && (F " + l + ")))";
          case 1:
            return "(F (" + l + " || (G " + l + ")))";
          case 2:
            return "(F (" + l + " && (F " + l + ")))";
          default:
            return "(G (" + l + " || (G " + l + ")))";
        }
      }
      case 7:
        return "(" + sub() + (Uniform(0, 1) ? " && " : " || ") + sub() + ")";
      case 8:
        return "(G" + Bounds() + " " + sub() + ")";
      default:
        return Leaf();
    }
  }

  // A past-time formula: Y, Z, O, H (bounded or not), rise, fall and S, whose left operand is
  // past-safe (a state formula, Y or O/H[l,1] of a formula without past operators, or a
  // future operator over those), so that the kernels' time loops evaluate it
  // (docs/codegen.md, "Past-time operators"); at its leaves, with `future`, sometimes a future
  // operator (past over future: a backward pass before the forward one; not in a U/T left operand,
  // which would leave the linear class).
  std::string Past(int depth, bool future = true) {
    if (depth <= 0) return future && Uniform(0, 3) == 0 ? FutureLeaf() : Leaf();
    auto sub = [&] { return Past(depth - 1 - Uniform(0, 1), future); };
    switch (Uniform(0, 12)) {
      case 0:
        return "(Y " + sub() + ")";
      case 1:
        return "(Z " + sub() + ")";
      case 2:
        return "(O " + sub() + ")";
      case 3:
        return "(H " + sub() + ")";
      case 4:
        return "(O" + Bounds() + " " + sub() + ")";
      case 5:
        return "(H" + Bounds() + " " + sub() + ")";
      case 6:
        return "(rise " + sub() + ")";
      case 7:
        return "(fall " + sub() + ")";
      case 8:
      case 9:
        return "(" + PastSafe(future) + " S " + sub() + ")";
      case 10:
        return "(" + PastSafe(future) + " S" + Bounds() + " " + sub() + ")";
      case 11:
        return "(" + sub() + (Uniform(0, 1) ? " && " : " || ") + sub() + ")";
      default:
        return "(!" + sub() + ")";
    }
  }

  // A formula of the linear class with past-time formulas in it: future operators over
  // past ones (never the other way round), U/T left operands state or past formulas.
  std::string Mixed(int depth) {
    if (depth <= 0) return Uniform(0, 1) ? Leaf() : Past(Uniform(1, 2));
    auto sub = [&] { return Mixed(depth - 1 - Uniform(0, 1)); };
    switch (Uniform(0, 11)) {
      case 0:
      case 1:
        return Past(depth);
      case 2:
        return "(X " + sub() + ")";
      case 3:
        return "(F " + sub() + ")";
      case 4:
        return "(G " + sub() + ")";
      case 5:
        return "(F" + Bounds() + " " + sub() + ")";
      case 6:
        return "(G" + Bounds() + " " + sub() + ")";
      case 7:
        return "(" + Past(depth - 1, false) + " U " + sub() + ")";
      case 8:
        return "(" + Past(depth - 1, false) + " T " + sub() + ")";
      case 9:
        return "(" + Past(depth - 1, false) + " U" + Bounds() + " " + sub() + ")";
      case 10:
        return "(" + sub() + " && " + sub() + ")";
      default:
        return "(" + sub() + " -> " + sub() + ")";
    }
  }

  // An S whose left operand reads before its window's start (a past operator over a past
  // formula in it), which the kernels evaluate as its time mirror (no U/T left operand that
  // reads ahead in it or around it).
  std::string SinceLeft(int depth) {
    const std::string left = Uniform(0, 1) ? "(O " + Past(depth - 1, false) + ")"
                                           : "(H" + Bounds() + " " + Past(depth - 1, false) + ")";
    const std::string since = Uniform(0, 2) == 0 ? " S" + Bounds() + " " : " S ";
    return "(" + (Uniform(0, 2) == 0 ? "(" + left + " && " + Leaf() + ")" : left) + since +
           Past(depth - 1, false) + ")";
  }

  // `inner` under a future operator, as a condition's consequence or as a U's or T's right
  // operand.
  std::string UnderFuture(const std::string& inner) {
    switch (Uniform(0, 4)) {
      case 0:
        return "(G (" + Leaf() + " -> " + inner + "))";
      case 1:
        return "(F " + inner + ")";
      case 2:
        return "(" + Past(1, false) + " U" + (Uniform(0, 1) ? Bounds() : "") + " " + inner + ")";
      case 3:
        return "(" + Leaf() + " T " + inner + ")";
      default:
        return inner;
    }
  }

  // An S whose left operand reads back (SinceLeft) beside, around or in a U/T left operand that
  // reads ahead (TemporalLeft): neither the formula nor its time mirror has a column
  // evaluation, and the S runs in a pre-pass (docs/codegen.md, "Pre-evaluated sub-formulas");
  // sometimes over a future operator, where the main evaluation reads it on whole windows, and
  // sometimes the U in the S (the mirror's evaluation with the U in a pre-pass).
  std::string SinceAndUntil(int depth) {
    const std::string since = SinceLeft(depth);
    const char* ahead[] = {"F", "G", "X", "F[0,2]"};
    switch (Uniform(0, 7)) {
      case 0:
        return "(" + since + " && " + TemporalLeft(depth) + ")";
      case 6:  // a future value in the S, in a U left operand: once per window end
        return "((((O " + FutureLeaf() + ") S " + Leaf() + ") && (F " + Leaf() + ")) U " + Leaf() +
               ")";
      case 7:  // pre-passes in a pre-pass
        return "((" + SinceAndUntil(depth - 1) + " && (O " + Leaf() + ")) S " + Leaf() + ")";
      case 5:  // a U that reads ahead in an S left operand that reads back: in mirrored time
        return "(((O " + Leaf() + ") && ((" + ahead[Uniform(0, 3)] + " " + Leaf() + ") U " +
               Leaf() + ")) S " + Leaf() + ")";
      case 1:
        return "(" + UnderFuture(since) + " || " + TemporalLeft(depth) + ")";
      case 2:
        return "((F " + since + ") U " + Leaf() + ")";  // in a U left operand
      case 3:
        return "(" + TemporalLeft(depth) + " T " + since + ")";
      default:
        return "(((O " + FutureLeaf() + ") S " + Leaf() + ") -> " + TemporalLeft(depth) + ")";
    }
  }

  // A formula with a temporal operator in the left operand of U or T (the column
  // evaluation); its operands are sometimes past formulas (over future ones too).
  std::string TemporalLeft(int depth) {
    const char* ops[] = {"F", "G", "X", "F[0,2]", "G[1,2]", "WX"};
    auto operand = [&] { return Uniform(0, 3) == 0 ? Past(depth - 1) : Formula(depth - 1); };
    std::string left = std::string("(") + ops[Uniform(0, 5)] + " " + operand() + ")";
    std::string op = Uniform(0, 2) == 0 ? " T " : Uniform(0, 1) ? " U " : " U" + Bounds() + " ";
    return "(" + left + op + operand() + ")";
  }

  int Uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

 private:
  std::string Leaf() {
    int k = Uniform(0, static_cast<int>(flavor_.atoms.size()) + 1);
    if (k == static_cast<int>(flavor_.atoms.size())) return "true";
    if (k == static_cast<int>(flavor_.atoms.size()) + 1) return "false";
    return "(" + flavor_.atoms[static_cast<std::size_t>(k)] + ")";
  }

  // A future operator over atoms (or over a past operator over atoms).
  std::string FutureLeaf() {
    switch (Uniform(0, 9)) {
      case 0:
        return "(F " + Leaf() + ")";
      case 1:
        return "(G " + Leaf() + ")";
      case 2:
        return "(F" + Bounds() + " " + Leaf() + ")";
      case 3:
        return "(G" + Bounds() + " " + Leaf() + ")";
      case 4:
        return "(X " + Leaf() + ")";
      case 5:
        return "(WX " + Leaf() + ")";
      case 6:
        return "(" + Leaf() + " U " + Leaf() + ")";
      case 7:
        return "(" + Leaf() + " T " + Leaf() + ")";
      case 8:
        return "(" + Leaf() + " U" + Bounds() + " " + Leaf() + ")";
      default:
        return "(F (O " + Leaf() + "))";
    }
  }

  // A left operand of S that the forward pass evaluates (with `future`, sometimes a future
  // operator over one, or one of a future operator).
  std::string PastSafe(bool future) {
    switch (Uniform(0, future ? 5 : 3)) {
      case 0:
        return "(Y " + Leaf() + ")";
      case 1:
        return "(O[" + std::to_string(Uniform(0, 1)) + ",1] " + Leaf() + ")";
      case 2:
        return "(" + Leaf() + " && " + Leaf() + ")";
      case 3:
        return Leaf();
      case 4:
        return "(F" + Bounds() + " (Y " + Leaf() + "))";
      default:
        return Uniform(0, 1) ? "(Y (F " + Leaf() + "))"
                             : "(H[1,1] (G" + Bounds() + " " + Leaf() + "))";
    }
  }

  std::string Bounds() {
    int lo = Uniform(0, 3);
    // Mostly short windows (a scan), sometimes one of 5 to 12 values (van Herk, lower.h), and
    // with `wide` up to that many values.
    int hi = lo + (Uniform(0, 4) == 0 ? Uniform(4, 11) : Uniform(0, 3));
    if (wide_ > 0 && Uniform(0, 2) == 0) hi = lo + Uniform(12, wide_);
    return "[" + std::to_string(lo) + "," + std::to_string(hi) + "]";
  }

  std::mt19937_64 rng_;
  const Flavor& flavor_;
  int wide_ = 0;
};

void WriteRegistry(const std::string& dir, const std::string& stem,
                   const std::vector<std::string>& names) {
  std::ofstream out(dir + "/registry_" + stem + ".cc");
  out << "// Generated by tltl_random_specs: the kernels of " << stem << ".tltl.\n";
  out << "#include \"" << stem << ".hpp\"\n#include \"differential_registry.h\"\n\n";
  out << "namespace {\nconst tltl::test::KernelEntry kEntries[] = {\n";
  for (const std::string& n : names) {
    out << "    {\"" << stem << ".tltl\", \"" << n << "\",\n"
        << "     [](const double* s, std::size_t n) { return " << stem << "::" << n
        << "(s, n); },\n"
        << "     [](const double* s, std::size_t n, std::size_t c, double* o) { " << stem
        << "::" << n << "_batch(s, n, c, o); },\n"
        << "     &" << stem << "::" << n << "_grad, &" << stem << "::" << n << "_smooth, &" << stem
        << "::" << n << "_smooth_grad,\n"
        << "     [](std::size_t n) { return " << stem << "::" << n << "_grad_work_size(n); },\n";
    const std::string f = stem + "::" + n;
    out << "     [](const double* s, std::size_t n, double* o) { " << f << "_signal(s, n, o); },\n"
        << "     [](const double* s, std::size_t n, double* o) { " << f << "_prefix(s, n, o); },\n"
        << "     &" << f << "_signal_batch, &" << f << "_prefix_batch,\n"
        << "     [](const double* s, std::size_t n, double* o, double* again) {\n"
        << "       " << f << "_monitor m;\n"
        << "       for (std::size_t t = 0; t < n; ++t) o[t] = m.push(s + t * " << stem
        << "::state_dim);\n"
        << "       m.reset();\n"
        << "       *again = n > 0 ? m.push(s) : 0.0;\n"
        << "     },\n"
        << "     " << f << "_monitor::constant_memory,\n"
        << "     [](const double* s, std::size_t n) {\n"
        << "       const auto x = " << f << "_explain(s, n);\n"
        << "       return tltl::test::ExplainResult{x.value, x.found, x.step, x.atom, x.negated};\n"
        << "     }},\n";
  }
  out << "};\nconst tltl::test::Registrar kRegistrar(kEntries, sizeof kEntries / sizeof "
         "kEntries[0]);\n}  // namespace\n";
}

// Every formula up to depth 2 over the atoms a and b.
std::vector<std::string> Exhaustive() {
  std::vector<std::string> d1 = {"a", "b", "true"};
  // (Z and fall are Y and rise with negations, and S[l,h] is in the random formulas.)
  std::vector<std::string> unary = {"!",  "X ", "WX ", "F ",      "G ",      "F[1,2] ", "G[0,1] ",
                                    "Y ", "O ", "H ",  "O[1,2] ", "H[0,1] ", "rise "};
  std::vector<std::string> binary = {" && ", " || ", " -> ",     " <-> ", " xor ",
                                     " U ",  " T ",  " U[1,3] ", " S "};
  std::vector<std::string> d2 = d1;
  for (const auto& u : unary) {
    for (const auto& p : d1) d2.push_back("(" + u + p + ")");
  }
  for (const auto& b : binary) {
    for (const auto& p : d1) {
      for (const auto& q : d1) d2.push_back("(" + p + b + q + ")");
    }
  }
  std::vector<std::string> out = d2;
  // Depth 3 for the operators whose interplay the kernels special-case: U and T with every
  // depth-2 left operand over a single right operand, X and O over every depth-2 formula, and
  // S with every depth-2 left operand.
  for (const auto& p : d2) {
    out.push_back("(" + p + " U b)");
    out.push_back("(" + p + " T b)");
    out.push_back("(X " + p + ")");
    out.push_back("(O " + p + ")");    // past over future: a backward pass before a forward one
    out.push_back("(" + p + " S b)");  // a past-reading left operand: the time mirror
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s OUT_DIR FILES FORMULAS_PER_FILE SEED\n", argv[0]);
    return 2;
  }
  std::string dir = argv[1];
  int files = std::atoi(argv[2]);
  int per_file = std::atoi(argv[3]);
  std::uint64_t seed = std::strtoull(argv[4], nullptr, 10);
  for (int k = 0; k < files; ++k) {
    Flavor flavor = MakeFlavor(k);
    FormulaGen gen(seed * 1000003u + static_cast<std::uint64_t>(k), flavor);
    std::string stem = "random_" + std::to_string(k);
    std::ofstream spec(dir + "/" + stem + ".tltl");
    spec << "# Generated by tltl_random_specs (seed " << seed << ", file " << k << ").\n"
         << flavor.header;
    std::vector<std::string> names;
    for (int f = 0; f < per_file; ++f) {
      std::string name = "f" + std::to_string(f);
      int depth = gen.Uniform(1, 5);
      std::string text = f % 4 == 0     ? gen.TemporalLeft(depth + 1)
                         : f % 8 == 6   ? gen.UnderFuture(gen.SinceLeft(depth))
                         : f % 16 == 10 ? gen.SinceAndUntil(depth)
                         : f % 8 == 3   ? gen.TopLayer(depth)
                         : f % 4 == 2   ? gen.Mixed(depth)
                                        : gen.Formula(depth);
      spec << "formula " << name << " = " << text << "\n";
      names.push_back(name);
    }
    WriteRegistry(dir, stem, names);
  }
  {
    // Random formulas over atoms that use every function of the language (for the gradient
    // test: the symbolic derivative of each one).
    Flavor flavor;
    flavor.header = "state x, y\noption normalize = off\n";
    flavor.atoms = {"exp(x) - 1.5 * y < 0.5",      "sin(2 * x) + cos(y) > 0.2",
                    "log(x * x + 0.5) < y",        "tan(0.5 * x) > y - 0.3",
                    "atan2(y, x + 2) < 0.3",       "pow(x * x + 1, 0.75) - y < 1.2",
                    "x / (y * y + 1) > 0.1",       "max(x, y) < 0.4",
                    "min(x, 2 * y) > -0.6",        "norm([x, y]) > 0.5",
                    "dot([x, y], [1, -2]) < 0.25", "pow(2, x) - abs(y) > 1.1",
                    "sqrt(x * x + 1) - 3 * y < 1"};
    FormulaGen gen(seed * 7919u + 17u, flavor);
    std::ofstream spec(dir + "/functions.tltl");
    spec << "# Generated by tltl_random_specs: random formulas over every function.\n"
         << flavor.header;
    std::vector<std::string> names;
    for (int f = 0; f < 60; ++f) {
      std::string name = "h" + std::to_string(f);
      int depth = gen.Uniform(1, 4);
      std::string text = f % 4 == 0 ? gen.TemporalLeft(depth + 1) : gen.Formula(depth);
      spec << "formula " << name << " = " << text << "\n";
      names.push_back(name);
    }
    WriteRegistry(dir, "functions", names);
  }
  {
    // The back end's edge cases: formulas that read no state; square roots under wide windows
    // (the batch kernel's square-root split beside van Herk windows); formula names that end
    // like the generated ones without colliding with them.
    Flavor flavor;
    flavor.header =
        "state x, y, v[24]\noption normalize = off\n"
        "const c = [0.5, -0.25, 0.75, 0, 1, -1, 0.125, 0.5, -0.5, 0.25, 0, 0, 0.375, -0.75, 1, "
        "0.5, -0.125, 0.25, 0.5, -1, 0.75, 0, 0.25, -0.5]\n";
    flavor.atoms = {"sqrt(x * x + 1) < 1.2", "sqrt(abs(y)) > 0.4", "dist([x, y], [0.5, 0]) < 1",
                    "x < 0.25", "norm([x, y]) > 0.5 scale 2"};
    FormulaGen gen(seed * 104729u + 3u, flavor, /*wide=*/60);
    Flavor constants;
    constants.header = "";
    constants.atoms = {};
    FormulaGen constant_gen(seed * 131u + 5u, constants);
    std::ofstream spec(dir + "/edges.tltl");
    spec << "# Generated by tltl_random_specs: the back end's edge cases.\n" << flavor.header;
    std::vector<std::string> names;
    const char* near_names[] = {"f_gradx", "g_batch1", "h_smooth_g", "k_lanes_x", "grad",
                                "batch",   "spec_s",   "work_size",  "w_eval2",   "v_vjpx"};
    for (int f = 0; f < 40; ++f) {
      std::string name = f < 10 ? near_names[f] : "q" + std::to_string(f);
      std::string text;
      if (f % 5 == 4) {
        text = constant_gen.Formula(constant_gen.Uniform(1, 4));  // reads no state
      } else {
        int depth = gen.Uniform(1, 4);
        text = f % 4 == 0   ? gen.TemporalLeft(depth + 1)
               : f % 4 == 2 ? gen.TopLayer(depth)
                            : gen.Formula(depth);
      }
      spec << "formula " << name << " = " << text << "\n";
      names.push_back(name);
    }
    spec << "formula wide_g = G[0, 40] (sqrt(x * x + 1) < 1.2)\n"
         << "formula wide_f = F[3, 30] (sqrt(abs(y)) > 0.4 && x < 0.25)\n"
         << "formula wide_fg = F[0, 20] G[2, 25] (dist([x, y], [0.5, 0]) < 1)\n"
         << "formula constant = !false\n";
    for (const char* n : {"wide_g", "wide_f", "wide_fg", "constant"}) names.push_back(n);
    // Huge time bounds (issue 17: 7): the kernels clamp them to the trajectory's length.
    const char* huge[][2] = {
        {"huge_at", "F[1000000000, 1000000000] (x < 0.25)"},
        {"huge_to", "F[0, 1000000000] (sqrt(abs(y)) > 0.4)"},
        {"huge_g", "G[2, 1000000000] (x < 0.25) && F[0, 3] (y > 0)"},
        {"huge_u", "(x < 0.25) U[0, 1000000000] (norm([x, y]) > 0.5 scale 2)"},
        {"huge_u3", "(x < 0.25) U[3, 1000000000] (sqrt(x * x + 1) < 1.2)"},
        {"huge_nested", "G[0, 1000000000] F[1, 1000000000] (x < 0.25)"},
        {"huge_left", "(F[0, 1000000000] (x < 0.25)) U (y > 0)"},
        {"huge_cubic", "(G[0, 2] (x < 0.25)) U[0, 1000000000] (y > 0)"},
        // Wide vectors (issue 17: 13): sums of more than 16 terms are loops.
        {"vec_norm", "G (norm(v) < 3)"},
        {"vec_dist", "F (dist(v, c) > 2) && G[0, 3] (norm(v - x) < 4)"},
        {"vec_dot", "(dot(v, c) > 0.5) U (dot(v, v) < 6)"},
        {"vec_sqrt", "F[0, 8] (norm(sqrt(abs(v))) < 3)"},
        // Square roots after the sweep: one atom's && (||) as a leaf of F (G), whose operands
        // both run on arguments.
        {"args_leaf_f", "F ((dist([x, y], [0.5, 0]) < 1) && F (dist([x, y], [0.5, 0]) < 1))"},
        {"args_leaf_g", "G ((norm([x, y]) > 0.5 scale 2) || G (norm([x, y]) > 0.5 scale 2))"},
    };
    for (const auto& f : huge) {
      spec << "formula " << f[0] << " = " << f[1] << "\n";
      names.push_back(f[0]);
    }
    // The NaN flag's second class (issue 16: 3): left operands of U/T, checked at every step
    // but the last, and the same atoms also read at the last step some other way (then they
    // must not be in that class), shared, under X, WX, bounded and temporal operators.
    const char* nan_left[][2] = {
        {"nan_u", "(x < 0.25) U (y > 0)"},
        {"nan_t", "(x < 0.25) T (y > 0)"},
        {"nan_u_and", "((x < 0.25) && !(y > 0.5)) U (y > 0)"},
        {"nan_g_u", "G ((x < 0.25) U (y > 0))"},
        {"nan_u_xx", "((x < 0.25) U (y > 0)) && X X (x < 0.25)"},
        {"nan_u_wx", "((x < 0.25) T (y > 0)) || WX (x < 0.25)"},
        {"nan_u_also", "((x < 0.25) U (y > 0)) || (x < 0.25)"},
        {"nan_u_f", "((x < 0.25) U (y > 0)) && F (x < 0.25 && y < 0.5)"},
        {"nan_u_in_u", "(x < 0.25) U ((y < 0.5) U (y > 0))"},
        {"nan_u_right", "(y > 0) U ((x < 0.25) T (y > 0))"},
        {"nan_u_next", "(X (x < 0.25)) U (y > 0)"},
        {"nan_u_window", "(F[0, 1] (x < 0.25)) U (y > 0)"},
        {"nan_u_bounded", "(x < 0.25) U[0, 3] (y > 0) && (y < 0.5) U (x > 0.25)"},
        {"nan_u_then", "((x < 0.25) U (y > 0)) T (y < 0.5)"},
        {"nan_u_sqrt", "(sqrt(x * x + 1) < 1.2 && x < 0.25) U (sqrt(abs(y)) > 0.4)"},
    };
    for (const auto& f : nan_left) {
      spec << "formula " << f[0] << " = " << f[1] << "\n";
      names.push_back(f[0]);
    }
    WriteRegistry(dir, "edges", names);
  }
  std::ofstream spec(dir + "/exhaustive.tltl");
  spec << "# Generated by tltl_random_specs: every formula up to depth 2 over two atoms.\n"
       << "state x, y\noption normalize = off\npred a = x > 0\npred b = y < 0.5\n";
  std::vector<std::string> names;
  std::vector<std::string> all = Exhaustive();
  for (std::size_t i = 0; i < all.size(); ++i) {
    std::string name = "e" + std::to_string(i);
    spec << "formula " << name << " = " << all[i] << "\n";
    names.push_back(name);
  }
  WriteRegistry(dir, "exhaustive", names);
  return 0;
}
