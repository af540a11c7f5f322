#include "fetrans/baselines/linear.hpp"

#include <gtest/gtest.h>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using testing::normal_matrix;

TEST(LrModel, RecoversAnExactLinearMapAndCopiesTheGivenFrames) {
  RandomStream rng(testing::test_seed(), {1});
  const MatrixXd B = normal_matrix(4, 3, rng);
  RowVectorXd b(3);
  b << 0.5, -1.0, 2.0;
  SequenceSet<double> train(4, 3);
  for (int n = 0; n < 5; ++n) {
    MatrixXd S = normal_matrix(30, 4, rng);
    MatrixXd O = (S * B).rowwise() + b;
    train.add(S, O);
  }
  LrParams params;
  params.cv_folds = 0;
  params.ridge_lambda = 0.0;
  LrModel lr(params);
  lr.fit(train);
  // Noise-free least squares: exact up to rounding (tolerance 1e-10 relative).
  EXPECT_EIGEN_NEAR(lr.ridge().coefficients, B, 1e-10);
  EXPECT_EIGEN_NEAR(lr.ridge().intercept, b, 1e-10);

  const MatrixXd S = normal_matrix(12, 4, rng);
  const MatrixXd truth = (S * B).rowwise() + b;
  const MatrixXd given = MatrixXd::Constant(3, 3, 7.0);
  const MatrixXd out = lr.predict_sequence(S, given, 0);
  EXPECT_EIGEN_NEAR(out.topRows(3), given, 0.0);
  EXPECT_EIGEN_NEAR(out.bottomRows(9), truth.bottomRows(9), 1e-10);
}

// With β ~ N(0, τ²) and noise variance σ², the Bayes-optimal ridge penalty is σ²/τ² = 25;
// the cross-validated choice from the decade grid must be within a factor of 10 of it.
TEST(LrModel, CrossValidationPicksTheRightOrderOfMagnitude) {
  RandomStream rng(testing::test_seed(), {2});
  const Index p = 40, q = 20;
  const MatrixXd B = normal_matrix(p, q, rng, 0.2);  // τ = 0.2
  SequenceSet<double> train(p, q);
  for (int n = 0; n < 20; ++n) {
    MatrixXd S = normal_matrix(10, p, rng);
    MatrixXd O = S * B + normal_matrix(10, q, rng, 1.0);  // σ = 1
    train.add(S, O);
  }
  LrModel lr;  // 5 folds by sequence
  lr.fit(train);
  const double chosen = lr.ridge().lambda;
  EXPECT_GE(chosen, 2.5);
  EXPECT_LE(chosen, 250.0);
  ASSERT_EQ(lr.cross_validation().size(), 10u);
  // The curve is not flat: full shrinkage leaves the signal's variance p·τ² = 1.6 on top of the
  // noise's 1, so the worst candidate is clearly worse than the best.
  double best = 1e300, worst = 0;
  for (const auto& point : lr.cross_validation()) {
    best = std::min(best, point.mse);
    worst = std::max(worst, point.mse);
  }
  EXPECT_GT(worst, 1.5 * best);
}

// o_t = A1 o_{t-1} + A2 o_{t-2} + P s_t + c + small noise: the AR fit recovers A1, A2, P, c.
TEST(ArModel, RecoversALinearDynamicalSystem) {
  RandomStream rng(testing::test_seed(), {3});
  const Index no = 2, ns = 2;
  MatrixXd A1(no, no), A2(no, no), P(no, ns);
  A1 << 0.5, 0.2, -0.1, 0.4;
  A2 << 0.1, 0.0, 0.05, -0.2;
  P << 1.0, -0.5, 0.3, 0.8;
  RowVectorXd c(no);
  c << 0.1, -0.2;
  SequenceSet<double> train(ns, no);
  for (int n = 0; n < 8; ++n) {
    const MatrixXd S = normal_matrix(300, ns, rng);
    MatrixXd O = MatrixXd::Zero(300, no);
    for (Index t = 2; t < 300; ++t)
      O.row(t) = O.row(t - 1) * A1.transpose() + O.row(t - 2) * A2.transpose() +
                 S.row(t) * P.transpose() + c + 0.01 * normal_matrix(1, no, rng);
    train.add(S, O);
  }
  ArParams params;
  params.input_order = 1;
  params.output_order = 2;
  ArModel ar(params);
  ar.fit(train);
  // Layout [o_{t-1} | o_{t-2} | s_t], coefficients are #history × No (the transpose of A).
  const MatrixXd& B = ar.ridge().coefficients;
  ASSERT_EQ(B.rows(), 6);
  // Noise 0.01 on 2,384 frames: coefficient errors are about 1e-3; tolerance 2e-2 absolute.
  EXPECT_EIGEN_NEAR(B.topRows(2), A1.transpose(), 2e-2);
  EXPECT_EIGEN_NEAR(B.middleRows(2, 2), A2.transpose(), 2e-2);
  EXPECT_EIGEN_NEAR(B.bottomRows(2), P.transpose(), 2e-2);
  EXPECT_EIGEN_NEAR(ar.ridge().intercept, c, 2e-2);
}

TEST(ArModel, RunsAutoregressivelyFromItsOwnOutputs) {
  // A model fitted on o_t = 0.5 o_{t-1} + s_t predicts a test sequence by feeding back its own
  // outputs: compare with the recurrence computed by hand.
  RandomStream rng(testing::test_seed(), {4});
  SequenceSet<double> train(1, 1);
  for (int n = 0; n < 4; ++n) {
    const MatrixXd S = normal_matrix(50, 1, rng);
    MatrixXd O = MatrixXd::Zero(50, 1);
    for (Index t = 1; t < 50; ++t) O(t, 0) = 0.5 * O(t - 1, 0) + S(t, 0);
    train.add(S, O);
  }
  ArParams params;
  params.input_order = 1;
  params.output_order = 1;
  params.cv_folds = 0;
  params.ridge_lambda = 0.0;
  ArModel ar(params);
  ar.fit(train);
  const MatrixXd S = normal_matrix(10, 1, rng);
  MatrixXd given(1, 1);
  given << 3.0;
  const MatrixXd out = ar.predict_sequence(S, given, 0);
  double o = 3.0;
  for (Index t = 1; t < 10; ++t) {
    o = 0.5 * o + S(t, 0);
    EXPECT_NEAR(out(t, 0), o, 1e-9) << "frame " << t;  // exact fit: rounding only
  }
}

TEST(LinearModels, JsonRoundTripGivesTheSamePredictionsAndBytes) {
  RandomStream rng(testing::test_seed(), {5});
  SequenceSet<double> train(3, 2);
  for (int n = 0; n < 6; ++n) train.add(normal_matrix(40, 3, rng), normal_matrix(40, 2, rng));
  ArModel ar;
  ar.fit(train);
  LrModel lr;
  lr.fit(train);
  const MatrixXd S = normal_matrix(20, 3, rng);
  const MatrixXd given = normal_matrix(6, 2, rng);
  for (const SequenceModel* model : {static_cast<const SequenceModel*>(&ar),
                                     static_cast<const SequenceModel*>(&lr)}) {
    const std::string text = model->to_json().dump();
    const auto back = sequence_model_from_json(nlohmann::json::parse(text));
    EXPECT_EQ(back->kind(), model->kind());
    EXPECT_EQ(back->to_json().dump(), text);
    EXPECT_EIGEN_NEAR(back->predict_sequence(S, given, 0), model->predict_sequence(S, given, 0), 0.0);
  }
}

TEST(LinearModels, ClearErrors) {
  RandomStream rng(testing::test_seed(), {6});
  SequenceSet<double> train(3, 2);
  for (int n = 0; n < 3; ++n) train.add(normal_matrix(20, 3, rng), normal_matrix(20, 2, rng));
  ArModel ar;
  EXPECT_THROW(ar.predict_sequence(MatrixXd::Zero(10, 3), MatrixXd::Zero(6, 2), 0), InvalidArgument);
  ar.fit(train);
  try {
    ar.predict_sequence(MatrixXd::Zero(10, 4), MatrixXd::Zero(6, 2), 0);
    FAIL() << "no exception";
  } catch (const ShapeError& e) {
    EXPECT_STREQ(e.what(),
                 "ar::predict_sequence: the input has 4 dimensions, the model was fitted on 3");
  }
  try {
    ar.predict_sequence(MatrixXd::Zero(10, 3), MatrixXd::Zero(5, 2), 0);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "ar::predict_sequence: needs the first 6 output frames, got 5");
  }
  SequenceSet<double> one(3, 2);
  one.add(normal_matrix(20, 3, rng), normal_matrix(20, 2, rng));
  LrModel lr;
  try {
    lr.fit(one);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("cross-validation needs cv_folds >= 2 and at least 2 "
                                         "training sequences"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(sequence_model_from_json(nlohmann::json::parse(R"({"kind": "svm"})")), InvalidArgument);
  auto j = nlohmann::json::parse(ar.to_json().dump());
  j["ridge"]["coefficients"]["rows"] = 3;
  j["ridge"]["coefficients"]["data"] = std::vector<double>(6, 0.0);
  EXPECT_THROW(sequence_model_from_json(j), ShapeError);
}

}  // namespace
}  // namespace fetrans
