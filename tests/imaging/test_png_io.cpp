#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "robossis/imaging/png_io.hpp"

namespace {
namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "robossis_test_png";
  fs::create_directories(dir);
  return dir / name;
}

robossis::FluoroImage gradient(int rows, int cols) {
  robossis::FluoroImage img(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) img(i, j) = static_cast<float>((i * cols + j) % 977) / 976.0f;
  img(0, 0) = 0.0f;
  img(rows - 1, cols - 1) = 1.0f;
  return img;
}

void round_trip(robossis::PngBitDepth depth) {
  const robossis::FluoroImage img = gradient(37, 53);  // not square: rows and columns must not swap
  const double maxval = depth == robossis::PngBitDepth::k8 ? 255.0 : 65535.0;
  const fs::path path = temp_file(depth == robossis::PngBitDepth::k8 ? "g8.png" : "g16.png");
  robossis::write_png(path.string(), img, {depth, false});
  const robossis::PngImage p = robossis::read_png(path.string());
  ASSERT_EQ(p.rows, 37u);
  ASSERT_EQ(p.cols, 53u);
  EXPECT_EQ(p.bit_depth, static_cast<int>(depth));
  for (int i = 0; i < 37; ++i)
    for (int j = 0; j < 53; ++j)
      ASSERT_EQ(p.at(static_cast<std::size_t>(i), static_cast<std::size_t>(j)),
                static_cast<std::uint16_t>(std::lround(static_cast<double>(img(i, j)) * maxval)))
          << i << ", " << j;
  const robossis::FluoroImage back = robossis::read_png_image(path.string());
  EXPECT_LE((back - img).cwiseAbs().maxCoeff(), 0.5 / maxval + 1e-7);
  EXPECT_EQ(back(0, 0), 0.0f);
  EXPECT_EQ(back(36, 52), 1.0f);
}

TEST(Png, RoundTrip8Bit) { round_trip(robossis::PngBitDepth::k8); }
TEST(Png, RoundTrip16Bit) { round_trip(robossis::PngBitDepth::k16); }

TEST(Png, InvertWritesOneMinusValue) {
  robossis::FluoroImage img(2, 3);
  img << 0.0f, 0.25f, 1.0f, 0.5f, 0.75f, 0.1f;
  const fs::path path = temp_file("inv.png");
  robossis::write_png(path.string(), img, {robossis::PngBitDepth::k16, true});
  const auto p = robossis::read_png(path.string());
  EXPECT_EQ(p.at(0, 0), 65535);
  EXPECT_EQ(p.at(0, 1), std::lround(0.75 * 65535));
  EXPECT_EQ(p.at(0, 2), 0);
}

TEST(Png, RejectsBadInput) {
  robossis::FluoroImage img = robossis::FluoroImage::Constant(4, 4, 0.5f);
  const fs::path missing_dir = fs::temp_directory_path() / "robossis_no_such_dir_9" / "x.png";
  EXPECT_THROW(robossis::write_png(missing_dir.string(), img), robossis::FileError);
  EXPECT_THROW(robossis::write_png("", img), robossis::InvalidArgument);
  img(2, 1) = 1.5f;
  try {
    robossis::write_png(temp_file("bad.png").string(), img);
    FAIL();
  } catch (const robossis::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("row 2, column 1"), std::string::npos) << e.what();
  }
  img(2, 1) = NAN;
  EXPECT_THROW(robossis::write_png(temp_file("bad.png").string(), img), robossis::InvalidArgument);
  EXPECT_THROW(robossis::write_png(temp_file("bad.png").string(), nullptr, 4, 4), robossis::InvalidArgument);
  EXPECT_THROW(robossis::write_png(temp_file("bad.png").string(), img.data(), 0, 4), robossis::InvalidArgument);
  EXPECT_THROW((void)robossis::read_png(missing_dir.string()), robossis::FileError);
  const fs::path text = temp_file("not_a_png.png");
  std::ofstream(text) << "hello, not a png";
  try {
    (void)robossis::read_png(text.string());
    FAIL();
  } catch (const robossis::FileError& e) {
    EXPECT_NE(std::string(e.what()).find(text.string()), std::string::npos) << e.what();
  }
}

}  // namespace
