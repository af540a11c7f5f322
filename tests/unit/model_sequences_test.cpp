#include "fetrans/model/sequences.hpp"

#include <gtest/gtest.h>

#include <string>

namespace fetrans {
namespace {

// Frame t of sequence n holds the recognisable values 100 n + t (outputs) and -(100 n + t)
// (inputs), with the column index added as a fraction.
SequenceSet<double> labelled(std::vector<Index> lengths, Index ns, Index no) {
  SequenceSet<double> set(ns, no);
  for (std::size_t n = 0; n < lengths.size(); ++n) {
    MatrixXd s(lengths[n], ns), o(lengths[n], no);
    for (Index t = 0; t < lengths[n]; ++t) {
      for (Index j = 0; j < ns; ++j) s(t, j) = -(100.0 * static_cast<double>(n) + t + 0.1 * j);
      for (Index j = 0; j < no; ++j) o(t, j) = 100.0 * static_cast<double>(n) + t + 0.1 * j;
    }
    set.add(s, o);
  }
  return set;
}

TEST(Sequences, ValidFramesKeepTheWholeHistoryInsideOneSequence) {
  const auto data = labelled({10, 3, 7}, 1, 1);
  // N = 4, M = 2: the first valid time is max(M, N - 1) = 3.
  EXPECT_EQ(first_valid_time(4, 2), 3);
  EXPECT_EQ(first_valid_time(2, 6), 6);
  const auto frames = valid_frames(data, 4, 2);
  ASSERT_EQ(frames.size(), 7u + 0u + 4u);
  EXPECT_EQ(frames.front().sequence, 0);
  EXPECT_EQ(frames.front().time, 3);
  EXPECT_EQ(frames[7].sequence, 2);
  EXPECT_EQ(frames[7].time, 3);
  EXPECT_EQ(frames.back().time, 6);
  const auto some = valid_frames(data, 4, 2, {2});
  ASSERT_EQ(some.size(), 4u);
  EXPECT_EQ(some[0].sequence, 2);
}

// The one layout: [o_{t-1}, …, o_{t-M} | s_t, …, s_{t-N+1}], newest lag first.
TEST(Sequences, HistoryRowsPutTheNewestLagFirst) {
  const auto data = labelled({9, 9}, 2, 2);
  const std::vector<FrameIndex> frames{{1, 5}, {0, 3}};
  MatrixXd O, X;
  gather_frames(data, frames.data(), 2, 2, 3, O, X);
  ASSERT_EQ(X.cols(), history_dims(2, 2, 2, 3));
  ASSERT_EQ(X.cols(), 3 * 2 + 2 * 2);
  RowVectorXd expected(10);
  expected << 104.0, 104.1, 103.0, 103.1, 102.0, 102.1,  // o_4, o_3, o_2
      -105.0, -105.1, -104.0, -104.1;                     // s_5, s_4
  EXPECT_TRUE(X.row(0).isApprox(expected)) << X.row(0);
  EXPECT_DOUBLE_EQ(O(0, 0), 105.0);
  EXPECT_DOUBLE_EQ(O(1, 1), 3.1);
  EXPECT_DOUBLE_EQ(X(1, 0), 2.0);   // o_2 of sequence 0
  EXPECT_DOUBLE_EQ(X(1, 6), -3.0);  // s_3 of sequence 0
}

TEST(Sequences, InputFreeSetsHaveEmptyInputWindows) {
  SequenceSet<double> set(0, 2);
  set.add(MatrixXd::Ones(5, 2));
  const auto frames = valid_frames(set, 4, 1);
  ASSERT_EQ(frames.size(), 2u);  // t0 = max(1, 3) = 3
  MatrixXd O, X;
  gather_frames(set, frames.data(), 2, 4, 1, O, X);
  EXPECT_EQ(X.cols(), 2);
}

std::string add_error(SequenceSet<double>& set, const MatrixXd& s, const MatrixXd& o) {
  try {
    set.add(s, o);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(Sequences, AddRejectsMisalignedOrNonFiniteSequences) {
  SequenceSet<double> set(2, 3);
  set.add(MatrixXd::Zero(4, 2), MatrixXd::Zero(4, 3));
  EXPECT_NE(add_error(set, MatrixXd::Zero(4, 2), MatrixXd::Zero(5, 3))
                .find("sequence 1 has 4 input frames but 5 output frames"),
            std::string::npos);
  EXPECT_NE(add_error(set, MatrixXd::Zero(4, 1), MatrixXd::Zero(4, 3))
                .find("has 1 input and 3 output columns, expected 2 and 3"),
            std::string::npos);
  MatrixXd gap = MatrixXd::Zero(4, 3);
  gap(2, 1) = std::nan("");
  EXPECT_NE(add_error(set, MatrixXd::Zero(4, 2), gap).find("non-finite"), std::string::npos);
  EXPECT_EQ(set.size(), 1);
  EXPECT_THROW(SequenceSet<double>(1, 0), InvalidArgument);
}

}  // namespace
}  // namespace fetrans
