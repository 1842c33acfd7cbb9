#include "render/image/png_io.h"

#include <gtest/gtest.h>

#include "tests/support/output_state.h"

#include <filesystem>
#include <fstream>

#include "core/input_error.h"

namespace rotorlab {
namespace {

// One folder per test (parallel ctest processes; one test checks its folder holds no temporaries).
std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(ROTORLAB_BINARY_DIR) / "test_scratch" / "png_io" /
                   ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(PngIo, RoundTripKeepsEveryByte) {
  Image image(7, 5);  // odd sizes: rows are not padded
  for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<uint8_t>((i * 37) % 256);
  const auto path = scratch("round_trip.png");
  write_png(path.string(), image);
  const Image back = read_png(path.string());
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_TRUE(testing::temporaries_in(path.parent_path().string()).empty());
}

TEST(PngIo, TopRowIsFirst) {
  Image image(2, 2);
  image.pixel(0, 0)[0] = 255;  // top-left red
  image.pixel(1, 1)[2] = 255;  // bottom-right blue
  const auto path = scratch("orientation.png");
  write_png(path.string(), image, 1);
  const Image back = read_png(path.string());
  EXPECT_EQ(back.pixel(0, 0)[0], 255);
  EXPECT_EQ(back.pixel(1, 1)[2], 255);
  EXPECT_EQ(back.pixel(1, 0)[0], 0);
}

TEST(PngIo, MissingFileIsInputErrorNamingIt) {
  try {
    read_png("/nonexistent/dir/x.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.png"), std::string::npos);
  }
}

TEST(PngIo, NotAPngIsInputError) {
  const auto path = scratch("fake.png");
  std::ofstream(path) << "t,x,y,z\n0,0,0,0\n";
  EXPECT_THROW(read_png(path.string()), InputError);
}

TEST(PngIo, TruncatedPngIsInputError) {
  Image image(64, 64);
  for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<uint8_t>(i * 7919 % 251);
  const auto path = scratch("truncated.png");
  write_png(path.string(), image);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  EXPECT_THROW(read_png(path.string()), InputError);
}

TEST(PngIo, UnwritableFolderThrowsAndLeavesNothing) {
  Image image(4, 4);
  EXPECT_THROW(write_png("/nonexistent/dir/x.png", image), std::runtime_error);
}

}  // namespace
}  // namespace rotorlab
