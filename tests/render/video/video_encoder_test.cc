#include "render/video/video_encoder.h"

#include <gtest/gtest.h>

#include "tests/support/output_state.h"

#include <sys/prctl.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include "core/input_error.h"
#include "render/image/image_compare.h"
#include "render/video/video_probe.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

// One folder per test: ctest runs the tests in parallel processes, and some check that their folder holds
// no temporaries (another test's encoder in the same folder would fail them).
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(ROTORLAB_BINARY_DIR) / "test_scratch" / "video_encoder" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  fs::remove(dir / name);
  return dir / name;
}

VideoOptions video_of(int width_px, int height_px) {
  VideoOptions o;
  o.width_px = width_px;
  o.height_px = height_px;
  return o;
}

// Smooth synthetic frame k: a diagonal colour gradient that moves 2 px per frame, plus a white square.
Image synthetic_frame(int w, int h, int k) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<uint8_t>((x + 2 * k) * 255 / (w + 2 * k + 1));
      p[1] = static_cast<uint8_t>(y * 255 / h);
      p[2] = static_cast<uint8_t>(128 + 100 * std::sin(0.05 * (x + y)));
      p[3] = 255;
      if (x >= 10 + k && x < 26 + k && y >= 10 && y < 26) p[0] = p[1] = p[2] = 255;
    }
  }
  return image;
}

void encode(const fs::path& path, const VideoOptions& o, int frames) {
  VideoEncoder encoder(path.string(), o);
  for (int k = 0; k < frames; ++k) encoder.add_frame(synthetic_frame(o.width_px, o.height_px, k));
  encoder.finish();
}

TEST(VideoEncoder, WritesH264Yuv420pWithExactFramesAndDuration) {
  const fs::path path = scratch("basic.mp4");
  VideoOptions o = video_of(96, 64);
  o.fps = 30;
  encode(path, o, 45);
  ASSERT_TRUE(fs::exists(path));
  EXPECT_TRUE(testing::temporaries_in(path.parent_path().string()).empty());
  const VideoInfo info = probe_video(path.string());
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_EQ(info.width_px, 96);
  EXPECT_EQ(info.height_px, 64);
  EXPECT_EQ(info.frames, 45);
  EXPECT_NEAR(info.duration_s, 45.0 / 30.0, 1e-6);  // 1.5 s
  EXPECT_NEAR(info.fps, 30.0, 1e-9);
  EXPECT_TRUE(info.index_at_front) << "+faststart: moov must precede mdat";
  EXPECT_NE(info.container.find("mp4"), std::string::npos);
}

// The encoder settings x264 itself wrote into the stream (its SEI user data: "x264 - core N - ... options: ...").
std::string x264_options(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = bytes.find("options: ");
  if (at == std::string::npos) return "";
  return bytes.substr(at, bytes.find('\0', at) - at);
}

// superfast keeps the macroblock tree (x264's superfast preset turns it off), as veryfast has it; ultrafast
// keeps x264's choice (off).
TEST(VideoEncoder, SuperfastKeepsTheMacroblockTreeUltrafastDoesNot) {
  for (const auto& [preset, mbtree] : {std::pair<std::string, std::string>{"superfast", " mbtree=1 "}, {"ultrafast", " mbtree=0 "},
                                       {"veryfast", " mbtree=1 "}}) {
    const fs::path path = scratch(preset + ".mp4");
    VideoOptions o = video_of(64, 48);
    o.preset = preset;
    encode(path, o, 4);
    const std::string options = x264_options(path);
    EXPECT_NE(options.find(mbtree), std::string::npos) << preset << ": " << options;
  }
}

TEST(VideoEncoder, OtherFrameRateKeepsDurationFramesOverFps) {
  const fs::path path = scratch("fps25.mp4");
  VideoOptions o = video_of(64, 48);
  o.fps = 25;
  o.crf = 30;
  o.preset = "ultrafast";
  encode(path, o, 10);
  const VideoInfo info = probe_video(path.string());
  EXPECT_EQ(info.frames, 10);
  EXPECT_NEAR(info.duration_s, 0.4, 1e-6);
}

TEST(VideoEncoder, DecodedFramesMatchTheInput) {
  const fs::path path = scratch("fidelity.mp4");
  VideoOptions o = video_of(128, 96);
  o.crf = 18;  // the synthetic square's hard edges cost more than smooth renders do at the default 22
  encode(path, o, 12);
  for (int k : {0, 5, 11}) {
    const Image decoded = decode_video_frame(path.string(), k);
    ASSERT_EQ(decoded.width, 128);
    // Display order is kept (B-frames reordered back) and colours survive the BT.709 round trip.
    EXPECT_GE(psnr_db(decoded, synthetic_frame(128, 96, k)), 35.0) << "frame " << k;
    if (k > 0) {
      EXPECT_LT(psnr_db(decoded, synthetic_frame(128, 96, k - 1)), psnr_db(decoded, synthetic_frame(128, 96, k)));
    }
  }
  EXPECT_THROW(decode_video_frame(path.string(), 12), InputError);
}

TEST(VideoEncoder, OddSizeIsRefusedWithAClearMessage) {
  VideoOptions o = video_of(321, 180);
  try {
    VideoEncoder encoder(scratch("odd.mp4").string(), o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("even width and height"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(scratch("odd.mp4")));
}

TEST(VideoEncoder, BadOptionsNameWhatIsAllowed) {
  VideoOptions o;
  o.preset = "warp";
  try {
    check_video_options(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("veryfast"), std::string::npos);
  }
  o = {};
  o.crf = 60;
  EXPECT_THROW(check_video_options(o), InputError);
  o = {};
  o.fps = 0;
  EXPECT_THROW(check_video_options(o), InputError);
}

TEST(VideoEncoder, UnfinishedEncodeLeavesNoFile) {
  const fs::path path = scratch("unfinished.mp4");
  VideoOptions o = video_of(64, 48);
  {
    VideoEncoder encoder(path.string(), o);
    for (int k = 0; k < 5; ++k) encoder.add_frame(synthetic_frame(64, 48, k));
    EXPECT_TRUE(fs::exists(encoder.temporary_path()));
  }  // destroyed without finish(): a failed render
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(testing::temporaries_in(path.parent_path().string()).empty());
}

// x264's frames on transparent huge pages grow a long render's memory by whole 2-MB pages: the
// first encoder turns them off for the process.
TEST(VideoEncoder, TurnsTransparentHugePagesOffForTheProcess) {
  const fs::path path = scratch("no_huge_pages.mp4");
  VideoOptions o = video_of(64, 48);
  VideoEncoder encoder(path.string(), o);
  EXPECT_EQ(prctl(PR_GET_THP_DISABLE, 0, 0, 0, 0), 1);
  encoder.abort();
}

TEST(VideoEncoder, AbortRemovesTheTemporary) {
  const fs::path path = scratch("aborted.mp4");
  VideoOptions o = video_of(64, 48);
  VideoEncoder encoder(path.string(), o);
  encoder.add_frame(synthetic_frame(64, 48, 0));
  encoder.abort();
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(testing::temporaries_in(path.parent_path().string()).empty());
}

TEST(VideoEncoder, WrongFrameSizeThrows) {
  VideoOptions o = video_of(64, 48);
  VideoEncoder encoder(scratch("wrong_size.mp4").string(), o);
  EXPECT_THROW(encoder.add_frame(Image(32, 48)), std::invalid_argument);
}

TEST(VideoEncoder, UnwritableFolderFailsCleanly) {
  VideoOptions o = video_of(64, 48);
  EXPECT_THROW(VideoEncoder("/nonexistent/dir/v.mp4", o), std::runtime_error);
}

// Unique per run (two renders into one folder once shared video.tmp.mp4), next to the final name so the
// rename is atomic, and still ending in .mp4.
TEST(VideoEncoder, TemporaryPathIsUniqueAndSitsNextToTheFinalOne) {
  VideoOptions o = video_of(64, 48);
  const fs::path path = scratch("unique.mp4");
  VideoEncoder a(path.string(), o), b(path.string(), o);
  EXPECT_NE(a.temporary_path(), b.temporary_path());
  EXPECT_EQ(fs::path(a.temporary_path()).parent_path(), path.parent_path());
  EXPECT_EQ(fs::path(a.temporary_path()).extension(), ".mp4");
  EXPECT_EQ(fs::path(a.temporary_path()).filename().string().rfind("unique.tmp.", 0), 0u);
}

}  // namespace
}  // namespace rotorlab
