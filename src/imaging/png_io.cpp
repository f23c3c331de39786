// Grayscale PNG I/O with libpng's classic API. libpng reports errors by longjmp: the functions that call
// setjmp hold only trivially destructible locals, and the C++ objects they fill live in the caller.
#include "robossis/imaging/png_io.hpp"

#include <png.h>

#include <cmath>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>

#include "robossis/core/check.hpp"

namespace robossis {
namespace {

struct ErrorState {
  char message[256];
};

[[noreturn]] void on_error(png_structp png, png_const_charp msg) {
  auto* st = static_cast<ErrorState*>(png_get_error_ptr(png));
  if (st != nullptr) std::snprintf(st->message, sizeof st->message, "%s", msg != nullptr ? msg : "libpng error");
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(std::FILE* f) const noexcept {
    if (f != nullptr) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

[[noreturn]] void file_error(const std::string& path, const std::string& what) {
  throw FileError("PNG file \"" + path + "\": " + what);
}

bool write_rows(std::FILE* fp, const unsigned char* bytes, std::size_t rows, std::size_t cols, int depth,
                ErrorState* st) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, st, on_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(cols), static_cast<png_uint_32>(rows), depth, PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t stride = cols * static_cast<std::size_t>(depth / 8);
  for (std::size_t r = 0; r < rows; ++r) png_write_row(png, bytes + r * stride);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct Header {
  png_uint_32 width;
  png_uint_32 height;
  int depth;
  int color;
};

// Two passes so that the buffer is sized by the caller (outside the setjmp frame) from the header.
bool read_header(std::FILE* fp, Header* h, ErrorState* st) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, st, on_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, fp);
  png_read_info(png, info);
  h->width = png_get_image_width(png, info);
  h->height = png_get_image_height(png, info);
  h->depth = png_get_bit_depth(png, info);
  h->color = png_get_color_type(png, info);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool read_rows(std::FILE* fp, unsigned char* bytes, std::size_t stride, ErrorState* st) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, st, on_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, fp);
  png_read_info(png, info);
  const png_uint_32 rows = png_get_image_height(png, info);
  for (png_uint_32 r = 0; r < rows; ++r) png_read_row(png, bytes + static_cast<std::size_t>(r) * stride, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

File open_png(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) file_error(path, std::string("cannot open for reading (") + std::strerror(errno) + ")");
  unsigned char sig[8] = {};
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0) file_error(path, "not a PNG file");
  std::rewind(f.get());
  return f;
}

}  // namespace

void write_png(const std::string& path, const float* data, std::size_t rows, std::size_t cols,
               const PngWriteOptions& options) {
  ROBOSSIS_THROW_UNLESS(!path.empty(), "PNG path is empty; expected a file name");
  ROBOSSIS_THROW_UNLESS(data != nullptr, "PNG image data is null; expected " << rows << " x " << cols << " floats");
  ROBOSSIS_THROW_UNLESS(rows >= 1 && cols >= 1 && rows <= 100000 && cols <= 100000,
                        "PNG image size " << rows << " x " << cols << "; expected 1..100000 rows and columns");
  const int depth = static_cast<int>(options.bit_depth);
  ROBOSSIS_THROW_UNLESS(depth == 8 || depth == 16, "PNG bit depth " << depth << "; expected 8 or 16");
  const double maxval = depth == 8 ? 255.0 : 65535.0;
  const std::size_t bps = static_cast<std::size_t>(depth / 8);
  std::vector<unsigned char> bytes(rows * cols * bps);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const float x = data[r * cols + c];
      ROBOSSIS_THROW_UNLESS(std::isfinite(x) && x >= 0.0f && x <= 1.0f,
                            "PNG pixel (row " << r << ", column " << c << ") = " << x << "; expected in [0, 1]");
      const double y = options.invert ? 1.0 - static_cast<double>(x) : static_cast<double>(x);
      const auto q = static_cast<unsigned>(std::lround(y * maxval));
      unsigned char* p = bytes.data() + (r * cols + c) * bps;
      if (depth == 8) {
        p[0] = static_cast<unsigned char>(q);
      } else {  // PNG stores 16-bit samples big-endian
        p[0] = static_cast<unsigned char>(q >> 8);
        p[1] = static_cast<unsigned char>(q & 0xFFu);
      }
    }
  }
  File f(std::fopen(path.c_str(), "wb"));
  if (!f) file_error(path, std::string("cannot open for writing (") + std::strerror(errno) + ")");
  ErrorState st{};
  if (!write_rows(f.get(), bytes.data(), rows, cols, depth, &st))
    file_error(path, std::string("write failed: ") + st.message);
  std::FILE* raw = f.release();
  if (std::fclose(raw) != 0) file_error(path, "write failed when closing the file");
}

void write_png(const std::string& path, const FluoroImage& image, const PngWriteOptions& options) {
  write_png(path, image.data(), static_cast<std::size_t>(image.rows()), static_cast<std::size_t>(image.cols()),
            options);
}

PngImage read_png(const std::string& path) {
  File f = open_png(path);
  ErrorState st{};
  Header h{};
  if (!read_header(f.get(), &h, &st)) file_error(path, std::string("cannot decode the header: ") + st.message);
  if (h.color != PNG_COLOR_TYPE_GRAY || (h.depth != 8 && h.depth != 16)) {
    std::ostringstream os;
    os << "colour type " << h.color << ", bit depth " << h.depth << "; expected 8- or 16-bit grayscale";
    file_error(path, os.str());
  }
  const std::size_t bps = static_cast<std::size_t>(h.depth / 8);
  const std::size_t stride = static_cast<std::size_t>(h.width) * bps;
  std::vector<unsigned char> bytes(stride * h.height);
  std::rewind(f.get());
  if (!read_rows(f.get(), bytes.data(), stride, &st)) file_error(path, std::string("cannot decode: ") + st.message);
  PngImage img;
  img.rows = h.height;
  img.cols = h.width;
  img.bit_depth = h.depth;
  img.samples.resize(img.rows * img.cols);
  for (std::size_t k = 0; k < img.samples.size(); ++k) {
    img.samples[k] =
        bps == 1 ? bytes[k] : static_cast<std::uint16_t>((static_cast<unsigned>(bytes[2 * k]) << 8) | bytes[2 * k + 1]);
  }
  return img;
}

FluoroImage read_png_image(const std::string& path) {
  const PngImage p = read_png(path);
  const float maxval = p.bit_depth == 8 ? 255.0f : 65535.0f;
  FluoroImage img(static_cast<Eigen::Index>(p.rows), static_cast<Eigen::Index>(p.cols));
  for (std::size_t k = 0; k < p.samples.size(); ++k) img.data()[k] = static_cast<float>(p.samples[k]) / maxval;
  return img;
}

}  // namespace robossis
