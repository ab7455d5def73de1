// Hand-fused robustness loops for the paper's arm tasks: the expert baseline the generated
// kernels are measured against (see hand_fused.h and docs/benchmarks.md).
//
// Each formula is one backward sweep over the trajectory with a handful of scalars of state,
// derived by hand from the TLTL semantics (docs/language.md) with rho_max = +inf:
//   G p on the suffix from a:    g(a) = min(p(a), g(a+1)),        g(N) = +inf
//   F p on the suffix from a:    f(a) = max(p(a), f(a+1)),        f(N) = -inf
//   p U q on the suffix from a:  u(a) = max(q(a), min(p(a), u(a+1))), u(N) = -inf
//   p T q on the suffix from a:  t(a) = max(min(p(a), Fq(a+1)), t(a+1)), t(N) = -inf
//     (the t' = a term is min(q(a), -rho_max) = -inf)
//   G ((p && X !p) -> X G !p): the min over t of v(t) = max(-min(p(t), -p(t+1)), -Fp(t+1)),
//     v(N-1) = +inf (with p(N) = +inf and Fp(N) = -inf)
// The top-level conjunction is taken once, after the sweep. min and max are the plain
// compare-and-select forms (one minsd / vminpd each); NaN, which they do not propagate, is
// tracked by a per-lane flag instead: both formulas read ee at every step (G clear), so the
// robustness is NaN exactly when some ee component is NaN. The batch versions run 8
// trajectories per sweep, one per lane, like the generated `_batch` kernels, on the same
// memory layout. This file is compiled with -fno-math-errno (see CMakeLists.txt), as an
// expert would tune one loop; the generated kernels are benchmarked with plain flags.
#include "hand_fused.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace tltl::bench {

// Scales as `tltlc check` prints them: the width of each margin over the box
// ee in [-1.5, 1.5]^2, i.e. the distance from the circle's center to the farthest corner.
const double kTask1Scales[3] = {
    2.9698484809834995,  // dist(ee, goal) < goal_r: |(0.6, 0.6) - (-1.5, -1.5)|
    3.0401480227120525,  // dist(ee, o1) > r1: |(0.3, 0.95) - (-1.5, -1.5)|
    2.9820295102496894,  // dist(ee, o2) > r2: |(0.95, 0.2) - (-1.5, -1.5)|
};
const double kTask2Scales[6] = {
    3.0,                 // dist(ee, g_r) < goal_radius, g_r = (0.9, 0.3)
    3.0,                 // dist(ee, g_g) < goal_radius, g_g = (0.3, 0.9)
    2.973213749463701,   // dist(ee, g_b) < goal_radius, g_b = (-0.5, 0.7)
    2.9698484809834995,  // dist(ee, o1) > obstacle_radius, o1 = (0.6, 0.6)
    2.80178514522438,    // dist(ee, o2) > obstacle_radius, o2 = (-0.1, 0.8)
    3.030264014900352,   // dist(ee, o3) > obstacle_radius, o3 = (0.9, -0.35)
};

namespace {

constexpr std::size_t kDim = 8;  // q[3], dq[3], ee[2]
constexpr std::size_t kEeX = 6;
constexpr std::size_t kEeY = 7;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The x86 minsd / maxsd forms.
inline double Min(double a, double b) { return b < a ? b : a; }
inline double Max(double a, double b) { return b > a ? b : a; }

inline double Dist(double x, double y, double cx, double cy) {
  const double dx = x - cx;
  const double dy = y - cy;
  return std::sqrt(dx * dx + dy * dy);
}

// phi1 = F G at_goal && G clear on kLanes trajectories `stride` doubles apart.
template <std::size_t kLanes>
inline void Phi1Lanes(const double* states, std::size_t n, std::size_t stride, double* out) {
  const double w0 = 1 / kTask1Scales[0];
  const double w1 = 1 / kTask1Scales[1];
  const double w2 = 1 / kTask1Scales[2];
  double g_goal[kLanes];   // G at_goal on the suffix
  double fg_goal[kLanes];  // F G at_goal on the suffix
  double g_clear[kLanes];  // G clear on the suffix
  std::uint64_t bad[kLanes];
  for (std::size_t l = 0; l < kLanes; ++l) {
    g_goal[l] = kInf;
    fg_goal[l] = -kInf;
    g_clear[l] = kInf;
    bad[l] = 0;
  }
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double* const s = states + l * stride + i * kDim;
      const double x = s[kEeX];
      const double y = s[kEeY];
      const double at_goal = (0.2 - Dist(x, y, 0.6, 0.6)) * w0;
      const double clear1 = (Dist(x, y, 0.3, 0.95) - 0.2) * w1;
      const double clear2 = (Dist(x, y, 0.95, 0.2) - 0.2) * w2;
      g_goal[l] = Min(g_goal[l], at_goal);
      fg_goal[l] = Max(fg_goal[l], g_goal[l]);
      g_clear[l] = Min(g_clear[l], Min(clear1, clear2));
      bad[l] |= std::isunordered(x, y);
    }
  }
  for (std::size_t l = 0; l < kLanes; ++l) {
    out[l] = bad[l] ? kNaN : Min(fg_goal[l], g_clear[l]);
  }
}

// phi2 = (at_r T at_g T at_b) && (!(at_g || at_b) U at_r) && (!at_b U at_g)
//        && G (at_r -> X G !at_r) && G (at_g -> X G !at_g) && G (at_b -> X G !at_b)
//        && G clear
template <std::size_t kLanes>
inline void Phi2Lanes(const double* states, std::size_t n, std::size_t stride, double* out) {
  const double w_r = 1 / kTask2Scales[0];
  const double w_g = 1 / kTask2Scales[1];
  const double w_b = 1 / kTask2Scales[2];
  const double w_o1 = 1 / kTask2Scales[3];
  const double w_o2 = 1 / kTask2Scales[4];
  const double w_o3 = 1 / kTask2Scales[5];
  double f_r[kLanes];     // F at_r on the suffix after the current step
  double f_g[kLanes];     // F at_g, likewise
  double f_b[kLanes];     // F at_b, likewise
  double t_gb[kLanes];    // at_g T at_b on the suffix
  double f_t_gb[kLanes];  // F (at_g T at_b) on the suffix after the current step
  double t_rgb[kLanes];   // at_r T (at_g T at_b)
  double u_r[kLanes];     // !(at_g || at_b) U at_r
  double u_g[kLanes];     // !at_b U at_g
  double next_r[kLanes];  // at_r one step later (+inf after the last step)
  double next_g[kLanes];  // likewise
  double next_b[kLanes];
  double once_r[kLanes];  // G ((at_r && X !at_r) -> X G !at_r) on the suffix
  double once_g[kLanes];  // likewise for g and b
  double once_b[kLanes];
  double g_clear[kLanes];
  std::uint64_t bad[kLanes];
  for (std::size_t l = 0; l < kLanes; ++l) {
    f_r[l] = f_g[l] = f_b[l] = -kInf;
    t_gb[l] = f_t_gb[l] = t_rgb[l] = -kInf;
    u_r[l] = u_g[l] = -kInf;
    next_r[l] = next_g[l] = next_b[l] = kInf;
    once_r[l] = once_g[l] = once_b[l] = kInf;
    g_clear[l] = kInf;
    bad[l] = 0;
  }
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double* const s = states + l * stride + i * kDim;
      const double x = s[kEeX];
      const double y = s[kEeY];
      const double at_r = (0.2 - Dist(x, y, 0.9, 0.3)) * w_r;
      const double at_g = (0.2 - Dist(x, y, 0.3, 0.9)) * w_g;
      const double at_b = (0.2 - Dist(x, y, -0.5, 0.7)) * w_b;
      const double clear1 = (Dist(x, y, 0.6, 0.6) - 0.15) * w_o1;
      const double clear2 = (Dist(x, y, -0.1, 0.8) - 0.15) * w_o2;
      const double clear3 = (Dist(x, y, 0.9, -0.35) - 0.15) * w_o3;
      // The goals in order: T reads F of its right operand one step later.
      t_gb[l] = Max(t_gb[l], Min(at_g, f_b[l]));
      t_rgb[l] = Max(t_rgb[l], Min(at_r, f_t_gb[l]));
      f_t_gb[l] = Max(f_t_gb[l], t_gb[l]);
      // Nothing before its turn.
      u_r[l] = Max(at_r, Min(-Max(at_g, at_b), u_r[l]));
      u_g[l] = Max(at_g, Min(-at_b, u_g[l]));
      // Each goal only once: once left, never re-entered.
      once_r[l] = Min(once_r[l], Max(-Min(at_r, -next_r[l]), -f_r[l]));
      once_g[l] = Min(once_g[l], Max(-Min(at_g, -next_g[l]), -f_g[l]));
      once_b[l] = Min(once_b[l], Max(-Min(at_b, -next_b[l]), -f_b[l]));
      next_r[l] = at_r;
      next_g[l] = at_g;
      next_b[l] = at_b;
      f_r[l] = Max(f_r[l], at_r);
      f_g[l] = Max(f_g[l], at_g);
      f_b[l] = Max(f_b[l], at_b);
      g_clear[l] = Min(g_clear[l], Min(Min(clear1, clear2), clear3));
      bad[l] |= std::isunordered(x, y);
    }
  }
  for (std::size_t l = 0; l < kLanes; ++l) {
    double r = Min(t_rgb[l], u_r[l]);
    r = Min(r, u_g[l]);
    r = Min(r, once_r[l]);
    r = Min(r, once_g[l]);
    r = Min(r, once_b[l]);
    r = Min(r, g_clear[l]);
    out[l] = bad[l] ? kNaN : r;
  }
}

}  // namespace

double HandPhi1(const double* states, std::size_t n) noexcept {
  if (n == 0) return kNaN;
  double out;
  Phi1Lanes<1>(states, n, 0, &out);
  return out;
}

void HandPhi1Batch(const double* states, std::size_t n, std::size_t count, double* out) noexcept {
  const std::size_t stride = n * kDim;
  std::size_t j = 0;
  for (; n > 0 && j + 8 <= count; j += 8) Phi1Lanes<8>(states + j * stride, n, stride, out + j);
  for (; j < count; ++j) out[j] = HandPhi1(states + j * stride, n);
}

double HandPhi2(const double* states, std::size_t n) noexcept {
  if (n == 0) return kNaN;
  double out;
  Phi2Lanes<1>(states, n, 0, &out);
  return out;
}

void HandPhi2Batch(const double* states, std::size_t n, std::size_t count, double* out) noexcept {
  const std::size_t stride = n * kDim;
  std::size_t j = 0;
  for (; n > 0 && j + 8 <= count; j += 8) Phi2Lanes<8>(states + j * stride, n, stride, out + j);
  for (; j < count; ++j) out[j] = HandPhi2(states + j * stride, n);
}

}  // namespace tltl::bench
