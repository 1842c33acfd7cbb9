// The real program end to end through OpenGL (llvmpipe here): `rotorlab render` on a short flight,
// then the MP4 decoded with libavformat/libavcodec (render/video_probe.h) and checked against the
// documented container facts and against PNG stills of the same trajectory times.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image_compare.h"
#include "render/png_io.h"
#include "render/render_pipeline.h"
#include "render/video_probe.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

const std::string kCsv = std::string(ROTORLAB_SOURCE_DIR) + "/tests/render/data/short_flight.csv";  // t = 3..5 s
// 320x180, the golden size: at CRF 23 a 160x90 frame is mostly edges and x264 drops below 35 dB.
const std::string kSize = " --width 320 --height 180 --fps 10 --msaa 4 --quiet";

int run(const std::string& arguments) {
  const std::string command = std::string(ROTORLAB_EXE) + " " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class RenderOutput : public ::testing::Test {
 protected:
  // One render shared by the tests below (the slow part).
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::path(ROTORLAB_BINARY_DIR) / "test_scratch" / "render_output");
    fs::remove_all(*dir_);
    exit_code_ = run("render --scene scenes/default.yaml --trajectory " + kCsv + " -o " + dir_->string() +
                     " --frames --start 3.5 --end 4.5" + kSize);
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path* dir_;
  static int exit_code_;
};
fs::path* RenderOutput::dir_ = nullptr;
int RenderOutput::exit_code_ = -1;

TEST_F(RenderOutput, Mp4IsH264Yuv420pWithExactFramesAndDuration) {
  ASSERT_EQ(exit_code_, 0);
  const VideoInfo info = probe_video((*dir_ / "video.mp4").string());
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_EQ(info.width_px, 320);
  EXPECT_EQ(info.height_px, 180);
  EXPECT_EQ(info.frames, 10);                 // 1 s of flight at 10 fps
  EXPECT_NEAR(info.duration_s, 1.0, 1e-6);
  EXPECT_TRUE(info.index_at_front);           // +faststart
  EXPECT_FALSE(fs::exists(*dir_ / "video.tmp.mp4"));
}

TEST_F(RenderOutput, FramesFolderHoldsOnePngPerFrame) {
  ASSERT_EQ(exit_code_, 0);
  EXPECT_TRUE(fs::exists(*dir_ / "frames" / "00000.png"));
  EXPECT_TRUE(fs::exists(*dir_ / "frames" / "00009.png"));
  EXPECT_FALSE(fs::exists(*dir_ / "frames" / "00010.png"));
  EXPECT_FALSE(fs::exists(*dir_ / "frames.tmp"));
  const Image frame = read_png((*dir_ / "frames" / "00004.png").string());
  EXPECT_EQ(frame.width, 320);
  EXPECT_EQ(frame.height, 180);
}

TEST_F(RenderOutput, DecodedFrameMatchesTheStillOfTheSameTime) {
  ASSERT_EQ(exit_code_, 0);
  // Frame 6 shows t = 3.5 + 6 / 10 = 4.1 s.
  ASSERT_EQ(run("render --scene scenes/default.yaml --trajectory " + kCsv + " -o " + dir_->string() + " --still 4.1" +
                kSize),
            0);
  const Image still = read_png((*dir_ / still_file_name(4.1)).string());
  const Image decoded = decode_video_frame((*dir_ / "video.mp4").string(), 6);
  EXPECT_GE(psnr_db(decoded, still), 35.0);
  // And the neighbouring frames are further from it (the frame is the right one, not just similar).
  EXPECT_GT(psnr_db(decoded, still), psnr_db(decode_video_frame((*dir_ / "video.mp4").string(), 3), still));
  // The PNG frame of the same index is the same picture as the still, within the golden tolerance.
  EXPECT_TRUE(compare_images(read_png((*dir_ / "frames" / "00006.png").string()), still).matches);
}

}  // namespace
}  // namespace rotorlab
