#include "gcasp/qa/instance_pictures.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "gcasp/scene/scene.h"

namespace gcasp {
namespace {

cv::Mat Outline(const cv::Mat& mask) {
  cv::Mat edge;
  cv::morphologyEx(mask, edge, cv::MORPH_GRADIENT, cv::Mat());
  return edge & mask;
}

void Label(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& color) {
  cv::putText(image, text, at + cv::Point(1, 1), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, color, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat FoundInstancesPicture(const RgbdFrame& frame, const FoundInstances& found, const RgbdFrame* truth) {
  cv::Mat picture;
  if (frame.color.empty()) {
    cv::Mat depth8;
    frame.depth_m.convertTo(depth8, CV_8U, 255.0 / 3.0);
    cv::cvtColor(depth8, picture, cv::COLOR_GRAY2RGB);
  } else {
    picture = frame.color.clone();
  }
  picture = picture * 0.6;
  for (const ClassifiedCandidate& r : found.rejected) {
    cv::rectangle(picture, r.candidate.box, cv::Scalar(150, 150, 150), 1);
    Label(picture, r.candidate.reason.substr(0, 40), r.candidate.box.tl() + cv::Point(2, 12),
          cv::Scalar(190, 190, 190));
  }
  for (const FoundInstance& f : found.instances) {
    const cv::Mat mask = found.ids == f.candidate.id;
    const Eigen::Vector3d c = CategoryColor01(f.category) * 255.0;
    const cv::Scalar color(c.x(), c.y(), c.z());
    cv::Mat tint(picture.size(), picture.type(), color);
    cv::Mat blended;
    cv::addWeighted(picture, 0.5, tint, 0.5, 0, blended);
    blended.copyTo(picture, mask);
    picture.setTo(color, Outline(mask));
    char text[64];
    std::snprintf(text, sizeof(text), "%s %.2f", std::string(Name(f.category)).c_str(), f.score);
    Label(picture, text, f.candidate.box.tl() + cv::Point(2, 12), cv::Scalar(255, 255, 255));
  }
  if (truth && !truth->instance_ids.empty()) {
    for (const InstanceAnnotation& a : truth->instances)
      picture.setTo(cv::Scalar(255, 255, 255), Outline(truth->InstanceMask(a.instance_id)));
  }
  return picture;
}

}  // namespace gcasp
