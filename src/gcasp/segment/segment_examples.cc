#include "gcasp/segment/segment_examples.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/segment/primitive_labels.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'G', 'C', 'S', 'E', 'G', '0', '0', '2'};
// The version before up directions, refused with its reason.
constexpr char kMagicWithoutUp[8] = {'G', 'C', 'S', 'E', 'G', '0', '0', '1'};

template <typename T>
void Put(FileSink& out, const T& value) {
  out.Write(&value, sizeof(T));
}

void PutString(FileSink& out, const std::string& text) {
  Put(out, static_cast<uint32_t>(text.size()));
  out.Write(text);
}

class Reader {
 public:
  explicit Reader(const fs::path& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw std::runtime_error(path.string() + ": cannot open");
  }
  void Bytes(void* data, size_t size) {
    in_.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
    if (static_cast<size_t>(in_.gcount()) != size) Fail("truncated");
  }
  template <typename T>
  T Get() {
    T value;
    Bytes(&value, sizeof(T));
    return value;
  }
  std::string GetString(uint32_t max_size) {
    const auto size = Get<uint32_t>();
    if (size > max_size) Fail("a string of " + std::to_string(size) + " bytes");
    std::string text(size, '\0');
    Bytes(text.data(), size);
    return text;
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(path_.string() + ": not a segmentation examples file (" + what + ")");
  }

 private:
  fs::path path_;
  std::ifstream in_;
};

}  // namespace

void WriteSegmentExamples(const fs::path& path, const SegmentExamples& examples) {
  nlohmann::json shape_models = nlohmann::json::object();
  for (const auto& [category, sha] : examples.shape_models_sha256) shape_models[std::string(Name(category))] = sha;
  const nlohmann::json header = {{"yaw_steps", examples.yaw_steps},
                                 {"num_primitives", examples.num_primitives},
                                 {"shape_models_sha256", shape_models},
                                 {"data_command", examples.data_command},
                                 {"count", examples.examples.size()}};
  WriteAtomically(path, [&](const fs::path& temporary) {
    FileSink out(temporary, path);
    out.Write(kMagic, sizeof(kMagic));
    PutString(out, header.dump());
    for (const SegmentExample& e : examples.examples) {
      if (e.labels.rows() != examples.yaw_steps || e.labels.cols() != e.points_in_camera.cols()) {
        throw std::invalid_argument("WriteSegmentExamples: " + e.frame + " instance " + std::to_string(e.instance_id) +
                                    ": labels are not yaw_steps x points");
      }
      PutString(out, e.frame);
      Put(out, static_cast<int32_t>(e.instance_id));
      Put(out, static_cast<uint8_t>(Id(e.category)));
      Put(out, static_cast<uint8_t>(e.symmetric));
      Put(out, static_cast<uint32_t>(e.points_in_camera.cols()));
      out.Write(e.points_in_camera.data(), sizeof(float) * e.points_in_camera.size());
      out.Write(e.labels.data(), sizeof(int16_t) * e.labels.size());
      Put(out, static_cast<uint8_t>(e.up_in_camera.has_value()));
      if (e.up_in_camera) out.Write(e.up_in_camera->data(), sizeof(float) * 3);
    }
    out.Close();
  });
}

SegmentExamples ReadSegmentExamples(const fs::path& path) {
  Reader in(path);
  char magic[sizeof(kMagic)];
  in.Bytes(magic, sizeof(magic));
  if (std::memcmp(magic, kMagicWithoutUp, sizeof(kMagic)) == 0) {
    in.Fail("GCSEG001, made before examples had up directions; make it again with `gcasp segment examples`");
  }
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) in.Fail("no GCSEG002 header");
  SegmentExamples out;
  size_t count = 0;
  try {
    const nlohmann::json header = nlohmann::json::parse(in.GetString(1 << 20));
    out.yaw_steps = header.at("yaw_steps").get<int>();
    out.num_primitives = header.at("num_primitives").get<int>();
    out.data_command = header.at("data_command").get<std::string>();
    for (const auto& [name, sha] : header.at("shape_models_sha256").items()) {
      out.shape_models_sha256[ParseCategory(name)] = sha.get<std::string>();
    }
    count = header.at("count").get<size_t>();
  } catch (const std::exception& e) {
    in.Fail(std::string("bad header: ") + e.what());
  }
  if (out.yaw_steps < 1 || out.yaw_steps > 360 || out.num_primitives < 1 || out.num_primitives > 32767) {
    in.Fail("yaw_steps or num_primitives out of range");
  }
  out.examples.reserve(std::min<size_t>(count, 1 << 20));
  for (size_t i = 0; i < count; ++i) {
    SegmentExample e;
    e.frame = in.GetString(4096);
    e.instance_id = in.Get<int32_t>();
    const auto category = CategoryFromId(in.Get<uint8_t>());
    if (!category) in.Fail("example " + std::to_string(i) + " has an unknown category id");
    e.category = *category;
    e.symmetric = in.Get<uint8_t>() != 0;
    const auto n = in.Get<uint32_t>();
    if (n == 0 || n > (1u << 24)) in.Fail("example " + std::to_string(i) + " has " + std::to_string(n) + " points");
    e.points_in_camera.resize(3, n);
    in.Bytes(e.points_in_camera.data(), sizeof(float) * e.points_in_camera.size());
    e.labels.resize(out.yaw_steps, n);
    in.Bytes(e.labels.data(), sizeof(int16_t) * e.labels.size());
    if (e.labels.minCoeff() < kDustLabel || e.labels.maxCoeff() >= out.num_primitives) {
      in.Fail("example " + std::to_string(i) + " has labels out of range");
    }
    if (in.Get<uint8_t>() != 0) {
      Eigen::Vector3f up;
      in.Bytes(up.data(), sizeof(float) * 3);
      if (!up.allFinite() || std::abs(up.norm() - 1.0f) > 1e-3f) {
        in.Fail("example " + std::to_string(i) + " has an up direction that is not a unit vector");
      }
      e.up_in_camera = up;
    }
    out.examples.push_back(std::move(e));
  }
  return out;
}

}  // namespace gcasp
