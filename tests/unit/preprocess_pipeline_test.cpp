#include "fetrans/preprocess/pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "eigen_near.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using testing::error_of;

constexpr Index kStable = 4, kFace = 8, kMarkers = kStable + kFace;

// A take of 12 markers: 4 rigid with the head, 8 moved by 3 latent articulations through fixed
// loadings (a 3-dimensional face), under a rigid head motion of a few degrees, plus noise.
MotionClip make_take(int index, Index frames, double noise_mm) {
  RandomStream shape(7, {0});  // the same face in every take
  MatrixXd base(kMarkers, 3), loading(3, kFace * 3);
  for (Index k = 0; k < base.size(); ++k) base.data()[k] = 120.0 * (shape.uniform() - 0.5);
  for (Index k = 0; k < loading.size(); ++k) loading.data()[k] = 3.0 * shape.normal();
  RandomStream rng(testing::test_seed(), {static_cast<std::uint64_t>(index)});
  MotionClip clip;
  clip.dims = 3;
  clip.fps = 100;
  clip.source = "synthetic/take" + std::to_string(index) + ".c3d";
  for (Index m = 0; m < kMarkers; ++m)
    clip.marker_names.push_back((m < kStable ? "SKULL" : "FACE") + std::to_string(m));
  clip.data.resize(frames, kMarkers * 3);
  const double phase = 0.7 * index;
  for (Index t = 0; t < frames; ++t) {
    const double u = static_cast<double>(t) / 100.0 + phase;
    const Eigen::RowVector3d latent(std::sin(3.1 * u), std::cos(4.3 * u), std::sin(6.7 * u + 1));
    const Eigen::RowVectorXd face = latent * loading;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.05 * std::sin(1.1 * u), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(0.04 * std::sin(0.8 * u), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const Eigen::Vector3d b(8 * std::sin(0.5 * u), 4 * std::cos(0.9 * u), 2 * std::sin(u));
    for (Index m = 0; m < kMarkers; ++m) {
      Eigen::Vector3d p = base.row(m).transpose();
      if (m >= kStable) p += face.segment((m - kStable) * 3, 3).transpose();
      const Eigen::Vector3d x = R * p + b;
      for (int a = 0; a < 3; ++a) clip.data(t, m * 3 + a) = x(a) + noise_mm * rng.normal();
    }
  }
  return clip;
}

MarkerRoles roles() {
  MarkerRoles r;
  for (Index m = 0; m < kStable; ++m) r.stable.push_back("SKULL" + std::to_string(m));
  return r;
}

std::vector<MotionClip> takes(double noise_mm) {
  return {make_take(0, 150, noise_mm), make_take(1, 120, noise_mm), make_take(2, 130, noise_mm)};
}

PipelineParams with_components(int k) {
  PipelineParams p;
  p.pca.n_components = k;
  return p;
}

TEST(Pipeline, InverseReproducesTheStabilisedMarkersUpToTheTruncation) {
  const auto train = takes(0.05);
  Pipeline pipeline(roles(), with_components(3));
  pipeline.fit(train, train[0]);
  double squared_error = 0;
  Index frames = 0;
  for (const auto& take : train) {
    const PreparedTake prepared = pipeline.prepare(take);
    const MatrixXd features = pipeline.encode(prepared.stabilised);
    ASSERT_EQ(features.cols(), 3);
    squared_error += (pipeline.decode(features) - prepared.stabilised.data).squaredNorm();
    frames += take.frames();
  }
  // On the training frames the squared reconstruction error is exactly the variance PCA
  // discarded, times (#frames − 1).
  const double discarded = pipeline.pca().total_variance() -
                           pipeline.pca().explained_variance().sum();
  EXPECT_NEAR(squared_error / static_cast<double>(frames - 1), discarded, 1e-8 * discarded);
  // Three latent articulations: three components keep nearly all of the variance.
  EXPECT_GT(pipeline.pca().retained_variance_fraction(), 0.999);
}

TEST(Pipeline, AllComponentsAndTheHeadPoseGiveBackTheTake) {
  const auto train = takes(0.05);
  // 36 coordinates, less the 6 degrees of freedom the rigid fit takes out: 30 dimensions.
  Pipeline pipeline(roles(), with_components(kMarkers * 3 - 6));
  pipeline.fit(train, train[0]);
  const MotionClip& take = train[1];
  const PreparedTake prepared = pipeline.prepare(take);
  const MatrixXd features = pipeline.transform(take);
  const MotionClip back = pipeline.inverse_transform(features, take.fps, &prepared.pose);
  EXPECT_EIGEN_NEAR(back.data, take.data, 1e-8);  // exact up to round-off
  EXPECT_EQ(back.marker_names, take.marker_names);
  const MotionClip head_free = pipeline.inverse_transform(features, take.fps);
  EXPECT_EIGEN_NEAR(head_free.data, prepared.stabilised.data, 1e-8);
}

TEST(Pipeline, FeaturesOfTheTrainingStackAreNormalised) {
  const auto train = takes(0.05);
  Pipeline pipeline(roles(), with_components(3));
  pipeline.fit(train, train[0]);
  MatrixXd stacked(400, 3);
  Index row = 0;
  for (const auto& take : train) {
    const MatrixXd f = pipeline.transform(take);
    stacked.middleRows(row, f.rows()) = f;
    row += f.rows();
  }
  EXPECT_EIGEN_NEAR(stacked.colwise().mean(), RowVectorXd::Zero(3), 1e-10);
  EXPECT_EIGEN_NEAR(RowVectorXd(stacked.colwise().squaredNorm() / 399.0), RowVectorXd::Ones(3),
                    1e-10);
}

TEST(Pipeline, JsonSaveLoadSaveGivesTheSameBytes) {
  const auto train = takes(0.05);
  PipelineParams params = with_components(4);
  params.stabilise.method = StabiliseMethod::Similarity;
  params.gaps.max_gap = 6;
  params.normalise.mode = NormaliseMode::Global;
  Pipeline pipeline(roles(), params);
  pipeline.fit(train, train[0]);
  const std::string saved = pipeline.to_json().dump(2);
  const Pipeline loaded = Pipeline::from_json(nlohmann::json::parse(saved));
  EXPECT_EQ(loaded.to_json().dump(2), saved);
  EXPECT_EQ(loaded.params().gaps.max_gap, 6);
  EXPECT_EQ(loaded.params().stabilise.method, StabiliseMethod::Similarity);
  EXPECT_EQ(loaded.params().normalise.mode, NormaliseMode::Global);
  EXPECT_EIGEN_NEAR(loaded.transform(train[2]), pipeline.transform(train[2]), 0.0);
  const auto doc = nlohmann::json::parse(saved);
  EXPECT_EQ(doc["stages"][0]["stage"], "gap_fill");
  EXPECT_EQ(doc["stages"][3]["stage"], "normalise");
}

TEST(Pipeline, FromJsonRefusesOtherDocuments) {
  const auto train = takes(0.05);
  Pipeline pipeline(roles(), with_components(3));
  pipeline.fit(train, train[0]);
  auto doc = nlohmann::json::parse(pipeline.to_json().dump());
  doc["version"] = 2;
  EXPECT_EQ(error_of([&] { Pipeline::from_json(doc); }),
            "Pipeline::from_json: format version 2 is not supported (this library reads "
            "version 1)");
  doc["version"] = 1;
  std::swap(doc["stages"][2], doc["stages"][3]);
  EXPECT_EQ(error_of([&] { Pipeline::from_json(doc); }),
            "Pipeline::from_json: stage 2 must be 'pca'");
  EXPECT_EQ(error_of([&] { Pipeline::from_json(nlohmann::json::parse(R"({"format": "x"})")); }),
            "Pipeline::from_json: not a fetrans-pipeline document");
}

TEST(Pipeline, MarkerSetsMustMatchByName) {
  const auto train = takes(0.05);
  Pipeline pipeline(roles(), with_components(3));
  pipeline.fit(train, train[0]);
  // The same markers in another order are reordered.
  std::vector<std::string> reversed(train[1].marker_names.rbegin(), train[1].marker_names.rend());
  EXPECT_EIGEN_NEAR(pipeline.transform(train[1].select(reversed)), pipeline.transform(train[1]),
                    1e-12);
  MotionClip missing = train[1].select({train[1].marker_names.begin(), train[1].marker_names.end() - 1});
  EXPECT_EQ(error_of([&] { pipeline.transform(missing); }),
            "Pipeline::prepare: take 'synthetic/take1.c3d' lacks marker 'FACE11' of the "
            "pipeline's marker set (12 markers)");
  MotionClip extra = train[1];
  extra.marker_names.push_back("EARRING");
  extra.data.conservativeResize(Eigen::NoChange, extra.data.cols() + 3);
  extra.data.rightCols(3).setZero();
  EXPECT_EQ(error_of([&] { pipeline.transform(extra); }),
            "Pipeline::prepare: take 'synthetic/take1.c3d' has marker 'EARRING', which is not in "
            "the pipeline's marker set");
}

TEST(Pipeline, GapsAreFilledOrRefusedWithTheirPlace) {
  const auto train = takes(0.05);
  Pipeline pipeline(roles(), with_components(3));
  pipeline.fit(train, train[0]);
  MotionClip gappy = train[1];
  gappy.data.block(40, 5 * 3, 4, 3).setConstant(NAN);  // short: filled
  const PreparedTake prepared = pipeline.prepare(gappy);
  ASSERT_EQ(prepared.gaps.filled.size(), 1u);
  EXPECT_EQ(prepared.gaps.filled[0].marker_name, "FACE5");
  EXPECT_TRUE(prepared.stabilised.data.allFinite());
  gappy.data.block(60, 7 * 3, 25, 3).setConstant(NAN);  // longer than max_gap (20)
  EXPECT_EQ(error_of([&] { pipeline.transform(gappy); }),
            "Pipeline::prepare (after gap filling with max_gap 20): take 'synthetic/take1.c3d' "
            "has NaN left in marker 'FACE7' at frames 60-84 (1 gap(s) in all)");
  // A stable marker lost for long: the pose comes from the others, and the marker is put at
  // its reference position in head coordinates.
  MotionClip skull = train[1];
  skull.data.block(30, 0, 40, 3).setConstant(NAN);
  const PreparedTake held = pipeline.prepare(skull);
  EXPECT_EIGEN_NEAR(held.stabilised.data.block(50, 0, 1, 3), pipeline.stabiliser().reference().row(0),
                    0.0);
  // Only 3 stable markers left, each within the noise of its reference position: the pose,
  // hence the face, moves by at most a few tenths of a millimetre.
  EXPECT_LT((held.stabilised.data - pipeline.prepare(train[1]).stabilised.data).cwiseAbs().maxCoeff(),
            0.5);
}

TEST(Pipeline, DegenerateTrainingDataIsRefusedClearly) {
  // Noise-free: 3 latent dimensions, so a 5th PCA coefficient has no variance to normalise.
  const auto exact = takes(0.0);
  Pipeline five(roles(), with_components(5));
  EXPECT_EQ(error_of([&] { five.fit(exact, exact[0]); }).rfind(
                "Pipeline::fit_features: on the PCA coefficients: Normaliser::fit: dimension 3 "
                "has zero variance", 0),
            0u);
  Pipeline one(roles(), with_components(3));
  const std::vector<MotionClip> single{make_take(0, 1, 0.05)};
  EXPECT_EQ(error_of([&] { one.fit(single, single[0]); }),
            "Pca::fit: 1 frame(s) given; at least 2 are needed");
  EXPECT_EQ(error_of([&] { one.transform(exact[0]); }),
            "Pipeline::prepare: the stabiliser has not been fitted");
  MotionClip flat = exact[0];
  flat.dims = 2;
  flat.data.resize(flat.frames(), kMarkers * 2);
  one.fit(exact, exact[0]);
  EXPECT_EQ(error_of([&] { one.transform(flat); }),
            "Pipeline::prepare: take 'synthetic/take0.c3d' has 2D markers; the pipeline was "
            "fitted on 3D");
}

}  // namespace
}  // namespace fetrans
