#include "fetrans/eval/splits.hpp"

#include <gtest/gtest.h>

#include <set>

#include "fetrans/core/errors.hpp"

namespace fetrans {
namespace {

TEST(Splits, PaperShapeNeverSharesASequence) {
  SplitParams params;  // 6 splits, 25 % test, the rest train
  const auto splits = random_splits(200, params);
  ASSERT_EQ(splits.size(), 6u);
  std::set<std::vector<Index>> distinct_tests;
  for (const auto& split : splits) {
    EXPECT_EQ(split.train.size(), 150u);
    EXPECT_EQ(split.test.size(), 50u);
    std::set<Index> all(split.train.begin(), split.train.end());
    for (Index t : split.test) EXPECT_TRUE(all.insert(t).second) << "sequence " << t << " on both sides";
    EXPECT_EQ(all.size(), 200u);
    EXPECT_EQ(*all.rbegin(), 199);
    EXPECT_TRUE(std::is_sorted(split.test.begin(), split.test.end()));
    distinct_tests.insert(split.test);
  }
  EXPECT_EQ(distinct_tests.size(), 6u);  // the splits differ from each other
}

TEST(Splits, SeedReproducesAndChanges) {
  SplitParams a;
  const auto first = random_splits(40, a);
  const auto again = random_splits(40, a);
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i].test, again[i].test);
  a.seed = 7;
  const auto other = random_splits(40, a);
  int same = 0;
  for (std::size_t i = 0; i < first.size(); ++i) same += first[i].test == other[i].test;
  EXPECT_LT(same, 6);
}

TEST(Splits, CountsAndFractions) {
  SplitParams p;
  p.splits = 2;
  p.test_size = 5;
  p.train_size = 0.5;
  const auto splits = random_splits(20, p);
  EXPECT_EQ(splits[0].test.size(), 5u);
  EXPECT_EQ(splits[0].train.size(), 10u);
}

TEST(Splits, SizesThatDoNotFitAreRefused) {
  SplitParams p;
  p.test_size = 3;
  p.train_size = 3;
  try {
    random_splits(5, p);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(),
                 "random_splits: 3 training and 3 test sequences do not fit in 5 sequences "
                 "(each side needs at least one)");
  }
  p = SplitParams();
  EXPECT_THROW(random_splits(1, p), InvalidArgument);  // 25 % of 1 rounds to no test sequence
  p.splits = 0;
  EXPECT_THROW(random_splits(100, p), InvalidArgument);
}

}  // namespace
}  // namespace fetrans
