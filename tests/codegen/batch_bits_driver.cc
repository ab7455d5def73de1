// The batch kernels equal the single ones bit for bit (issue 16), compiled by
// batch_bits.cmake with a compiler's default floating-point flags (so g++'s
// -ffp-contract=fast) at the optimization and target flags of the test. The kernels to compare
// are in batch_bits_entries.h, which the script writes: one {name, state_dim, max_steps, single,
// batch} per formula of the specs it emitted; each is checked at the step counts up to its
// max_steps. Exit status 1 on any difference, with the formula and the step count.
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "batch_bits_entries.h"  // kEntries[], each {name, state_dim, max_steps, single, batch}

int main() {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> value(-1.5, 1.5);
  const std::size_t steps[] = {1, 2, 7, 8, 9, 33, 200, 500};
  std::size_t checked = 0, differ = 0;
  for (const Entry& e : kEntries) {
    for (std::size_t n : steps) {
      if (n > e.max_steps) continue;
      const std::size_t count = 64 + 3;  // 8 groups of 8 lanes and a remainder
      std::vector<double> s(n * e.state_dim * count);
      for (double& v : s) v = value(rng);
      std::vector<double> out(count);
      e.batch(s.data(), n, count, out.data());
      for (std::size_t j = 0; j < count; ++j) {
        const double one = e.single(s.data() + j * n * e.state_dim, n);
        ++checked;
        if (std::memcmp(&one, &out[j], sizeof one) == 0) continue;
        if (++differ <= 10) {
          std::printf("%s, n = %zu, trajectory %zu: single %.17g, batch %.17g\n", e.name, n, j, one,
                      out[j]);
        }
      }
    }
  }
  std::printf("%zu of %zu trajectories differ\n", differ, checked);
  return differ == 0 && checked > 0 ? 0 : 1;
}
