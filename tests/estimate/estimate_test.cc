// The estimator on a decoder with a known answer: g_c's centres are an
// ellipsoid's points stretched along x and y by the two latent dimensions,
// so that the descriptor (invariant to similarity only) determines z.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gcasp/estimate/descriptor.h"
#include "gcasp/estimate/object_estimator.h"
#include "gcasp/estimate/oracle_labels.h"
#include "gcasp/estimate/primitives.h"
#include "gcasp/estimate/shape_from_primitives.h"
#include "support/poses.h"

namespace gcasp {
namespace {
using ::testing::HasSubstr;

constexpr int kSpheres = 48;

Eigen::Matrix3Xd BaseCenters() {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  Eigen::Matrix3Xd c(3, kSpheres);
  for (int i = 0; i < kSpheres; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    c.col(i) = Eigen::Vector3d(0.25 * d.x(), 0.35 * d.y(), 0.2 * d.z());
  }
  return c;
}

// centres(z) = base + z0 * (x, 0, 0) + z1 * (0, y, 0) (NOCS), radius 0.02:
// one hidden ReLU layer that passes z + 10 (kept positive), the output
// layer undoing the offset. Network units are twice NOCS.
SphereDecoder StretchDecoder() {
  const Eigen::Matrix3Xd base = BaseCenters();
  SphereDecoder::Layer hidden{Eigen::MatrixXf::Identity(2, 2), Eigen::VectorXf::Constant(2, 10.0f)};
  SphereDecoder::Layer out{Eigen::MatrixXf::Zero(4 * kSpheres, 2), Eigen::VectorXf::Zero(4 * kSpheres)};
  for (int i = 0; i < kSpheres; ++i) {
    out.weight(4 * i + 0, 0) = static_cast<float>(2.0 * base(0, i));
    out.weight(4 * i + 1, 1) = static_cast<float>(2.0 * base(1, i));
    for (int a = 0; a < 3; ++a) out.bias(4 * i + a) = static_cast<float>(2.0 * base(a, i));
    out.bias(4 * i + 0) -= 10.0f * out.weight(4 * i + 0, 0);
    out.bias(4 * i + 1) -= 10.0f * out.weight(4 * i + 1, 1);
    out.bias(4 * i + 3) = std::log(std::expm1(0.04f));  // softplus -> 0.04 network = 0.02 NOCS
  }
  return SphereDecoder({hidden}, out);
}

Eigen::Matrix3Xd Centers(const SphereDecoder& decoder, const LatentCode& z) {
  Eigen::Matrix3Xd c(3, decoder.num_spheres());
  const auto spheres = decoder.Spheres(z);
  for (int i = 0; i < decoder.num_spheres(); ++i) c.col(i) = spheres[static_cast<size_t>(i)].center.cast<double>();
  return c;
}

TEST(Descriptor, InvariantToSimilarityTransforms) {
  const Eigen::Matrix3Xd c = BaseCenters();
  const DescriptorIndex index = SampleDescriptorIndex(kSpheres, 500, 1);
  const Sim3d t(0.37, testing::RandomRotation(5), Eigen::Vector3d(0.1, -0.4, 0.9));
  Eigen::Matrix3Xd moved(3, c.cols());
  for (int i = 0; i < c.cols(); ++i) moved.col(i) = t * Eigen::Vector3d(c.col(i));
  EXPECT_LT((ComputeDescriptor(c, index) - ComputeDescriptor(moved, index)).cwiseAbs().maxCoeff(), 1e-12);
  // A stretch is not a similarity: the descriptor changes.
  Eigen::Matrix3Xd stretched = c;
  stretched.row(0) *= 1.3;
  EXPECT_GT((ComputeDescriptor(c, index) - ComputeDescriptor(stretched, index)).cwiseAbs().maxCoeff(), 0.05);
}

TEST(Descriptor, IndexRespectsItsRulesAndIsDeterministic) {
  const DescriptorIndex index = SampleDescriptorIndex(5, 2000, 7);
  ASSERT_EQ(index.size(), 2000u);
  for (const auto& [a, b, c, d] : index) {
    EXPECT_NE(a, b);
    EXPECT_NE(c, d);
    EXPECT_FALSE(std::minmax(a, b) == std::minmax(c, d));
    for (int v : {a, b, c, d}) EXPECT_TRUE(v >= 0 && v < 5);
  }
  EXPECT_EQ(index, SampleDescriptorIndex(5, 2000, 7));
  EXPECT_THROW(SampleDescriptorIndex(2, 10, 0), std::invalid_argument);
}

TEST(Descriptor, GradientMatchesCentralDifferences) {
  Eigen::Matrix3Xd c = BaseCenters().leftCols(10);
  const DescriptorIndex index = SampleDescriptorIndex(10, 200, 2);
  const Eigen::VectorXd w = Eigen::VectorXd::Random(200);
  const Eigen::Matrix3Xd g = DescriptorGradient(c, index, w);
  const double h = 1e-6;
  for (int i = 0; i < 10; ++i)
    for (int a = 0; a < 3; ++a) {
      Eigen::Matrix3Xd plus = c, minus = c;
      plus(a, i) += h;
      minus(a, i) -= h;
      const double numeric = (w.dot(ComputeDescriptor(plus, index)) - w.dot(ComputeDescriptor(minus, index))) / (2 * h);
      EXPECT_NEAR(g(a, i), numeric, 1e-6 * (1 + std::abs(numeric)));
    }
}

TEST(Primitives, CentresAreLabelMeansAndDustIsDropped) {
  Eigen::Matrix3Xd points(3, 10);
  std::vector<int> labels;
  for (int i = 0; i < 10; ++i) {
    points.col(i) = Eigen::Vector3d(i, 2 * i, -i);
    labels.push_back(i < 8 ? i % 4 : kDustLabel);
  }
  PrimitiveOptions options;
  options.min_points_per_label = 2;
  options.min_points = 5;
  const PrimitivesOrReason result = CentralizePrimitives(points, labels, options);
  ASSERT_TRUE(result.primitives) << result.reason;
  EXPECT_EQ(result.primitives->labels, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(result.primitives->counts, (std::vector<int>{2, 2, 2, 2}));
  EXPECT_EQ(result.primitives->num_points, 8);
  EXPECT_TRUE(result.primitives->centers.col(1).isApprox(Eigen::Vector3d(3, 6, -3)));  // points 1 and 5

  options.min_labels = 5;
  EXPECT_THAT(CentralizePrimitives(points, labels, options).reason, HasSubstr("fewer than min_labels 5"));
  options.min_labels = 4;
  options.min_points = 9;
  EXPECT_THAT(CentralizePrimitives(points, labels, options).reason, HasSubstr("8 labelled points"));
  EXPECT_THROW(CentralizePrimitives(points, std::vector<int>(3, 0), options), std::invalid_argument);
}

TEST(Primitives, ConfidencesWeightCentresAndLowOnesAreDropped) {
  // Label 0: points at x = 0 (confidence 0.9) and x = 1 (0.3); label 1:
  // x = 10 and x = 12, one of them below min_confidence.
  Eigen::Matrix3Xd points = Eigen::Matrix3Xd::Zero(3, 8);
  const std::vector<double> x = {0, 0, 1, 1, 10, 10, 12, 12};
  for (int i = 0; i < 8; ++i) points(0, i) = x[static_cast<size_t>(i)];
  const std::vector<int> labels = {0, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<float> confidences = {0.9f, 0.9f, 0.3f, 0.3f, 0.8f, 0.8f, 0.05f, 0.05f};
  PrimitiveOptions options;
  options.min_points_per_label = 2;
  options.min_labels = 3;
  options.min_points = 4;
  options.min_confidence = 0.1;
  // Only two labels: no answer; with a third, centres are weighted means.
  EXPECT_FALSE(CentralizePrimitives(points, labels, options, confidences).primitives);
  Eigen::Matrix3Xd more(3, 10);
  more << points, Eigen::Matrix<double, 3, 2>::Constant(5.0);
  std::vector<int> more_labels = labels;
  more_labels.insert(more_labels.end(), {2, 2});
  std::vector<float> more_confidences = confidences;
  more_confidences.insert(more_confidences.end(), {1.0f, 1.0f});
  const PrimitivesOrReason result = CentralizePrimitives(more, more_labels, options, more_confidences);
  ASSERT_TRUE(result.primitives) << result.reason;
  const double w_near = 0.9f, w_far = 0.3f;  // the float confidences as doubles
  EXPECT_NEAR(result.primitives->centers(0, 0), w_far / (w_near + w_far), 1e-12);
  EXPECT_NEAR(result.primitives->centers(0, 1), 10.0, 1e-12);  // x = 12 dropped
  EXPECT_EQ(result.primitives->counts, (std::vector<int>{4, 2, 2}));
  EXPECT_THROW(CentralizePrimitives(more, more_labels, options, {0.5f}), std::invalid_argument);
}

TEST(Primitives, OutliersFarFromTheirLabelsMedianAreLeftOut) {
  // Label 0 has 9 points near the origin and one wrongly labelled point on
  // the other side of the object (x = 1); label 1 sits at x = 1.
  Eigen::Matrix3Xd points = Eigen::Matrix3Xd::Zero(3, 25);
  std::vector<int> labels(25, 0);
  for (int i = 0; i < 9; ++i) points(1, i) = 0.01 * (i - 4);
  points(0, 9) = 1.0;
  for (int i = 10; i < 20; ++i) {
    points(0, i) = 1.0;
    labels[static_cast<size_t>(i)] = 1;
  }
  for (int i = 20; i < 25; ++i) {
    points(2, i) = 0.5;
    labels[static_cast<size_t>(i)] = 2;
  }
  PrimitiveOptions options;
  options.min_labels = 3;
  options.min_points = 10;
  const PrimitivesOrReason plain = CentralizePrimitives(points, labels, options);
  ASSERT_TRUE(plain.primitives);
  EXPECT_NEAR(plain.primitives->centers(0, 0), 0.1, 1e-12);  // pulled by the outlier
  options.outlier_radius_relative = 0.25;
  const PrimitivesOrReason robust = CentralizePrimitives(points, labels, options);
  ASSERT_TRUE(robust.primitives);
  EXPECT_NEAR(robust.primitives->centers(0, 0), 0.0, 1e-12);
  EXPECT_EQ(robust.primitives->counts, (std::vector<int>{9, 10, 5}));
  EXPECT_EQ(robust.primitives->num_points, 24);
}

TEST(ShapeFromPrimitives, RecoversTheLatentOfAStretchedShape) {
  const SphereDecoder decoder = StretchDecoder();
  LatentCode truth(2);
  truth << 0.6, -0.3;
  // Observed: every fourth... all centres, under a similarity.
  const Sim3d camera_from_object(0.23, testing::RandomRotation(11), Eigen::Vector3d(0.05, 0.02, 0.7));
  ObservedPrimitives observed;
  const Eigen::Matrix3Xd canonical = Centers(decoder, truth);
  observed.centers.resize(3, kSpheres);
  for (int i = 0; i < kSpheres; ++i) {
    observed.labels.push_back(i);
    observed.counts.push_back(10);
    observed.centers.col(i) = camera_from_object * Eigen::Vector3d(canonical.col(i));
  }
  DescriptorShapeOptions options;
  options.iterations = 300;
  options.relative_tolerance = 0;
  options.latent_weight = 0;
  const DescriptorShapeResult fit = FitLatentToPrimitives(decoder, observed, options);
  EXPECT_LT(fit.summary.final_loss, 0.02 * fit.summary.initial_loss);
  EXPECT_NEAR(fit.z(0), truth(0), 0.02);
  EXPECT_NEAR(fit.z(1), truth(1), 0.02);
  EXPECT_EQ(fit.summary.stop_reason, "iterations");
}

// Observed centres of `truth` under a similarity, with the labels of
// `misplaced` moved to random places (flipped or background labels).
ObservedPrimitives ObservedWithOutliers(const SphereDecoder& decoder, const LatentCode& truth,
                                        const std::vector<int>& misplaced) {
  const Sim3d camera_from_object(0.23, testing::RandomRotation(11), Eigen::Vector3d(0.05, 0.02, 0.7));
  const Eigen::Matrix3Xd canonical = Centers(decoder, truth);
  ObservedPrimitives observed;
  observed.centers.resize(3, kSpheres);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> uniform(-0.3, 0.3);
  for (int i = 0; i < kSpheres; ++i) {
    observed.labels.push_back(i);
    observed.counts.push_back(10);
    Eigen::Vector3d c = canonical.col(i);
    if (std::find(misplaced.begin(), misplaced.end(), i) != misplaced.end()) {
      c = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
    }
    observed.centers.col(i) = camera_from_object * c;
  }
  return observed;
}

TEST(ShapeFromPrimitives, DescriptorRansacIgnoresMisplacedPrimitives) {
  const SphereDecoder decoder = StretchDecoder();
  LatentCode truth(2);
  truth << 0.6, -0.3;
  const ObservedPrimitives observed = ObservedWithOutliers(decoder, truth, {3, 11, 19, 30, 42});
  DescriptorShapeOptions options;
  options.iterations = 300;
  options.learning_rate = 0.02;
  options.relative_tolerance = 0;
  options.latent_weight = 0;
  const DescriptorShapeResult plain = FitLatentToPrimitives(decoder, observed, options);
  options.ransac_hypotheses = 16;
  options.ransac_label_fraction = 0.25;
  const DescriptorShapeResult ransac = FitLatentToPrimitives(decoder, observed, options);
  const double plain_error = (plain.z - truth).norm(), ransac_error = (ransac.z - truth).norm();
  EXPECT_GT(plain_error, 0.05);
  EXPECT_LT(ransac_error, 0.02);
  // The winner's inliers: the descriptors that avoid the 5 misplaced labels
  // ((43/48)^4 of them) and few others.
  const double clean_share = std::pow(43.0 / 48.0, 4);
  EXPECT_NEAR(ransac.summary.ransac_inliers / 1000.0, clean_share, 0.08);
  EXPECT_GT(ransac.summary.ransac_total_iterations, 16 * 300);
}

TEST(ShapeFromPrimitives, OptionErrorsNameTheField) {
  const SphereDecoder decoder = StretchDecoder();
  const ObservedPrimitives observed = ObservedWithOutliers(decoder, LatentCode::Zero(2), {});
  auto expect_error = [&](const DescriptorShapeOptions& options, const std::string& field) {
    try {
      FitLatentToPrimitives(decoder, observed, options);
      FAIL() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(field));
    }
  };
  DescriptorShapeOptions o;
  o.ransac_hypotheses = -1;
  expect_error(o, "ransac_hypotheses");
  o = {};
  o.ransac_label_fraction = 0;
  expect_error(o, "ransac_label_fraction");
  o = {};
  o.ransac_inlier_threshold = 0;
  expect_error(o, "ransac_inlier_threshold");
  o = {};
  o.num_descriptors = 5;
  expect_error(o, "num_descriptors");
}

TEST(ObjectEstimator, MeanOrRandomShapeNeedsTheModel) {
  const SphereDecoder decoder = StretchDecoder();
  const auto spheres = decoder.Spheres(LatentCode::Zero(2));
  Eigen::Matrix3Xd points(3, kSpheres * 10);
  std::vector<int> labels;
  for (int i = 0; i < kSpheres * 10; ++i) {
    points.col(i) = spheres[static_cast<size_t>(i % kSpheres)].center.cast<double>();
    labels.push_back(i % kSpheres);
  }
  ObjectEstimateOptions options;
  options.decode_mesh = false;
  for (ShapeSource source : {ShapeSource::kMean, ShapeSource::kRandom}) {
    options.shape_source = source;
    try {
      EstimateObject(Category::kBowl, decoder, nullptr, points, labels, options);
      FAIL() << "no model accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("needs the model"));
    }
  }
}

TEST(ObjectEstimator, RecoversPoseAndSizeFromOracleLabels) {
  const SphereDecoder decoder = StretchDecoder();
  LatentCode truth(2);
  truth << 0.4, 0.2;
  const auto spheres = decoder.Spheres(truth);
  const Sim3d camera_from_object(0.31, testing::RandomRotation(4), Eigen::Vector3d(-0.1, 0.05, 0.9));
  // Points around each sphere centre (the object's), plus background.
  std::mt19937_64 rng(8);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Eigen::Vector3d> pts;
  std::vector<char> on_object;
  for (const Sphere& s : spheres) {
    for (int j = 0; j < 20; ++j) {
      const Eigen::Vector3d p = s.center.cast<double>() + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      pts.push_back(camera_from_object * p);
      on_object.push_back(1);
    }
  }
  for (int j = 0; j < 200; ++j) {
    pts.push_back(Eigen::Vector3d(noise(rng), noise(rng), 1.5 + noise(rng)));
    on_object.push_back(0);
  }
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) points.col(static_cast<Eigen::Index>(i)) = pts[i];
  const std::vector<int> labels = OracleLabels(points, on_object, camera_from_object, spheres);
  int dust = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (!on_object[i]) EXPECT_EQ(labels[i], kDustLabel);
    dust += labels[i] == kDustLabel;
  }
  EXPECT_EQ(dust, 200);
  // Flipping changes exactly the share asked for, each to another primitive;
  // dust likewise.
  OracleLabelOptions noisy;
  noisy.flip_fraction = 0.1;
  noisy.dust_fraction = 0.2;
  const std::vector<int> noisy_labels = OracleLabels(points, on_object, camera_from_object, spheres, noisy);
  int flipped = 0, dusted = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (!on_object[i]) continue;
    dusted += noisy_labels[i] == kDustLabel;
    flipped += noisy_labels[i] != kDustLabel && noisy_labels[i] != labels[i];
  }
  EXPECT_EQ(flipped, static_cast<int>(std::lround(0.1 * kSpheres * 20)));
  EXPECT_EQ(dusted, static_cast<int>(std::lround(0.2 * kSpheres * 20)));

  ObjectEstimateOptions options;
  options.shape.iterations = 300;
  options.decode_mesh = false;
  const ObjectEstimateOrReason result = EstimateObject(Category::kMug, decoder, nullptr, points, labels, options);
  ASSERT_TRUE(result.estimate) << result.reason;
  const ObjectEstimate& e = *result.estimate;
  EXPECT_EQ(e.category, Category::kMug);
  EXPECT_EQ(e.primitives.labels.size(), static_cast<size_t>(kSpheres));
  EXPECT_NEAR(e.z(0), truth(0), 0.05);
  EXPECT_NEAR(e.z(1), truth(1), 0.05);
  EXPECT_GT(e.score, 0.9);
  const Eigen::Matrix3d dR = e.camera_from_object.RotationMatrix().transpose() * camera_from_object.RotationMatrix();
  EXPECT_LT(Eigen::AngleAxisd(dR).angle() * 180 / M_PI, 2.0);
  EXPECT_LT((e.camera_from_object.translation - camera_from_object.translation).norm(), 0.005);
  EXPECT_NEAR(e.camera_from_object.scale, camera_from_object.scale, 0.02 * camera_from_object.scale);
  // Size from the spheres: the stretched ellipsoid's extents plus radii.
  const Eigen::Matrix3Xd c = Centers(decoder, truth);
  const Eigen::Vector3d extent = (c.rowwise().maxCoeff() - c.rowwise().minCoeff()).array() + 0.04;
  EXPECT_LT((e.size - extent).cwiseAbs().maxCoeff(), 0.05);
}

TEST(ObjectEstimator, TooFewPrimitivesIsANoAnswerWithTheReason) {
  const SphereDecoder decoder = StretchDecoder();
  const Eigen::Matrix3Xd points = Eigen::Matrix3Xd::Random(3, 40);
  std::vector<int> labels(40, kDustLabel);
  for (int i = 0; i < 40; ++i) labels[static_cast<size_t>(i)] = i % 3;  // three labels only
  const ObjectEstimateOrReason result = EstimateObject(Category::kCan, decoder, nullptr, points, labels);
  EXPECT_FALSE(result.estimate);
  EXPECT_THAT(result.reason, HasSubstr("fewer than min_labels 4"));
}

}  // namespace
}  // namespace gcasp
