// JSON of the pipeline's summaries, shared by the files gcasp estimate and
// gcasp reconstruct write (internal to pipeline/).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "gcasp/refine/depth_refine.h"
#include "gcasp/refine/support_plane.h"

namespace gcasp {

// A 4x4 matrix as 4 rows of 4 numbers.
inline nlohmann::json MatrixJson(const Eigen::Matrix4d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

inline nlohmann::json VectorJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

inline nlohmann::json RefineSummaryJson(const DepthRefineSummary& s) {
  return {{"hypothesis", s.hypothesis},
          {"iterations", s.iterations},
          {"initial_cost", s.initial_cost},
          {"final_cost", s.final_cost},
          {"stop_reason", s.stop_reason},
          {"num_points", s.num_points},
          {"num_inliers", s.num_inliers},
          {"inlier_rmse_m", s.inlier_rmse_m},
          {"initial_free_space_violations", s.initial_free_space_violations},
          {"final_free_space_violations", s.final_free_space_violations},
          {"latent_change", s.latent_change},
          {"initial_support_gap_m", s.initial_support_gap_m},
          {"final_support_gap_m", s.final_support_gap_m},
          {"seconds", s.seconds}};
}

// The support plane the joint refinement used, or why it had none; nothing
// when it looked for none.
inline void AddSupportPlaneJson(const std::optional<SupportPlane>& plane, const std::string& reason,
                                nlohmann::json& out) {
  if (plane) {
    const Eigen::Vector3d& n = plane->normal_in_camera;
    out["support_plane"] = {{"normal_in_camera", {n.x(), n.y(), n.z()}},
                            {"offset_m", plane->offset_m},
                            {"num_inliers", plane->num_inliers},
                            {"inlier_rmse_m", plane->inlier_rmse_m}};
  } else if (!reason.empty()) {
    out["support_plane"] = {{"none", reason}};
  }
}

}  // namespace gcasp
