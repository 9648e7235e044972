#include "viz_render/png_writer.h"

#include <csetjmp>
#include <stdexcept>
#include <vector>

#include <png.h>
#include <zlib.h>

namespace skyroute {
namespace {

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}

void noFlush(png_structp) {}

int colourType(int channels) {
  switch (channels) {
    case 1:
      return PNG_COLOR_TYPE_GRAY;
    case 3:
      return PNG_COLOR_TYPE_RGB;
    case 4:
      return PNG_COLOR_TYPE_RGB_ALPHA;
    default:
      return -1;
  }
}

// libpng reports errors by longjmp to the setjmp here, so no object with a destructor
// lives in this frame; false when libpng failed.
bool writeRows(png_structp png, png_infop info, const cv::Mat& image, png_bytep* rows,
               std::string* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, out, appendBytes, noFlush);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), 8, colourType(image.channels()),
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (image.channels() >= 3) png_set_bgr(png);  // OpenCV keeps blue first
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

}  // namespace

std::string encodePng(const cv::Mat& image) {
  if (image.depth() != CV_8U || colourType(image.channels()) < 0 || image.empty())
    throw std::invalid_argument(
        "a PNG figure must be a non-empty 8-bit image of 1, 3 or 4 channels");
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y)
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.ptr<unsigned char>(y));
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool written = info && writeRows(png, info, image, rows.data(), &out);
  png_destroy_write_struct(&png, &info);
  if (!written) throw std::runtime_error("libpng could not encode the figure");
  return out;
}

}  // namespace skyroute
