#include "render/overlay/hud_overlay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "render/overlay/font_file.h"

namespace rotorlab {
namespace {

// Climbs at 0.5 m/s from 1 m for 10 s (speed 0.5 m/s, altitude 1 + 0.5 t).
TrajectorySampler climb() {
  TrajectoryTable table({"t", "x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz"});
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 10.0;
    table.append({t, 0.0, 0.0, 1.0 + 0.5 * t, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0});
  }
  return TrajectorySampler(std::move(table), "climb.csv");
}

Image sky(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = 90;
      p[1] = static_cast<uint8_t>(100 + (x * 7 + y * 3) % 60);  // not uniform: blending must keep it
      p[2] = 200;
      p[3] = 255;
    }
  }
  return image;
}

struct Change {
  int changed = 0, outside = 0, bright = 0;
};

Change compare(const Image& before, const Image& after, const PixelRect& r) {
  Change c;
  for (int y = 0; y < before.height; ++y) {
    for (int x = 0; x < before.width; ++x) {
      const uint8_t* a = before.pixel(x, y);
      const uint8_t* b = after.pixel(x, y);
      if (!std::equal(a, a + 4, b)) {
        ++c.changed;
        const bool inside = x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
        if (!inside) ++c.outside;
      }
      if (b[0] > 220 && b[1] > 220 && b[2] > 220) ++c.bright;
    }
  }
  return c;
}

TEST(HudOverlay, DrawsOnlyInsideItsCornerPanel) {
  const TrajectorySampler traj = climb();
  const HudOverlay hud(traj, "Lab 2: climb");
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1280, 720}, {1920, 1080}, {320, 180}}) {
    const PixelRect r = hud.panel_rect(w, h);
    ASSERT_GT(r.width * r.height, 0) << w << "x" << h;
    EXPECT_LE(r.x + r.width, w / 2) << "top-left corner, left half";
    EXPECT_LE(r.y + r.height, h / 2 + h / 10) << "top-left corner";
    for (double t : {0.0, 3.3, 10.0}) {
      const Image before = sky(w, h);
      Image after = before;
      hud.draw(t, after);
      const Change c = compare(before, after, r);
      EXPECT_EQ(c.outside, 0) << w << "x" << h << " t=" << t;
      EXPECT_GT(c.changed, r.width * r.height * 8 / 10) << "the translucent panel darkens its area";
      EXPECT_GT(c.bright, 0) << "white text";
      EXPECT_EQ(after.pixel(r.x + r.width / 2, r.y + r.height / 2)[3], 255) << "frame stays opaque";
    }
  }
}

TEST(HudOverlay, TextFollowsTime) {
  const TrajectorySampler traj = climb();
  const HudOverlay hud(traj, "");
  Image a = sky(640, 360), b = sky(640, 360);
  hud.draw(1.0, a);
  hud.draw(2.0, b);
  EXPECT_NE(a.rgba, b.rgba);
  Image c = sky(640, 360);
  hud.draw(1.0, c);
  EXPECT_EQ(a.rgba, c.rgba) << "deterministic";
}

// Pixels of the slow-motion amber (255, 200, 60) as drawn: red high, blue low, green between.
int amber_pixels(const Image& image, const PixelRect& r) {
  int n = 0;
  for (int y = r.y; y < r.y + r.height; ++y) {
    for (int x = r.x; x < r.x + r.width; ++x) {
      const uint8_t* p = image.pixel(x, y);
      n += p[0] > 200 && p[1] > 150 && p[1] < 225 && p[2] < 110;
    }
  }
  return n;
}

TEST(HudOverlay, SlowMotionMarkerShowsOnlyWhileASegmentApplies) {
  EXPECT_EQ(playback_marker({{3.0, 5.0, 0.5}}, 2.999), "");
  EXPECT_EQ(playback_marker({{3.0, 5.0, 0.5}}, 3.0), "0.5\u00d7");
  EXPECT_EQ(playback_marker({{3.0, 5.0, 0.5}, {5.0, 6.0, 0.25}}, 5.0), "0.25\u00d7");
  EXPECT_EQ(playback_marker({{3.0, 5.0, 0.5}}, 5.0), "") << "the segment ends at to_s";

  const TrajectorySampler traj = climb();
  const HudOverlay plain(traj, "Hover"), slow(traj, "Hover", nullptr, {{3.0, 5.0, 0.5}});
  const PixelRect r = slow.panel_rect(1280, 720);
  EXPECT_GT(r.height, plain.panel_rect(1280, 720).height) << "a row is kept for the marker";
  std::map<double, int> amber;
  for (double t : {2.9, 3.0, 4.0, 4.99, 5.0, 7.0}) {
    Image frame = sky(1280, 720);
    slow.draw(t, frame);
    amber[t] = amber_pixels(frame, r);
    EXPECT_EQ(slow.panel_rect(1280, 720).height, r.height) << "the box never changes size";
  }
  // A 29-px "playback 0.5×" is hundreds of pixels; outside the segment there are none.
  EXPECT_EQ(amber[2.9], 0);
  EXPECT_GT(amber[3.0], 200);
  EXPECT_EQ(amber[4.0], amber[3.0]) << "the same marker all through the segment";
  EXPECT_EQ(amber[4.99], amber[3.0]);
  EXPECT_EQ(amber[5.0], 0);
  EXPECT_EQ(amber[7.0], 0);
}

// Pixels of the warning red (255, 110, 90) as drawn: red high, green and blue low and close.
int red_pixels(const Image& image, const PixelRect& r) {
  int n = 0;
  for (int y = r.y; y < r.y + r.height; ++y) {
    for (int x = r.x; x < r.x + r.width; ++x) {
      const uint8_t* p = image.pixel(x, y);
      n += p[0] > 200 && p[1] < 150 && p[2] < 140 && p[1] > 60;
    }
  }
  return n;
}

TEST(HudOverlay, AFlightCheckWarningShowsFromTheMomentItHappens) {
  // A crash at 4 s (the flight checks' first row that breaks the rule): no warning before, "crashed 7.1 m/s"
  // in red from then on, in a row kept for the whole video.
  const TrajectorySampler traj = climb();
  const HudOverlay plain(traj, "Hover"), warned(traj, "Hover", nullptr, {}, {}, {{4.0, "crashed", "7.1 m/s"}});
  const PixelRect r = warned.panel_rect(1280, 720);
  EXPECT_GT(r.height, plain.panel_rect(1280, 720).height) << "a row is kept for the warning";
  std::map<double, int> red;
  for (double t : {0.0, 3.99, 4.0, 9.0}) {
    Image frame = sky(1280, 720);
    warned.draw(t, frame);
    red[t] = red_pixels(frame, r);
  }
  EXPECT_EQ(red[0.0], 0);
  EXPECT_EQ(red[3.99], 0);
  EXPECT_GT(red[4.0], 200) << "a 29-px \"crashed 7.1 m/s\" is hundreds of pixels";
  EXPECT_EQ(red[9.0], red[4.0]) << "it stays: the crash happened";
}

TEST(HudOverlay, ScalesWithFrameHeight) {
  // Text at ~4% of the frame height (>= 29 px at 720p), never below 10 px.
  EXPECT_GE(hud_font_px(720), 28);
  EXPECT_GE(hud_font_px(1080), 42);
  EXPECT_EQ(hud_font_px(180), 10);
  const TrajectorySampler traj = climb();
  const HudOverlay hud(traj, "Hover");
  const double ratio = static_cast<double>(hud.panel_rect(1920, 1080).height) / hud.panel_rect(1280, 720).height;
  EXPECT_NEAR(ratio, 1.5, 0.1);
}

TEST(HudOverlay, LongTitlesAreShortenedToFit) {
  const TrajectorySampler traj = climb();
  const HudOverlay hud(traj, std::string(200, 'W'));
  const PixelRect r = hud.panel_rect(1280, 720);
  EXPECT_LE(r.x + r.width, 1280 / 2);
  Image before = sky(1280, 720), after = before;
  hud.draw(0.0, after);
  EXPECT_EQ(compare(before, after, r).outside, 0);
}

// Panels on the right (35 %): the 3D view is the left 65 % of the frame.
class PanelsOnTheRight : public FrameOverlay {
 public:
  PixelRect view_rect(int w, int h) const override { return {0, 0, static_cast<int>(0.65 * w), h}; }
  void draw(double, Image&) const override {}
};

TEST(HudOverlay, TitlesWrapWithinAThirdOfANarrowViewInsteadOfBeingCut) {
  // 1920x1080 with panels: the 3D view the HUD sits in is 1248 px wide.
  const TrajectorySampler traj = climb();
  const std::string title = "Hexarotor square (cascade PID, 1 m/s legs)";
  const PanelsOnTheRight panels;
  const HudOverlay hud(traj, title, &panels);
  const std::vector<std::string> lines = hud.title_lines(1920, 1080);
  ASSERT_GE(lines.size(), 2u);
  ASSERT_LE(lines.size(), 3u);
  std::string joined = lines[0];
  for (size_t i = 1; i < lines.size(); ++i) joined += " " + lines[i];
  EXPECT_EQ(joined, title) << "every word shown, none cut";
  const PixelRect r = hud.panel_rect(1920, 1080);
  EXPECT_LE(r.width, 0.36 * 1248) << "the box leaves most of the view to the flight";
  Image before = sky(1920, 1080), after = before;
  hud.draw(0.0, after);
  EXPECT_EQ(compare(before, after, r).outside, 0) << "both title lines inside the box";
}

TEST(HudOverlay, FileNameTitlesWrapAfterUnderscoresAndNumbersKeepTheirUnits) {
  // The shipped scenes' titles at 1280x720 with panels (a 832 px view): a file name without spaces wraps
  // after an underscore instead of losing its last word ("aerial_manipulator_co..."), and a value is never
  // parted from its unit.
  const TrajectorySampler traj = climb();
  const PanelsOnTheRight panels;
  for (const std::string title : {"aerial_manipulator_compensated", "tilted_hexa_fully_actuated"}) {
    const std::vector<std::string> lines = HudOverlay(traj, title, &panels).title_lines(1280, 720);
    ASSERT_GE(lines.size(), 2u) << title;
    std::string joined;
    for (const std::string& l : lines) {
      EXPECT_EQ(l.find("\u2026"), std::string::npos) << l;
      EXPECT_TRUE(joined.empty() || joined.back() == '_') << "broken after an underscore: " << joined;
      joined += l;
    }
    EXPECT_EQ(joined, title);
  }
  for (int width_px : {300, 200, 150, 120}) {  // the unit stays with its number however narrow
    const HudTitle t = fit_hud_title("1-cosine gust, 6 m/s", 20, width_px);
    for (const std::string& l : t.lines) EXPECT_NE(l.substr(l.size() - 1), "6") << width_px << ": '" << l << "'";
  }
}

TEST(HudOverlay, SeveralRunsGetARowEachWithTheirLabelInTheirColour) {
  // Three runs in one view: the time, then one row per run instead of the first run's altitude and speed:
  // a box one text line taller than one run's (4 rows, not 3), each run's label drawn in its colour.
  const TrajectorySampler a = climb(), b = climb(), c = climb();
  const std::vector<HudRun> runs = {{"pid", &a, Rgba{255, 60, 60, 255}}, {"lqr", &b, Rgba{60, 255, 60, 255}},
                                    {"mpc", &c, Rgba{60, 60, 255, 255}}};
  const HudOverlay one(a, "pid vs lqr vs mpc"), several(a, "pid vs lqr vs mpc", nullptr, {}, runs);
  const PixelRect r1 = one.panel_rect(1280, 720), r3 = several.panel_rect(1280, 720);
  const TextRenderer text(font_file("DejaVu Sans", false), hud_font_px(1280, 720));
  EXPECT_EQ(r3.height - r1.height, text.line_height_px());
  Image frame = sky(1280, 720);
  several.draw(2.0, frame);
  for (const HudRun& run : runs) {
    int pixels = 0;
    for (int y = r3.y; y < r3.y + r3.height; ++y) {
      for (int x = r3.x; x < r3.x + r3.width; ++x) {
        const uint8_t* p = frame.pixel(x, y);
        pixels += std::abs(p[0] - run.color.r) < 30 && std::abs(p[1] - run.color.g) < 30 && std::abs(p[2] - run.color.b) < 30;
      }
    }
    EXPECT_GT(pixels, 15) << run.label;
  }
}

TEST(HudOverlay, ShortTitlesKeepOneLineAndTheBoxFitsTheValues) {
  const TrajectorySampler traj = climb();
  const HudOverlay titled(traj, "Hover"), untitled(traj, "");
  EXPECT_EQ(titled.title_lines(1280, 720), std::vector<std::string>{"Hover"});
  // "Hover" is narrower than the value rows: the box is exactly as wide as without a title.
  EXPECT_EQ(titled.panel_rect(1280, 720).width, untitled.panel_rect(1280, 720).width);
  EXPECT_LT(untitled.panel_rect(1280, 720).width, 0.3 * 1280);
}

TEST(HudOverlay, TooSmallFramesAreLeftAlone) {
  const TrajectorySampler traj = climb();
  const HudOverlay hud(traj, "x");
  Image before = sky(40, 20), after = before;
  hud.draw(0.0, after);
  EXPECT_EQ(before.rgba, after.rgba);
}

TEST(HudOverlay, TurnedOffDrawsNothing) {
  const TrajectorySampler traj = climb();
  RenderSettings settings;
  settings.hud = false;
  const auto overlay = make_hud_overlay(settings, traj, "title");
  Image before = sky(320, 180), after = before;
  overlay->draw(1.0, after);
  EXPECT_EQ(before.rgba, after.rgba);
  const PixelRect whole = overlay->view_rect(320, 180);
  EXPECT_EQ(whole.width, 320);
  settings.hud = true;
  Image on = before;
  make_hud_overlay(settings, traj, "title")->draw(1.0, on);
  EXPECT_NE(before.rgba, on.rgba);
}

}  // namespace
}  // namespace rotorlab
