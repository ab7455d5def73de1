// The wide-vector check (issue 17: 13), run by wide_vector.cmake: the headers of a
// `state x[65536]` with norm(x) and of a `state v[16384], w` with dist, dot and norm(v - w),
// whose sums are loops. `wide_vector_driver write DIR` writes a trajectory per spec;
// `wide_vector_driver check DIR` compares every kernel kind on it (exact, work-memory form,
// batch, gradient, smooth gradient) with the interpreter's values in DIR/eval_*.txt, and the
// gradient of G (norm(x) < 150) with its closed form -x / norm(x) at the minimizing row.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "wide_a.hpp"
#include "wide_b.hpp"

namespace {

constexpr std::size_t kSteps = 3;

// Values on a grid of 1/64 in [-1, 1], from a fixed linear congruential sequence.
std::vector<double> States(std::size_t dim, std::uint64_t seed) {
  std::vector<double> s(kSteps * dim);
  std::uint64_t x = seed;
  for (double& v : s) {
    x = x * 6364136223846793005u + 1442695040888963407u;
    v = static_cast<double>(static_cast<int>((x >> 33) % 129) - 64) / 64.0;
  }
  return s;
}

void WriteCsv(const std::string& path, const std::vector<double>& s, std::size_t dim) {
  std::ofstream out(path);
  for (std::size_t t = 0; t < kSteps; ++t) {
    for (std::size_t c = 0; c < dim; ++c) out << (c ? "," : "") << s[t * dim + c];
    out << "\n";
  }
}

std::map<std::string, double> ReadEval(const std::string& path) {
  std::map<std::string, double> values;
  std::ifstream in(path);
  std::string name, value;
  while (in >> name >> value) values[name] = std::strtod(value.c_str(), nullptr);
  return values;
}

int failures = 0;

void Expect(bool ok, const std::string& what) {
  if (!ok) {
    std::printf("FAIL: %s\n", what.c_str());
    ++failures;
  }
}

bool Agree(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b || std::fabs(a - b) <= 1e-12 * std::max(std::fabs(a), std::fabs(b));
}

template <class S>
void CheckKernels(const std::vector<double>& s, double expected) {
  const std::string name = S::name;
  const double exact = S::robustness(s.data(), kSteps);
  std::printf("%s: kernel %.17g, interpreter %.17g\n", S::name, exact, expected);
  Expect(Agree(exact, expected), name + ": exact kernel");
  std::vector<double> work(S::work_size(kSteps) + 1);
  Expect(Agree(S::robustness(s.data(), kSteps, work.data()), expected), name + ": work form");
  std::vector<double> all;  // 9 copies: one group of 8 lanes and a remainder
  for (int j = 0; j < 9; ++j) all.insert(all.end(), s.begin(), s.end());
  std::vector<double> out(9);
  S::batch(all.data(), kSteps, 9, out.data());
  for (double v : out) Expect(Agree(v, expected), name + ": batch kernel");
  std::vector<double> grad(s.size()), gwork(S::grad_work_size(kSteps) + 1);
  Expect(Agree(S::grad(s.data(), kSteps, grad.data(), gwork.data()), expected),
         name + ": gradient kernel's value");
  const double smooth = S::smooth(s.data(), kSteps, 50.0);
  Expect(std::isfinite(smooth), name + ": smooth kernel finite");
  Expect(Agree(S::smooth_grad(s.data(), kSteps, 50.0, grad.data(), gwork.data()), smooth),
         name + ": smooth gradient kernel's value");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const std::string mode = argv[1], dir = argv[2];
  const std::vector<double> a = States(wide_a::state_dim, 1), b = States(wide_b::state_dim, 2);
  if (mode == "write") {
    WriteCsv(dir + "/traj_a.csv", a, wide_a::state_dim);
    WriteCsv(dir + "/traj_b.csv", b, wide_b::state_dim);
    return 0;
  }
  const auto ea = ReadEval(dir + "/eval_a.txt"), eb = ReadEval(dir + "/eval_b.txt");
  Expect(ea.size() == 1 && eb.size() == 2, "the interpreter's values");
  CheckKernels<wide_a::n_spec>(a, ea.count("n") ? ea.at("n") : std::nan(""));
  CheckKernels<wide_b::d_spec>(b, eb.count("d") ? eb.at("d") : std::nan(""));
  CheckKernels<wide_b::t_spec>(b, eb.count("t") ? eb.at("t") : std::nan(""));
  // d/dx (150 - norm(x_t)) at the row t with the smallest margin: -x_t / norm(x_t).
  const std::size_t dim = wide_a::state_dim;
  std::size_t row = 0;
  std::vector<double> norms(kSteps);
  for (std::size_t t = 0; t < kSteps; ++t) {
    double sum = 0;
    for (std::size_t c = 0; c < dim; ++c) sum += a[t * dim + c] * a[t * dim + c];
    norms[t] = std::sqrt(sum);
    if (norms[t] > norms[row]) row = t;
  }
  std::vector<double> grad(a.size()), work(wide_a::n_grad_work_size(kSteps));
  wide_a::n_grad(a.data(), kSteps, grad.data(), work.data());
  for (std::size_t t = 0; t < kSteps; ++t) {
    for (std::size_t c = 0; c < dim; ++c) {
      const double want = t == row ? -a[t * dim + c] / norms[t] : 0.0;
      if (!Agree(grad[t * dim + c], want)) {
        Expect(false, "gradient of norm(x) at row " + std::to_string(t) + ", component " +
                          std::to_string(c));
        t = kSteps;
        break;
      }
    }
  }
  std::printf("%s\n", failures == 0 ? "all kernels agree" : "mismatches");
  return failures == 0 ? 0 : 1;
}
