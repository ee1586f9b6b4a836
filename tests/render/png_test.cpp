#include "render/png.h"

#include <filesystem>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/util/input_error.h"

namespace nudge::render {
namespace {

TEST(Png, RoundTripKeepsEveryPixel) {
  Image image(37, 23);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      image.Set(x, y, {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 11),
                       static_cast<std::uint8_t>((x + y) * 3), static_cast<std::uint8_t>(255 - x)});
  const std::string bytes = EncodePng(image);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const Image back = DecodePng(bytes);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgba, image.rgba);
}

TEST(Png, WritesAndReadsAFile) {
  const auto file = std::filesystem::temp_directory_path() / ("nudge_png_test_" + std::to_string(::getpid()) + ".png");
  const Image image(5, 4, {10, 20, 30, 255});
  WritePng(file, image);
  EXPECT_EQ(ReadPng(file).rgba, image.rgba);
  std::filesystem::remove(file);
}

TEST(Png, GarbageIsAnInputErrorNamingTheFile) {
  try {
    DecodePng("definitely not a png", "bad.png");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.png");
    EXPECT_NE(std::string(e.what()).find("not a readable PNG"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadPng("/nonexistent/x.png"), InputError);
}

}  // namespace
}  // namespace nudge::render
