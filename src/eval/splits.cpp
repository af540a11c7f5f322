#include "fetrans/eval/splits.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "fetrans/core/random.hpp"

namespace fetrans {

namespace {

// A count from "a count, or a fraction of n when below 1"; rounds fractions to nearest.
Index resolve_size(double size, Index n) {
  return size < 1.0 ? static_cast<Index>(std::llround(size * static_cast<double>(n)))
                    : static_cast<Index>(std::llround(size));
}

}  // namespace

std::vector<Split> random_splits(Index n_sequences, const SplitParams& params) {
  validate(params);
  const Index n_test = resolve_size(params.test_size, n_sequences);
  const Index n_train = params.train_size == 0.0 ? n_sequences - n_test
                                                 : resolve_size(params.train_size, n_sequences);
  if (n_test < 1 || n_train < 1 || n_test + n_train > n_sequences)
    throw InvalidArgument("random_splits: " + std::to_string(n_train) + " training and " +
                          std::to_string(n_test) + " test sequences do not fit in " +
                          std::to_string(n_sequences) +
                          " sequences (each side needs at least one)");
  std::vector<Split> splits;
  for (int s = 0; s < params.splits; ++s) {
    std::vector<Index> order(static_cast<std::size_t>(n_sequences));
    std::iota(order.begin(), order.end(), Index{0});
    RandomStream stream(static_cast<std::uint64_t>(params.seed), {0x5917, static_cast<std::uint64_t>(s)});
    for (Index i = n_sequences - 1; i > 0; --i)  // Fisher–Yates
      std::swap(order[i], order[stream.below(static_cast<std::uint64_t>(i) + 1)]);
    Split split;
    split.test.assign(order.begin(), order.begin() + n_test);
    split.train.assign(order.begin() + n_test, order.begin() + n_test + n_train);
    std::sort(split.test.begin(), split.test.end());
    std::sort(split.train.begin(), split.train.end());
    splits.push_back(std::move(split));
  }
  return splits;
}

}  // namespace fetrans
