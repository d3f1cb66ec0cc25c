// The picture of what FindInstances made of a frame: each found instance
// filled in its category's colour and outlined, with its category and
// score; rejected candidates outlined in grey with their reason; the
// frame's true masks (where the data has them) outlined in white, so that a
// look tells a merge, a split or a miss.
#pragma once

#include <opencv2/core/mat.hpp>

#include "gcasp/core/frame.h"
#include "gcasp/detect/find_instances.h"

namespace gcasp {

// RGB, the frame's size. `truth` may be null (no ground truth to outline).
cv::Mat FoundInstancesPicture(const RgbdFrame& frame, const FoundInstances& found, const RgbdFrame* truth);

}  // namespace gcasp
