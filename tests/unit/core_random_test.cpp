#include "fetrans/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fetrans/core/parallel.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using testing::test_seed;

// Random123's tests/kat_vectors, the three "philox4x32 10" lines: counter, key, expected.
TEST(Philox, MatchesRandom123KnownAnswers) {
  using A4 = std::array<std::uint32_t, 4>;
  using A2 = std::array<std::uint32_t, 2>;
  EXPECT_EQ(philox4x32_10(A4{0, 0, 0, 0}, A2{0, 0}),
            (A4{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
  EXPECT_EQ(philox4x32_10(A4{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
                          A2{0xffffffff, 0xffffffff}),
            (A4{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
  EXPECT_EQ(philox4x32_10(A4{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
                          A2{0xa4093822, 0x299f31d0}),
            (A4{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
}

TEST(RandomStream, SameKeySameNumbersDifferentKeyDifferentNumbers) {
  RandomStream a(42, {3, 5}), b(42, {3, 5}), c(42, {5, 3}), d(43, {3, 5});
  int equal_to_c = 0, equal_to_d = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a();
    EXPECT_EQ(x, b());
    equal_to_c += x == c();
    equal_to_d += x == d();
  }
  // Independent 32-bit streams agree by chance on ~1000/2^32 draws: 0 here.
  EXPECT_EQ(equal_to_c, 0);
  EXPECT_EQ(equal_to_d, 0);
}

TEST(RandomStream, SeekReproducesAPosition) {
  RandomStream a(1, {9});
  std::vector<std::uint32_t> first(12);
  for (auto& x : first) x = a();
  a.seek(2);  // block 2 = words 8..11
  for (int i = 8; i < 12; ++i) EXPECT_EQ(a(), first[i]);
}

TEST(RandomStream, UniformAndNormalHaveTheRightMoments) {
  RandomStream s(test_seed(), {1});
  const int n = 200000;
  double sum_u = 0, sum_z = 0, sum_z2 = 0, min_u = 1, max_u = 0;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform();
    min_u = std::min(min_u, u);
    max_u = std::max(max_u, u);
    sum_u += u;
    const double z = s.normal();
    sum_z += z;
    sum_z2 += z * z;
  }
  EXPECT_GT(min_u, 0.0);  // open interval: log(u) is always finite
  EXPECT_LT(max_u, 1.0);
  // Standard errors: uniform mean 0.289/sqrt(n) = 6.5e-4; normal mean 2.2e-3; variance 3.2e-3.
  // Tolerances are 5 standard errors.
  EXPECT_NEAR(sum_u / n, 0.5, 3.3e-3);
  EXPECT_NEAR(sum_z / n, 0.0, 1.1e-2);
  EXPECT_NEAR(sum_z2 / n, 1.0, 1.6e-2);
}

TEST(RandomStream, BelowIsInRangeAndCoversIt) {
  RandomStream s(test_seed(), {2});
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 7000; ++i) {
    const auto k = s.below(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  // Each count is Binomial(7000, 1/7): mean 1000, sd 29; 6 sd either side.
  for (int c : counts) EXPECT_NEAR(c, 1000, 175);
  EXPECT_EQ(s.below(1), 0u);
}

// The reason for counter-based streams: a per-case stream gives every case the same numbers
// whether one thread or two draw them.
TEST(RandomStream, PerCaseStreamsAreTheSameOnOneAndTwoThreads) {
  auto draw = [](int threads) {
    std::vector<double> out(1000);
    parallel_for(0, 1000, threads, [&](Index i) {
      RandomStream s(test_seed(), {17, static_cast<std::uint64_t>(i)});
      out[i] = s.normal() + s.uniform();
    });
    return out;
  };
  const auto one = draw(1);
  const auto two = draw(2);
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace fetrans
