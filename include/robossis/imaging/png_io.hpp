/// @file
/// Grayscale PNG output and input (compiled in robossis::imaging; libpng stays inside src/imaging).
/// A fluoroscopy image is written as I/I0 in [0, 1] scaled to 0..255 (8 bit) or 0..65535 (16 bit),
/// rounded to nearest: bright = unattenuated (background), dark = bone, darkest = metal. `invert`
/// writes 1 - I/I0 instead (the clinical "bone white" display).
/// Errors: InvalidArgument for bad sizes, a null buffer or a value outside [0, 1] / not finite (named with
/// its row and column); FileError naming the path when the file cannot be opened, written or decoded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "robossis/imaging/fluoroscopy_render.hpp"

namespace robossis {

enum class PngBitDepth { k8 = 8, k16 = 16 };

struct PngWriteOptions {
  PngBitDepth bit_depth = PngBitDepth::k8;
  bool invert = false;  ///< write 1 - value
};

/// Write rows x cols floats (row-major, each in [0, 1]) as a grayscale PNG.
void write_png(const std::string& path, const float* data, std::size_t rows, std::size_t cols,
               const PngWriteOptions& options = {});
/// Write an image (Python: `write_png(path, image, bit_depth=8)`).
void write_png(const std::string& path, const FluoroImage& image, const PngWriteOptions& options = {});

/// A decoded grayscale PNG: samples row-major, in 0 .. 2^bit_depth - 1.
struct PngImage {
  std::size_t rows = 0;
  std::size_t cols = 0;
  int bit_depth = 8;
  std::vector<std::uint16_t> samples;
  [[nodiscard]] std::uint16_t at(std::size_t r, std::size_t c) const { return samples.at(r * cols + c); }
};

/// Read a grayscale PNG of 8 or 16 bits (other colour types and depths throw FileError naming the path).
[[nodiscard]] PngImage read_png(const std::string& path);
/// Read it as floats sample / (2^bit_depth - 1) in [0, 1].
[[nodiscard]] FluoroImage read_png_image(const std::string& path);

}  // namespace robossis
