#include "fetrans/model/row_draws.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace fetrans {
namespace {

using fetrans::testing::test_seed;

// philox_words is RandomStream's own sequence: row i's draw d is the stream (seed, ids_i)
// after seek(d << 32), word for word, for any number of rows and blocks (including counts that
// leave lanes of the 8- or 16-lane kernels idle).
TEST(RowDraws, WordsAreTheRandomStreamsSequence) {
  const std::uint64_t seed = test_seed();
  for (Index rows : {1, 3, 17, 33}) {
    for (Index blocks : {7, 20}) {
      std::vector<std::uint64_t> keys;
      for (Index i = 0; i < rows; ++i) keys.push_back(stream_id({5, 9, static_cast<std::uint64_t>(i)}));
      for (std::uint32_t draw : {0u, 3u}) {
        std::vector<std::uint32_t> out(static_cast<std::size_t>(4 * blocks * rows));
        philox_words(seed, keys.data(), rows, blocks, draw, out.data());
        for (Index i = 0; i < rows; ++i) {
          RandomStream rng(seed, {5, 9, static_cast<std::uint64_t>(i)});
          rng.seek(std::uint64_t{draw} << 32);
          for (Index w = 0; w < 4 * blocks; ++w)
            ASSERT_EQ(out[static_cast<std::size_t>(w * rows + i)], rng())
                << "rows " << rows << ", row " << i << ", word " << w << ", draw " << draw;
        }
      }
    }
  }
}

TEST(RowDraws, BernoulliComparesEachUnitWithItsWord) {
  const std::uint64_t seed = test_seed();
  RowDraws draws(seed);
  const Index rows = 5, units = 9;
  for (Index i = 0; i < rows; ++i) draws.keys().push_back(stream_id({1, static_cast<std::uint64_t>(i)}));
  MatrixXd P(rows, units), H;
  for (Index i = 0; i < rows; ++i)
    for (Index j = 0; j < units; ++j) P(i, j) = (j + 0.5) / units;
  draws.bernoulli(P, 2, H);
  for (Index i = 0; i < rows; ++i) {
    RandomStream rng(seed, {1, static_cast<std::uint64_t>(i)});
    rng.seek(std::uint64_t{2} << 32);
    for (Index j = 0; j < units; ++j)
      EXPECT_EQ(H(i, j), (rng() + 0.5) * 0x1.0p-32 < P(i, j) ? 1.0 : 0.0) << i << ", " << j;
  }
  // Frequencies: 20,000 draws at p = 0.3, standard error 0.0032; 5 standard errors.
  RowDraws many(seed);
  for (Index i = 0; i < 2000; ++i) many.keys().push_back(stream_id({2, static_cast<std::uint64_t>(i)}));
  MatrixXf Pf = MatrixXf::Constant(2000, 10, 0.3f), Hf;
  many.bernoulli(Pf, 1, Hf);
  EXPECT_NEAR(Hf.mean(), 0.3, 0.016);
  // Another draw is another sample.
  MatrixXf Hg;
  many.bernoulli(Pf, 2, Hg);
  EXPECT_NE(Hf, Hg);
}

// Normal noise: the moments of 2000 rows × 7 columns (odd: the last column has no sine partner)
// within 5 standard errors, columns past `cols` untouched, the same numbers for a row however
// many rows are drawn together.
TEST(RowDraws, NormalNoiseHasTheRightMomentsAndDependsOnTheRowOnly) {
  RowDraws draws(test_seed());
  const Index rows = 2000, cols = 7;
  for (Index i = 0; i < rows; ++i) draws.keys().push_back(stream_id({3, static_cast<std::uint64_t>(i)}));
  MatrixXd X = MatrixXd::Zero(rows, cols + 2);
  draws.add_normal(X, cols, 0.5, 0);
  const MatrixXd noise = X.leftCols(cols);
  const double n = static_cast<double>(noise.size());
  const double mean = noise.mean();
  const double sd = std::sqrt((noise.array() - mean).square().sum() / (n - 1));
  EXPECT_NEAR(mean, 0.0, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.5, 5 * 0.5 / std::sqrt(2 * n));
  EXPECT_EQ(X.rightCols(2), MatrixXd::Zero(rows, 2));
  RowDraws one(test_seed());
  one.keys().push_back(draws.keys()[17]);
  MatrixXd x = MatrixXd::Zero(1, cols);
  one.add_normal(x, cols, 0.5, 0);
  EXPECT_EQ(x, X.row(17).head(cols));
}

}  // namespace
}  // namespace fetrans
