// The real program end to end through OpenGL (llvmpipe here): `rotorlab render` on a short flight,
// then the MP4 decoded with libavformat/libavcodec (render/video/video_probe.h) and checked against the
// documented container facts and against PNG stills of the same trajectory times.
#include <gtest/gtest.h>

#include "tests/support/output_state.h"
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image/image_compare.h"
#include "render/image/png_io.h"
#include "render/pipeline/render_pipeline.h"
#include "render/video/video_probe.h"
#include "rotorlab_test_build.h"  // ROTORLAB_EXE

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

const std::string kCsv = std::string(ROTORLAB_SOURCE_DIR) + "/tests/render/data/short_flight.csv";  // t = 3..5 s
// 320x180, the golden size: at CRF 22 a 160x90 frame is mostly edges and x264 drops below 35 dB.
const std::string kSize = " --width 320 --height 180 --fps 10 --msaa 4 --quiet";

int run(const std::string& arguments) {
  const std::string command = std::string(ROTORLAB_EXE) + " " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// One test (one render): ctest runs every test in its own process, so a shared fixture would render
// once per test, and in parallel into the same folder.
TEST(RenderOutput, VideoFramesAndStillAgree) {
  const fs::path dir = fs::path(ROTORLAB_BINARY_DIR) / "test_scratch" / "render_output";
  fs::remove_all(dir);
  ASSERT_EQ(run("render --scene scenes/default.yaml --trajectory " + kCsv + " -o " + dir.string() +
                " --frames --start 3.5 --end 4.5" + kSize),
            0);
  const std::string video = (dir / "video.mp4").string();

  // The MP4: H.264, yuv420p, the asked size, 1 s of flight at 10 fps = 10 frames and 1.0 s, +faststart.
  const VideoInfo info = probe_video(video);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_EQ(info.width_px, 320);
  EXPECT_EQ(info.height_px, 180);
  EXPECT_EQ(info.frames, 10);
  EXPECT_NEAR(info.duration_s, 1.0, 1e-6);
  EXPECT_TRUE(info.index_at_front);
  EXPECT_TRUE(testing::temporaries_in(dir.string()).empty());

  // --frames: one PNG per video frame, nothing left in frames.tmp.
  EXPECT_TRUE(fs::exists(dir / "frames" / "00000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "00009.png"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "00010.png"));
  EXPECT_TRUE(testing::temporaries_in(dir.string()).empty());

  // Frame 6 shows t = 3.5 + 6 / 10 = 4.1 s: the decoded frame matches a --still 4.1 render.
  ASSERT_EQ(run("render --scene scenes/default.yaml --trajectory " + kCsv + " -o " + dir.string() + " --still 4.1" +
                kSize),
            0);
  const Image still = read_png((dir / still_file_name(4.1)).string());
  const Image decoded = decode_video_frame(video, 6);
  EXPECT_GE(psnr_db(decoded, still), 35.0);
  // The right frame, not just a similar one: an earlier frame is further from the still.
  EXPECT_GT(psnr_db(decoded, still), psnr_db(decode_video_frame(video, 3), still));
  // The PNG frame of the same index is the still's picture, within the golden-image tolerance.
  EXPECT_TRUE(compare_images(read_png((dir / "frames" / "00006.png").string()), still).matches);
}

}  // namespace
}  // namespace rotorlab
