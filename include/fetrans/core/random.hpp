#pragma once
/// @file random.hpp
/// Seeded counter-based random streams. A stream is named by a seed and a tuple of
/// identifiers (say epoch, minibatch, case); its n-th number depends only on those and n, so
/// results do not depend on which thread draws them or in what order the streams are used.
/// The generator is Philox4x32-10 (Salmon et al., "Parallel random numbers: as easy as 1, 2, 3",
/// SC 2011), checked against Random123's known-answer vectors.

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>

namespace fetrans {

/// Philox4x32 with 10 rounds: a keyed bijection of 128-bit counters.
inline std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> counter,
                                                  std::array<std::uint32_t, 2> key) {
  constexpr std::uint32_t kMul0 = 0xD2511F53u, kMul1 = 0xCD9E8D57u;
  constexpr std::uint32_t kWeyl0 = 0x9E3779B9u, kWeyl1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    const std::uint64_t p0 = std::uint64_t{kMul0} * counter[0];
    const std::uint64_t p1 = std::uint64_t{kMul1} * counter[2];
    counter = {static_cast<std::uint32_t>(p1 >> 32) ^ counter[1] ^ key[0],
               static_cast<std::uint32_t>(p1),
               static_cast<std::uint32_t>(p0 >> 32) ^ counter[3] ^ key[1],
               static_cast<std::uint32_t>(p0)};
    key[0] += kWeyl0;
    key[1] += kWeyl1;
  }
  return counter;
}

/// SplitMix64 finaliser: a bijective 64-bit mixer, used to fold stream identifiers together.
inline constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The 64-bit stream identifier folded from a stream's identifiers (RandomStream's, and the
/// rows' of model/row_draws.hpp, which must name the same streams).
inline std::uint64_t stream_id(std::initializer_list<std::uint64_t> ids) {
  std::uint64_t stream = 0x5EEDull;
  for (std::uint64_t id : ids) stream = mix64(stream ^ mix64(id));
  return stream;
}

/// A reproducible stream of random numbers, keyed by (seed, identifiers). Satisfies
/// UniformRandomBitGenerator, so it also works with <random> distributions, but prefer its own
/// uniform()/normal(): the standard distributions differ between standard libraries.
class RandomStream {
 public:
  using result_type = std::uint32_t;

  /// @param seed  the user's seed (the key of the generator)
  /// @param ids   identifiers of this stream, e.g. {epoch, batch, case}; they are folded into
  ///              64 bits, so distinct tuples collide with probability about 2^-64
  RandomStream(std::uint64_t seed, std::initializer_list<std::uint64_t> ids = {})
      : key_{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)},
        stream_(stream_id(ids)) {}

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  /// The next 32 random bits.
  result_type operator()() {
    if (used_ == 4) refill();
    return block_[used_++];
  }

  /// The next 64 random bits.
  std::uint64_t next_u64() {
    const std::uint64_t hi = (*this)();
    return (hi << 32) | (*this)();
  }

  /// Uniform on the open interval (0, 1), 53 random bits.
  double uniform() { return (static_cast<double>(next_u64() >> 11) + 0.5) * 0x1.0p-53; }

  /// Standard normal (Box–Muller; the second value of each pair is kept for the next call).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double radius = std::sqrt(-2.0 * std::log(uniform()));
    const double angle = 6.283185307179586476925 * uniform();
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }

  /// Uniform integer in [0, n) for n > 0, unbiased (rejects the last partial range).
  std::uint64_t below(std::uint64_t n) {
    if (n <= 1) return 0;
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                                std::numeric_limits<std::uint64_t>::max() % n;
    for (;;) {
      const std::uint64_t x = next_u64();
      if (x < limit) return x % n;
    }
  }

  /// Jumps to the block-th block of 4 words (block 0 is where a new stream starts).
  void seek(std::uint64_t block) {
    next_block_ = block;
    used_ = 4;
    has_spare_ = false;
  }

 private:
  void refill() {
    block_ = philox4x32_10({static_cast<std::uint32_t>(next_block_),
                            static_cast<std::uint32_t>(next_block_ >> 32),
                            static_cast<std::uint32_t>(stream_),
                            static_cast<std::uint32_t>(stream_ >> 32)},
                           key_);
    ++next_block_;
    used_ = 0;
  }

  std::array<std::uint32_t, 2> key_;
  std::uint64_t stream_ = 0;
  std::uint64_t next_block_ = 0;
  std::array<std::uint32_t, 4> block_{};
  int used_ = 4;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace fetrans
