// gcasp model upgrade (segment/model_upgrade.h): version-1 model folders (libtorch weights.pt) become version 2
// with the same tensors, the segmentation network keeps naming its shape models, a second run changes nothing,
// and a folder whose archive is not the manifest's is refused and left as it was.
#include "gcasp/segment/model_upgrade.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/core/tensor_file.h"
#include "gcasp/segment/segmentation_model.h"
#include "gcasp/shape/shape_model.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Rewrites a model folder as gcasp wrote it before version 2: its tensors in a libtorch archive (with an int64
// BatchNorm step counter, as networks with BatchNorm had) and a version-1 manifest naming it. Returns the
// archive's sha256.
std::string MakeVersion1(const fs::path& dir, const std::map<std::string, std::string>& shape_sha = {}) {
  torch::serialize::OutputArchive archive;
  for (const StoredTensor& t : ReadTensorFile(dir / "weights.safetensors").tensors) {
    archive.write(t.name, torch::tensor(t.values).view(t.shape));
  }
  archive.write("norm.num_batches_tracked", torch::tensor(int64_t{7}));
  archive.save_to((dir / "weights.pt").string());
  fs::remove(dir / "weights.safetensors");
  nlohmann::json manifest = nlohmann::json::parse(ReadTextFile(dir / "manifest.json"));
  const std::string sha = Sha256OfFile(dir / "weights.pt");
  manifest["version"] = 1;
  manifest["weights"] = {{"file", "weights.pt"}, {"sha256", sha}};
  for (const auto& [category, old_sha] : shape_sha) manifest["shape_models_sha256"][category] = old_sha;
  WriteTextAtomically(dir / "manifest.json", manifest.dump(2) + "\n");
  return sha;
}

ShapeModelArchitecture TinyShapeArchitecture() {
  ShapeModelArchitecture a;
  a.latent_dim = 4;
  a.num_spheres = 64;
  a.fine_depth = 2;
  a.fine_width = 16;
  a.coarse_depth = 1;
  a.coarse_width = 16;
  return a;
}

TEST(ModelUpgrade, Version1FoldersBecomeVersion2WithTheSameTensors) {
  const fs::path root = testing::MakeTempDir("model_upgrade");
  const ShapeModel shape(Category::kBottle, TinyShapeArchitecture(), {"a", "b"}, 3);
  shape.Save(root / "shape" / "bottle", {});
  SegmentationArchitecture seg_arch;
  seg_arch.num_points = 64;
  seg_arch.num_primitives = 8;
  seg_arch.width = 8;
  const SegmentationModel seg(seg_arch, 4);
  seg.Save(root / "segment", {});
  const std::string old_shape_sha = MakeVersion1(root / "shape" / "bottle");
  const std::string old_seg_sha = MakeVersion1(root / "segment", {{"bottle", old_shape_sha}});
  EXPECT_THAT([&] { ShapeModel::Load(root / "shape" / "bottle"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr(
                  "version 1 (libtorch weights): `gcasp model upgrade --models " + (root / "shape").string())));

  const ModelUpgradeSummary summary = UpgradeModelFolders(root);
  ASSERT_EQ(summary.upgraded.size(), 2u);
  EXPECT_EQ(summary.upgraded[0].dir, root / "shape" / "bottle");  // shape models first
  EXPECT_EQ(summary.upgraded[0].old_sha256, old_shape_sha);
  EXPECT_EQ(summary.upgraded[1].old_sha256, old_seg_sha);
  const ShapeModel upgraded = ShapeModel::Load(root / "shape" / "bottle");
  const Eigen::Matrix3Xf points = Eigen::Matrix3Xf::Random(3, 50);
  EXPECT_EQ(upgraded.Sdf(upgraded.TrainingLatent(1), points), shape.Sdf(shape.TrainingLatent(1), points));
  EXPECT_EQ(upgraded.provenance().weights_sha256, summary.upgraded[0].new_sha256);
  // Saving the same model today writes the same bytes as the upgrade did.
  shape.Save(root / "saved", {});
  EXPECT_EQ(Sha256OfFile(root / "saved" / "weights.safetensors"), summary.upgraded[0].new_sha256);
  const SegmentationModel upgraded_seg = SegmentationModel::Load(root / "segment");
  EXPECT_EQ(upgraded_seg.provenance().shape_models_sha256.at(Category::kBottle), summary.upgraded[0].new_sha256);
  const Eigen::Matrix3Xd cloud = Eigen::Matrix3Xd::Random(3, 80) * 0.1 + Eigen::Vector3d(0, 0, 1).replicate(1, 80);
  EXPECT_EQ(upgraded_seg.Segment(Category::kBottle, cloud).labels, seg.Segment(Category::kBottle, cloud).labels);
  EXPECT_FALSE(fs::exists(root / "shape" / "bottle" / "weights.pt"));
  const nlohmann::json manifest = nlohmann::json::parse(ReadTextFile(root / "segment" / "manifest.json"));
  EXPECT_EQ(manifest["weights"]["converted_from_sha256"], old_seg_sha);
  EXPECT_THAT(manifest["training"]["notes"].get<std::string>(), HasSubstr("by `gcasp model upgrade`"));

  const ModelUpgradeSummary again = UpgradeModelFolders(root);
  EXPECT_TRUE(again.upgraded.empty());
  EXPECT_EQ(again.current.size(), 3u);  // saved/ too
  fs::remove_all(root);
}

TEST(ModelUpgrade, AnArchiveThatIsNotTheManifestsIsRefusedAndLeftAsItWas) {
  const fs::path root = testing::MakeTempDir("model_upgrade_bad");
  ShapeModel(Category::kCan, TinyShapeArchitecture(), {"a"}, 1).Save(root / "can", {});
  MakeVersion1(root / "can");
  { std::ofstream(root / "can" / "weights.pt", std::ios::app | std::ios::binary) << 'x'; }
  const std::string before = ReadTextFile(root / "can" / "manifest.json");
  EXPECT_THAT([&] { UpgradeModelFolders(root); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr((root / "can" / "weights.pt").string() + ": sha256 differs from the manifest's")));
  EXPECT_EQ(ReadTextFile(root / "can" / "manifest.json"), before);
  EXPECT_FALSE(fs::exists(root / "can" / "weights.safetensors"));
  WriteTextAtomically(root / "other" / "manifest.json", R"({"format": "something-else"})");
  EXPECT_THAT([&] { UpgradeModelFolders(root / "other"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("not a gcasp model manifest")));
  fs::remove_all(root);
}

}  // namespace
}  // namespace gcasp
