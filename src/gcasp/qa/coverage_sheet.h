// The picture of a shape-coverage run (synth/coverage.h): each real object
// in the NOCS frame under the rotation found, beside the nearest generated
// shape, labelled with the chamfer distance.
#pragma once

#include <opencv2/core/mat.hpp>

#include "gcasp/qa/contact_sheet.h"
#include "gcasp/synth/coverage.h"

namespace gcasp {

// Pairs (real, nearest generated) of thumbnails, `pairs_per_row` pairs a
// row; real objects are drawn in a warm colour, point clouds as small
// octahedra at their points. Throws std::invalid_argument when the result
// has no matches.
cv::Mat MakeCoverageSheet(const CoverageResult& result, int pairs_per_row = 4, const ThumbnailOptions& options = {});

}  // namespace gcasp
