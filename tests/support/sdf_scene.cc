#include "support/sdf_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gcasp/core/file_util.h"

namespace gcasp::testing {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;

double Length2(double x, double y) { return std::sqrt(x * x + y * y); }

Sdf YCylinder(double radius, double y0, double y1) {
  return Cylinder(Eigen::Vector3d(0.0, y0, 0.0), Eigen::Vector3d::UnitY(), radius, y1 - y0);
}

}  // namespace

// The cylinders and blends are the data engine's primitives (synth/sdf_primitives.h).
Sdf CappedCylinderSdf(double radius, double height) { return YCylinder(radius, 0.0, height); }

Sdf BottleSdf(double body_radius, double body_height, double neck_radius, double neck_height) {
  return SmoothUnion(YCylinder(body_radius, 0.0, body_height), YCylinder(neck_radius, 0.0, body_height + neck_height),
                     0.02);
}

Sdf BowlSdf(double radius, double thickness) {
  return [=](const Eigen::Vector3d& p) {
    const Eigen::Vector3d centre(0.0, radius + 0.5 * thickness, 0.0);
    const double shell = std::abs((p - centre).norm() - radius) - 0.5 * thickness;
    return std::max(shell, p.y() - centre.y());
  };
}

Sdf MugSdf(double radius, double height, double wall, double handle_radius, double handle_thickness) {
  const Sdf outer_sdf = YCylinder(radius, 0.0, height);
  const Sdf inner_sdf = YCylinder(radius - wall, wall, height + 1.0);
  return [=](const Eigen::Vector3d& p) {
    const double outer = outer_sdf(p);
    const double body = std::max(outer, -inner_sdf(p));
    // Handle: a torus in the xy plane beside the body, outside it only.
    const double qx = Length2(p.x() - radius, p.y() - 0.5 * height) - handle_radius;
    const double torus = Length2(qx, p.z()) - handle_thickness;
    return std::min(body, std::max(torus, -outer));
  };
}

double SdfScene::ObjectDistance(size_t k, const Eigen::Vector3d& point_in_world) const {
  const SceneObject& o = objects_[k];
  const Eigen::Vector3d p = o.world_from_object.Inverse() * point_in_world;
  return o.world_from_object.scale * o.sdf(p);
}

RenderedFrame SdfScene::Render(const Intrinsics& intrinsics, const Sim3d& camera_from_world, double table_half_extent,
                               double floor_below_m) const {
  const Sim3d world_from_camera = camera_from_world.Inverse();
  const Eigen::Matrix3d world_from_camera_rotation = world_from_camera.RotationMatrix();
  const Eigen::Vector3d origin = world_from_camera.translation;
  // Bounding spheres of the objects (sampled generously around their origin).
  struct Bound {
    Eigen::Vector3d centre;
    double radius;
  };
  std::vector<Bound> bounds;
  for (const SceneObject& o : objects_) {
    bounds.push_back({o.world_from_object * Eigen::Vector3d(0, 0.1, 0), 0.25 * o.world_from_object.scale});
  }
  RenderedFrame out;
  out.depth_m = cv::Mat(intrinsics.height, intrinsics.width, CV_32F, cv::Scalar(0));
  out.instance_ids = cv::Mat(intrinsics.height, intrinsics.width, CV_32S, cv::Scalar(-1));
  out.color = cv::Mat(intrinsics.height, intrinsics.width, CV_8UC3, cv::Scalar(40, 40, 48));
  const Eigen::Vector3d light = Eigen::Vector3d(0.3, 1.0, 0.4).normalized();
  for (int v = 0; v < intrinsics.height; ++v) {
    for (int u = 0; u < intrinsics.width; ++u) {
      const Eigen::Vector3d ray_in_camera = intrinsics.Unproject(u, v, 1.0).normalized();
      const Eigen::Vector3d dir = world_from_camera_rotation * ray_in_camera;
      double best_t = std::numeric_limits<double>::infinity();
      int best = -2;  // -1 table
      if (dir.y() < 0.0) {
        const double t = -origin.y() / dir.y();
        const Eigen::Vector3d hit = origin + t * dir;
        if (std::abs(hit.x()) < table_half_extent && std::abs(hit.z()) < table_half_extent) {
          best_t = t;
          best = -1;
        } else if (floor_below_m > 0.0) {
          best_t = -(origin.y() + floor_below_m) / dir.y();
          best = -1;
        }
      }
      for (size_t k = 0; k < objects_.size(); ++k) {
        const Eigen::Vector3d oc = origin - bounds[k].centre;
        const double b = oc.dot(dir);
        const double disc = b * b - (oc.squaredNorm() - bounds[k].radius * bounds[k].radius);
        if (disc < 0.0) continue;
        double t = std::max(0.0, -b - std::sqrt(disc));
        const double t_exit = -b + std::sqrt(disc);
        for (int step = 0; step < 256 && t < std::min(t_exit, best_t); ++step) {
          const double d = ObjectDistance(k, origin + t * dir);
          if (d < 1e-7) {
            best_t = t;
            best = static_cast<int>(k);
            break;
          }
          t += d;
        }
      }
      if (best == -2) continue;
      const Eigen::Vector3d hit = origin + best_t * dir;
      out.depth_m.at<float>(v, u) = static_cast<float>(best_t * ray_in_camera.z());
      Eigen::Vector3d albedo, normal;
      if (best == -1) {
        const bool checker =
            (static_cast<int>(std::floor(hit.x() / 0.1)) + static_cast<int>(std::floor(hit.z() / 0.1))) % 2 == 0;
        albedo = checker ? Eigen::Vector3d(0.62, 0.55, 0.45) : Eigen::Vector3d(0.55, 0.48, 0.40);
        normal = Eigen::Vector3d::UnitY();
      } else {
        out.instance_ids.at<int32_t>(v, u) = objects_[best].instance_id;
        albedo = objects_[best].color;
        constexpr double h = 1e-5;
        for (int a = 0; a < 3; ++a) {
          Eigen::Vector3d e = Eigen::Vector3d::Zero();
          e(a) = h;
          normal(a) = ObjectDistance(best, hit + e) - ObjectDistance(best, hit - e);
        }
        normal.normalize();
      }
      const double shade = 0.35 + 0.65 * std::max(0.0, normal.dot(light));
      const Eigen::Vector3d rgb = (255.0 * shade * albedo).cwiseMin(255.0);
      out.color.at<cv::Vec3b>(v, u) = cv::Vec3b(rgb.x(), rgb.y(), rgb.z());
    }
  }
  return out;
}

Sim3d LookAtTable(double distance, double elevation_deg, double azimuth_deg) {
  const double el = elevation_deg * M_PI / 180.0, az = azimuth_deg * M_PI / 180.0;
  const Eigen::Vector3d eye(distance * std::cos(el) * std::sin(az), distance * std::sin(el),
                            distance * std::cos(el) * std::cos(az));
  const Eigen::Vector3d target(0.0, 0.05, 0.0);
  // Camera axes in the world: z forward, x right, y down.
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d world_from_camera;
  world_from_camera << x, y, z;
  return Sim3d(1.0, world_from_camera, eye).Inverse();
}

SdfScene ExampleTabletop() {
  auto placed = [](double x, double z, double yaw_deg) {
    return Sim3d(1.0, Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitY())),
                 Eigen::Vector3d(x, 0.0, z));
  };
  SdfScene scene;
  scene.Add({1, Category::kCan, CappedCylinderSdf(0.033, 0.122), placed(0.12, 0.06, 0), {0.85, 0.2, 0.15}});
  scene.Add({2, Category::kBottle, BottleSdf(0.036, 0.15, 0.013, 0.08), placed(-0.12, -0.04, 0), {0.2, 0.5, 0.85}});
  scene.Add({3, Category::kBowl, BowlSdf(0.075, 0.006), placed(0.04, -0.17, 0), {0.9, 0.85, 0.7}});
  scene.Add({4, Category::kMug, MugSdf(0.042, 0.095, 0.005, 0.03, 0.007), placed(-0.06, 0.16, -30), {0.3, 0.75, 0.35}});
  return scene;
}

SdfScene TwoCansInContact(const Eigen::Vector3d& color_1, const Eigen::Vector3d& color_2) {
  SdfScene scene;
  const double r = 0.035;
  for (int k = 0; k < 2; ++k) {
    scene.Add({.instance_id = k + 1,
               .category = Category::kCan,
               .sdf = CappedCylinderSdf(r, 0.12),
               .world_from_object = Sim3d(1.0, Eigen::Matrix3d::Identity(), {(k == 0 ? -1.0 : 1.0) * r, 0, 0}),
               .color = k == 0 ? color_1 : color_2});
  }
  return scene;
}

RgbdFrame RenderTestFrame(const SdfScene& scene, const Sim3d& camera_from_world) {
  RgbdFrame f;
  f.name = "test";
  f.intrinsics = NocsRealIntrinsics();
  const RenderedFrame r = scene.Render(f.intrinsics, camera_from_world);
  f.depth_m = r.depth_m;
  f.instance_ids = r.instance_ids;
  f.color = r.color;
  for (const auto& o : scene.objects()) f.instances.push_back({.instance_id = o.instance_id, .category = o.category});
  return f;
}

void WriteExampleCapture(const std::filesystem::path& dir, const SdfScene& scene, const Intrinsics& intrinsics,
                         int num_frames) {
  nlohmann::json index = {{"intrinsics",
                           {{"width", intrinsics.width},
                            {"height", intrinsics.height},
                            {"fx", intrinsics.fx},
                            {"fy", intrinsics.fy},
                            {"cx", intrinsics.cx},
                            {"cy", intrinsics.cy}}},
                          {"depth_scale_m", 1.0 / kMillimetresPerMetre},
                          {"mask_background", 0},
                          {"frames", nlohmann::json::array()}};
  for (int i = 0; i < num_frames; ++i) {
    char name[16];
    std::snprintf(name, sizeof(name), "%04d", i);
    const Sim3d camera_from_world = LookAtTable(0.75, 40.0 + 8.0 * i, -25.0 + 25.0 * i);
    const RenderedFrame frame = scene.Render(intrinsics, camera_from_world);
    cv::Mat depth_mm;
    frame.depth_m.convertTo(depth_mm, CV_16U, kMillimetresPerMetre);
    cv::Mat mask;
    cv::Mat ids = frame.instance_ids.clone();
    ids.setTo(0, ids < 0);
    ids.convertTo(mask, CV_8U);
    cv::Mat bgr;
    cv::cvtColor(frame.color, bgr, cv::COLOR_RGB2BGR);
    const std::string stem = std::string(name) + ".png";
    WriteImageAtomically(dir / "color" / stem, bgr);
    WriteImageAtomically(dir / "depth" / stem, depth_mm);
    WriteImageAtomically(dir / "mask" / stem, mask);
    nlohmann::json f = {{"name", name},
                        {"color", "color/" + stem},
                        {"depth", "depth/" + stem},
                        {"mask", "mask/" + stem},
                        {"instances", nlohmann::json::array()}};
    // Where the camera stood: the table's frame is the capture's world.
    const Eigen::Matrix4d world_from_camera = camera_from_world.Inverse().ToMatrix();
    f["world_from_camera"] = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) {
      f["world_from_camera"].push_back(
          {world_from_camera(r, 0), world_from_camera(r, 1), world_from_camera(r, 2), world_from_camera(r, 3)});
    }
    for (const SceneObject& o : scene.objects()) {
      f["instances"].push_back({{"id", o.instance_id}, {"category", std::string(Name(o.category))}});
    }
    index["frames"].push_back(f);
  }
  WriteTextAtomically(dir / "capture.json", index.dump(2) + "\n");
}

}  // namespace gcasp::testing
