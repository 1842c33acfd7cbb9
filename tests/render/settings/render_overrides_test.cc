#include "render/settings/render_overrides.h"

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace rotorlab {
namespace {

TEST(RenderOverrides, FlagsReplaceTheSceneValues) {
  RenderSettings r;
  apply_render_overrides(r, {"scene.yaml", "--width", "320", "--height", "180", "--fps", "60", "--speed", "0.25",
                             "--start", "1", "--end", "4.5", "--crf", "30", "--preset", "ultrafast", "--gl", "egl",
                             "--msaa", "0", "--camera", "top", "--no-shadows", "--no-hud", "--no-trail", "-o", "out"});
  EXPECT_EQ(r.width_px, 320);
  EXPECT_EQ(r.height_px, 180);
  EXPECT_EQ(r.fps, 60.0);
  EXPECT_EQ(r.playback_speed, 0.25);
  EXPECT_EQ(r.start_s, 1.0);
  EXPECT_EQ(r.end_s, 4.5);
  EXPECT_EQ(r.crf, 30);
  EXPECT_EQ(r.x264_preset, "ultrafast");
  EXPECT_EQ(r.backend, GlBackendKind::kEgl);
  EXPECT_EQ(r.msaa_samples, 0);
  EXPECT_EQ(r.camera.mode, CameraMode::kTop);
  EXPECT_FALSE(r.shadows || r.hud || r.trail);
}

TEST(RenderOverrides, SlowIsRepeatableSortedAndReplacesTheScenesList) {
  RenderSettings r;
  r.speed_segments = {{1.0, 2.0, 0.1}};  // from the scene: replaced, not merged
  apply_render_overrides(r, {"--slow", "12:14@0.25", "--speed", "2", "--slow", "8:12@0.5"});
  EXPECT_EQ(r.playback_speed, 2.0);
  ASSERT_EQ(r.speed_segments.size(), 2u);
  EXPECT_EQ(r.speed_segments[0].from_s, 8.0);
  EXPECT_EQ(r.speed_segments[0].to_s, 12.0);
  EXPECT_EQ(r.speed_segments[0].speed, 0.5);
  EXPECT_EQ(r.speed_segments[1].from_s, 12.0);
  EXPECT_EQ(r.speed_segments[1].to_s, 14.0);
  EXPECT_EQ(r.speed_segments[1].speed, 0.25);
}

std::string slow_error(const std::vector<std::string>& args) {
  RenderSettings r;
  try {
    apply_render_overrides(r, args);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RenderOverrides, BadSlowSegmentsAreRefusedWithWhatIsAllowed) {
  EXPECT_NE(slow_error({"--slow", "10:8@0.5"}).find("'10:8@0.5' is not allowed; the segment 10:8@0.5 ends before it "
                                                     "starts; write FROM:TO with FROM < TO"), std::string::npos);
  EXPECT_NE(slow_error({"--slow", "8:10@0.5", "--slow", "9:11@2"}).find("'9:11@2' is not allowed; it overlaps --slow "
                                                                         "8:10@0.5"), std::string::npos);
  EXPECT_NE(slow_error({"--slow", "9:11@2", "--slow", "8:10@0.5"}).find("it overlaps --slow 9:11@2"), std::string::npos);
  EXPECT_NE(slow_error({"--slow", "8:10"}).find("expected FROM:TO@SPEED"), std::string::npos);
  EXPECT_NE(slow_error({"--slow", "8@0.5:10"}).find("expected FROM:TO@SPEED"), std::string::npos);
  EXPECT_NE(slow_error({"--slow", "a:10@0.5"}).find("expected a number"), std::string::npos);
  EXPECT_NE(slow_error({"--slow", "8:10@0.001"}).find("0.01 .. 100"), std::string::npos);
  EXPECT_NE(slow_error({"--slow", "8:10@-1"}).find("0.01 .. 100"), std::string::npos);
  EXPECT_EQ(slow_error({"--slow", "8:10@0.5", "--slow", "10:12@0.25"}), "(no error)");  // touching is fine
}

TEST(RenderOverrides, NoFlagsChangeNothing) {
  RenderSettings r;
  r.width_px = 640;
  apply_render_overrides(r, {"scene.yaml", "-o", "out", "--frames"});
  EXPECT_EQ(r.width_px, 640);
  EXPECT_TRUE(r.hud);
}

TEST(RenderOverrides, AaSelectsEveryModeAndMsaaIsMultisamplingOnly) {
  for (const std::string& mode : aa_mode_names()) {
    RenderSettings r;
    apply_render_overrides(r, {"--aa", mode});
    EXPECT_EQ(aa_mode_name(r), mode);
  }
  RenderSettings r;
  apply_render_overrides(r, {"--aa", "fxaa", "--msaa", "4"});
  EXPECT_EQ(aa_mode_name(r), "msaa4");
  apply_render_overrides(r, {"--msaa", "0"});
  EXPECT_EQ(aa_mode_name(r), "none");
}

TEST(RenderOverrides, QualitySetsAaShadowsPresetAndCrfAndTheFlagsWin) {
  RenderSettings draft;
  apply_render_overrides(draft, {"--quality", "draft"});
  EXPECT_EQ(aa_mode_name(draft), "none");
  EXPECT_FALSE(draft.shadows);
  EXPECT_EQ(draft.x264_preset, "ultrafast");
  EXPECT_EQ(draft.crf, 28);
  RenderSettings lecture;
  apply_render_overrides(lecture, {"--quality", "lecture"});
  const RenderSettings defaults;
  EXPECT_EQ(aa_mode_name(lecture), aa_mode_name(defaults));
  EXPECT_EQ(lecture.shadows, defaults.shadows);
  EXPECT_EQ(lecture.x264_preset, defaults.x264_preset);
  EXPECT_EQ(lecture.crf, defaults.crf);
  RenderSettings final_then_crf;  // a flag before --quality still wins
  apply_render_overrides(final_then_crf, {"--crf", "30", "--quality", "final", "--no-shadows"});
  EXPECT_EQ(final_then_crf.crf, 30);
  EXPECT_EQ(final_then_crf.x264_preset, "medium");
  EXPECT_FALSE(final_then_crf.shadows);
}

TEST(RenderOverrides, BadValuesNameTheFlagAndWhatIsAllowed) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--width", "641"}, "option --width: '641' is not allowed; expected an even number"},
      {{"--height", "abc"}, "option --height: 'abc' is not allowed; expected an integer"},
      {{"--fps", "0"}, "option --fps: '0' is not allowed; expected a number > 0"},
      {{"--speed", "fast"}, "option --speed: 'fast' is not allowed; expected a number"},
      {{"--crf", "60"}, "option --crf: '60' is not allowed; expected an integer 0..51"},
      {{"--preset", "quick"}, "option --preset: 'quick' is not allowed; allowed: ultrafast"},
      {{"--gl", "vulkan"}, "allowed: osmesa, egl"},
      {{"--msaa", "16"}, "allowed: 0, 1, 2, 4, 8"},
      {{"--aa", "smaa"}, "option --aa: 'smaa' is not allowed; allowed: none, fxaa, msaa2, msaa4, msaa8, msaa4-whole-frame"},
      {{"--quality", "best"}, "option --quality: 'best' is not allowed; allowed: draft, lecture, final"},
      {{"--camera", "drone"}, "allowed: auto, fixed, follow, orbit, chase, top, side"},
      {{"--start", "5", "--end", "1"}, "must be after the start time"},
      {{"--width"}, "option --width needs a value"},
  };
  for (const auto& [args, expected] : cases) {
    RenderSettings r;
    try {
      apply_render_overrides(r, args);
      ADD_FAILURE() << "no error for " << args[0];
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace rotorlab
