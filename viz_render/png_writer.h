// The figures as PNG files (W3C PNG specification, 2nd edition; written through
// Debian's libpng), without OpenCV's imgcodecs: that module links GDAL and about 95
// other libraries, which every program that draws would load at start.
//
// The encoding is the one OpenCV 4.6's imwrite gives a PNG with no parameters, so a
// figure has the same bytes as before: 8-bit samples, no interlace, every row filtered
// with Sub, zlib at level 1 (Z_BEST_SPEED) with the Z_RLE strategy, no ancillary chunks.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace skyroute {

// The PNG file of an 8-bit image: one channel (grey), three (BGR, OpenCV's order) or
// four (BGRA). Throws std::invalid_argument for another type, std::runtime_error when
// libpng fails.
std::string encodePng(const cv::Mat& image);

}  // namespace skyroute
