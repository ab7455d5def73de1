// Deterministic random streams: one std::mt19937_64 per (seed, iteration, sample) triple.
#ifndef TLTL_RUNTIME_RNG_H_
#define TLTL_RUNTIME_RNG_H_

#include <cstdint>
#include <random>

namespace tltl::rt {

/// The splitmix64 finaliser of Steele, Lea and Flood: adds the golden-ratio increment
/// 0x9E3779B97F4A7C15 to `x` and mixes. Returns the mixed 64-bit value; never fails.
std::uint64_t SplitMix64(std::uint64_t x);

/// The seed of the stream of one rollout:
///   SplitMix64(SplitMix64(SplitMix64(seed) ^ iteration) ^ sample).
/// Returns it; a pure function of the triple, so it is the same on every thread and machine.
std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t iteration, std::uint64_t sample);

/// A random stream: std::mt19937_64 plus platform-independent uniform and normal draws
/// (the std:: distributions are implementation-defined; these are not). It models
/// UniformRandomBitGenerator, so std:: distributions can be used on it too.
class Rng {
 public:
  using result_type = std::uint64_t;

  /// A stream seeded directly with `seed`.
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// The stream of rollout `sample` in `iteration` of a run seeded with `seed`.
  static Rng ForSample(std::uint64_t seed, std::uint64_t iteration, std::uint64_t sample) {
    return Rng(StreamSeed(seed, iteration, sample));
  }

  static constexpr result_type min() { return std::mt19937_64::min(); }
  static constexpr result_type max() { return std::mt19937_64::max(); }
  /// Returns the next 64 raw bits.
  result_type operator()() { return engine_(); }

  /// Returns a uniform double in [0, 1) with 53 random bits.
  double Uniform();
  /// Returns a standard normal draw (Box-Muller; the second value of a pair is cached).
  double Normal();

 private:
  std::mt19937_64 engine_;
  double cached_normal_ = 0.0;
  bool has_cached_normal_ = false;
};

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_RNG_H_
