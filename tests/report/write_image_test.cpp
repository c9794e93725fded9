#include <cosk/core/errors.h>
#include <cosk/io/write_image.h>
#include <cosk/report/render_mesh.h>
#include <cosk/synth/shapes.h>

#include "support/test_data.h"

#include <gtest/gtest.h>
#include <png.h>

#include <fstream>
#include <iterator>

namespace cosk {
namespace {

// Decodes PNG bytes with libpng's simplified API into 8-bit RGB.
Image decode(const std::string& bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) return {};
  png.format = PNG_FORMAT_RGB;
  Image out{static_cast<int>(png.width), static_cast<int>(png.height), {}};
  out.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, out.rgb.data(), 0, nullptr)) return {};
  return out;
}

Image gradient(int w, int h) {
  Image im{w, h, std::vector<std::uint8_t>(static_cast<size_t>(w) * h * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &im.rgb[(static_cast<size_t>(y) * w + x) * 3];
      p[0] = static_cast<std::uint8_t>(x * 7), p[1] = static_cast<std::uint8_t>(y * 13), p[2] = static_cast<std::uint8_t>(x ^ y);
    }
  return im;
}

TEST(WritePng, RoundTripsThroughLibpng) {
  for (const Image& im : {gradient(37, 11), gradient(1, 1),
                          render_mesh(make_icosphere(2), {.width = 64, .height = 48})}) {
    const std::string bytes = encode_png(im);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
    const Image back = decode(bytes);
    EXPECT_EQ(back.width, im.width);
    EXPECT_EQ(back.height, im.height);
    EXPECT_EQ(back.rgb, im.rgb);
    EXPECT_EQ(encode_png(im), bytes) << "encoding is deterministic";
  }
}

TEST(WritePng, WritesFilesAndSvg) {
  const auto dir = test::scratch_dir();
  const Image im = gradient(20, 10);
  write_png(dir / "a.png", im);
  std::ifstream in(dir / "a.png", std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(decode(file).rgb, im.rgb);
  write_svg(dir / "a.svg", im);
  std::ifstream svg_in(dir / "a.svg");
  const std::string svg((std::istreambuf_iterator<char>(svg_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"20\" height=\"10\""), std::string::npos);
  EXPECT_NE(svg.find(png_data_uri(im)), std::string::npos);
  EXPECT_EQ(png_data_uri(im).rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u);
  EXPECT_THROW(write_png(dir / "no" / "such" / "dir.png", im), IoError);
}

TEST(WritePng, RejectsMalformedImages) {
  EXPECT_THROW(encode_png(Image{}), InvalidInput);
  Image short_buffer = gradient(4, 4);
  short_buffer.rgb.pop_back();
  EXPECT_THROW(encode_png(short_buffer), InvalidInput);
}

}  // namespace
}  // namespace cosk
