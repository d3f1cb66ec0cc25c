// JSON of the pipeline's summaries, shared by the files gcasp estimate and
// gcasp reconstruct write (internal to pipeline/).
#pragma once

#include <nlohmann/json.hpp>

#include "gcasp/refine/depth_refine.h"

namespace gcasp {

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
          {"seconds", s.seconds}};
}

}  // namespace gcasp
