#include "gcasp/synth/shape_library.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/progress.h"
#include "gcasp/mesh/mesh_io.h"

namespace gcasp {
namespace fs = std::filesystem;

void ShapeLibraryOptions::Check() const {
  if (output_dir.empty()) throw std::invalid_argument("ShapeLibraryOptions.output_dir is empty");
  if (categories.empty()) throw std::invalid_argument("ShapeLibraryOptions.categories is empty");
  if (count_per_category < 1) throw std::invalid_argument("ShapeLibraryOptions.count_per_category must be >= 1");
  mesh.Check();
  sdf.Check();
}

std::string ShapeModelId(Category category, const std::string& variant, uint64_t seed) {
  return std::string(Name(category)) + "-" + variant + "-" + std::to_string(seed);
}

std::vector<ShapeRecord> GenerateShapeLibrary(const ShapeLibraryOptions& options) {
  options.Check();
  std::vector<ShapeRecord> records;
  Progress progress("shapes", options.categories.size() * options.count_per_category);
  for (Category category : options.categories) {
    for (int i = 0; i < options.count_per_category; ++i) {
      const uint64_t seed = options.first_seed + static_cast<uint64_t>(i);
      ShapeRecord record;
      record.category = category;
      record.seed = seed;
      try {
        const ProceduralShape shape = GenerateShape(category, seed);
        record.variant = shape.variant;
        record.model_id = ShapeModelId(category, shape.variant, seed);
        const fs::path dir = options.output_dir / std::string(Info(category).shapenet_synset) / record.model_id;
        const fs::path params_path = dir / "params.json";
        const bool done = fs::exists(params_path) && fs::exists(dir / "model.obj") &&
                          (!options.write_sdf_samples || fs::exists(dir / "sdf_samples.bin"));
        if (done) {
          const auto params = ReadJsonFile(params_path);
          record.metric_diagonal_m = params.at("metric_diagonal_m").get<double>();
          record.num_faces = params.at("num_faces").get<int>();
          record.check.manifold = record.check.closed = record.check.outward = params.at("watertight").get<bool>();
          records.push_back(record);
          progress.Advance(1, record.model_id + " (kept)");
          continue;
        }
        const CanonicalShape canonical = MeshShape(shape, options.mesh);
        record.metric_diagonal_m = canonical.normalization.box_diagonal;
        record.num_faces = canonical.mesh.NumFaces();
        if (options.check_meshes) {
          record.check = CheckMesh(canonical.mesh);
          if (!record.check.Watertight()) {
            throw std::runtime_error("mesh is not watertight: " + record.check.Summary());
          }
        }
        WriteMeshObj(dir / "model.obj", canonical.mesh);
        if (options.write_sdf_samples) {
          SdfSamplingOptions sdf = options.sdf;
          sdf.seed = options.sdf.seed ^ (seed * 0x9E3779B97F4A7C15ull + Id(category));
          WriteSdfSamples(dir / "sdf_samples.bin", SampleSdf(canonical.mesh, sdf));
        }
        nlohmann::json params = {{"category", std::string(Name(category))},
                                 {"variant", shape.variant},
                                 {"seed", seed},
                                 {"model_id", record.model_id},
                                 {"metric_diagonal_m", record.metric_diagonal_m},
                                 {"nocs_size",
                                  {canonical.normalization.nocs_size.x(), canonical.normalization.nocs_size.y(),
                                   canonical.normalization.nocs_size.z()}},
                                 {"num_faces", record.num_faces},
                                 {"watertight", !options.check_meshes || record.check.Watertight()},
                                 {"mesh_check", options.check_meshes ? record.check.Summary() : "not checked"},
                                 {"parameters", nlohmann::json::object()}};
        for (const ShapeParameter& p : shape.parameters) params["parameters"][p.name] = p.value;
        WriteTextAtomically(params_path, params.dump(2) + "\n");
      } catch (const std::exception& e) {
        record.error = e.what();
        LOG(ERROR) << Name(category) << " seed " << seed << ": " << e.what();
      }
      records.push_back(record);
      progress.Advance(1, record.model_id);
    }
  }
  nlohmann::json index = nlohmann::json::array();
  for (const ShapeRecord& r : records) {
    nlohmann::json entry = {{"category", std::string(Name(r.category))},
                            {"model_id", r.model_id},
                            {"variant", r.variant},
                            {"seed", r.seed},
                            {"metric_diagonal_m", r.metric_diagonal_m}};
    if (!r.error.empty()) entry["error"] = r.error;
    index.push_back(entry);
  }
  WriteTextAtomically(options.output_dir / "index.json", index.dump(1) + "\n");
  return records;
}

}  // namespace gcasp
