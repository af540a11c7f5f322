#pragma once
/// @file splits.hpp
/// Random train/test splits by sequence (the paper: 6 splits of 150 train / 50 test of 200
/// pairs). Whole sequences go to one side, never frames, so no test frame's history was seen.

#include <cstdint>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans {

struct SplitParams {
  int splits;
  double test_size;
  double train_size;
  std::int64_t seed;
  FETRANS_PARAMS(SplitParams)
  template <class V>
  void visit(V&& v) {
    v(param("splits", splits, 6).min(1).max(1000).help("number of random train/test splits"));
    v(param("test_size", test_size, 0.25)
          .above(0.0)
          .help("test sequences per split: a count, or a fraction of all when below 1"));
    v(param("train_size", train_size, 0.0)
          .min(0.0)
          .help("training sequences per split: a count, a fraction when below 1, 0 = all others"));
    v(param("seed", seed, 2014).min(0).help("seed of the random splits"));
  }
};

/// One split: indices of the training and the test sequences, each sorted ascending.
struct Split {
  std::vector<Index> train;
  std::vector<Index> test;
};

/// `params.splits` random splits of `n_sequences` sequences, reproducible from the seed.
/// Throws InvalidArgument when the sizes do not fit (each side needs at least one sequence).
std::vector<Split> random_splits(Index n_sequences, const SplitParams& params);

}  // namespace fetrans
