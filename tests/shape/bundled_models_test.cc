// The trained models committed under assets/models/shape: they load (the
// manifest, version, sha256 and tensor shapes are checked) and decode
// plausible shapes of their category.
#include <filesystem>

#include <gtest/gtest.h>

#include "gcasp/mesh/mesh_check.h"
#include "gcasp/shape/shape_mesh.h"
#include "gcasp/shape/shape_model.h"

#ifndef GCASP_SOURCE_DIR
#error "GCASP_SOURCE_DIR must be defined"
#endif

namespace gcasp {
namespace {

class BundledModel : public ::testing::TestWithParam<Category> {};

TEST_P(BundledModel, LoadsAndDecodesAWatertightNocsShape) {
  const std::filesystem::path dir =
      ShapeModelDir(std::filesystem::path(GCASP_SOURCE_DIR) / "assets/models/shape", GetParam());
  ASSERT_TRUE(std::filesystem::exists(dir / "manifest.json")) << dir << " has no model";
  const ShapeModel model = ShapeModel::Load(dir);
  EXPECT_EQ(model.category(), GetParam());
  EXPECT_EQ(model.architecture(), ShapeModelArchitecture());
  EXPECT_GE(model.training_shape_ids().size(), 150u);
  EXPECT_FALSE(model.provenance().training_command.empty());
  for (const LatentCode& z : {model.LatentMean(), model.TrainingLatent(0)}) {
    const LatentMeshResult mesh = ExtractLatentMesh(model, z);
    ASSERT_FALSE(mesh.mesh.Empty());
    const MeshCheck check = CheckMesh(mesh.mesh);
    EXPECT_TRUE(check.manifold && check.closed && check.outward) << check.Summary();
    // The NOCS frame: centred box of diagonal ~1.
    const Eigen::AlignedBox3d box = mesh.mesh.Bounds();
    EXPECT_NEAR(box.diagonal().norm(), 1.0, 0.1);
    EXPECT_LT(box.center().norm(), 0.06);
  }
  EXPECT_EQ(model.Spheres(model.Zero()).size(), 256u);
}

INSTANTIATE_TEST_SUITE_P(Categories, BundledModel,
                         ::testing::Values(Category::kBottle, Category::kBowl, Category::kCamera, Category::kCan,
                                           Category::kLaptop, Category::kMug),
                         [](const auto& info) { return std::string(Name(info.param)); });

}  // namespace
}  // namespace gcasp
