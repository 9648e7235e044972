// The figures' PNG writer against readers and a writer that someone else wrote: OpenCV's
// imgcodecs (libpng) decodes every pixel back exactly, and for the figures' BGR images
// the bytes equal what OpenCV's own imwrite wrote before the writer was ours, so no
// figure's bytes changed with it.
#include "viz_render/png_writer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

namespace skyroute {
namespace {

// An image with every kind of run: gradients, flat areas, noise from a fixed LCG.
cv::Mat testImage(int type) {
  cv::Mat image(37, 53, type);
  std::uint32_t state = 12345;
  for (int y = 0; y < image.rows; ++y) {
    unsigned char* row = image.ptr<unsigned char>(y);
    for (int x = 0; x < image.cols * image.channels(); ++x) {
      state = state * 1664525u + 1013904223u;
      row[x] = static_cast<unsigned char>(y < 12 ? x * 5 + y : y < 24 ? 200 : state >> 24);
    }
  }
  return image;
}

cv::Mat decoded(const std::string& png) {
  const std::vector<unsigned char> bytes(png.begin(), png.end());
  return cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
}

TEST(PngWriter, EveryPixelReadsBackExactly) {
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4}) {
    const cv::Mat image = testImage(type);
    const std::string png = encodePng(image);
    ASSERT_EQ(png.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0) << type;  // the signature
    const cv::Mat back = decoded(png);
    ASSERT_EQ(back.type(), type);
    ASSERT_EQ(back.size(), image.size());
    EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0) << type;
  }
}

TEST(PngWriter, TheBytesOfOpenCvsImwriteForTheFiguresImages) {
  for (const int type : {CV_8UC3, CV_8UC1}) {
    const cv::Mat image = testImage(type);
    std::vector<unsigned char> opencv;
    ASSERT_TRUE(cv::imencode(".png", image, opencv));
    EXPECT_EQ(encodePng(image), std::string(opencv.begin(), opencv.end())) << type;
  }
}

TEST(PngWriter, RefusesWhatIsNotAnEightBitImage) {
  EXPECT_THROW(encodePng(cv::Mat(4, 4, CV_16UC3)), std::invalid_argument);
  EXPECT_THROW(encodePng(cv::Mat(4, 4, CV_8UC2)), std::invalid_argument);
  EXPECT_THROW(encodePng(cv::Mat()), std::invalid_argument);
}

}  // namespace
}  // namespace skyroute
