// Scope panels: the panels section, the layout split, curves growing up to the time cursor, and a
// golden frame (tests/render/golden/plot_panels_frame.png).
#include "plot/scope_panels.h"

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "core/yaml/yaml_fields.h"
#include "tests/support/golden.h"
#include "tests/support/test_trajectory.h"

namespace rotorlab {
namespace {

const char* const kWhere = "scene.yaml:3: field 'panels.groups'";

YamlSection section(const std::string& yaml) { return YamlSection(YAML::Load(yaml), "scene.yaml", "panels"); }

std::string error_of(const std::string& yaml) {
  try {
    read_panel_layout(section(yaml));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Pixels of the first palette colour (Okabe-Ito blue) inside a rectangle.
long blue_pixels(const Image& image, int x0, int x1) {
  long n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = x0; x < x1; ++x) {
      const uint8_t* p = image.pixel(x, y);
      if (std::abs(p[0] - 0) < 40 && std::abs(p[1] - 114) < 40 && std::abs(p[2] - 178) < 40) ++n;
    }
  }
  return n;
}

TEST(ScopePanels, DefaultsAndKeys) {
  const PanelLayout d = read_panel_layout(section("{}"));
  EXPECT_EQ(d.side, PanelLayout::Side::kRight);
  EXPECT_EQ(d.groups, (std::vector<std::string>{"position", "attitude", "rotors"}));
  const PanelLayout b = read_panel_layout(section("{layout: bottom, groups: [velocity, thrust], fraction: 0.25}"));
  EXPECT_EQ(b.side, PanelLayout::Side::kBottom);
  EXPECT_EQ(b.groups.size(), 2u);
  EXPECT_DOUBLE_EQ(b.fraction, 0.25);
}

TEST(ScopePanels, BadSectionsNameTheFieldAndWhatIsAllowed) {
  EXPECT_NE(error_of("{layout: left}").find("panels.layout"), std::string::npos);
  EXPECT_NE(error_of("{groups: [postion]}").find("did you mean 'position'"), std::string::npos);
  EXPECT_NE(error_of("{groups: [position, attitude, rotors, rates]}").find("1 to 3"), std::string::npos);
  EXPECT_NE(error_of("{fraction: 0.9}").find("between 0.15 and 0.6"), std::string::npos);
  EXPECT_NE(error_of("{widht: 3}").find("widht"), std::string::npos);
}

TEST(ScopePanels, CommandLineForm) {
  EXPECT_FALSE(parse_panels_option("none", "--panels").enabled);
  const PanelLayout r = parse_panels_option("right", "--panels");
  EXPECT_EQ(r.side, PanelLayout::Side::kRight);
  EXPECT_EQ(r.groups.size(), 3u);
  const PanelLayout b = parse_panels_option("bottom:position,rotors@0.25", "--panels");
  EXPECT_EQ(b.side, PanelLayout::Side::kBottom);
  EXPECT_EQ(b.groups, (std::vector<std::string>{"position", "rotors"}));
  EXPECT_DOUBLE_EQ(b.fraction, 0.25);
  EXPECT_DOUBLE_EQ(parse_panels_option("bottom", "--panels").fraction, 0.3);
  auto error = [](const std::string& spec) {
    try {
      parse_panels_option(spec, "--panels");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("left").find("expected none, or LAYOUT"), std::string::npos);
  EXPECT_NE(error("right:rotor").find("did you mean 'rotors'"), std::string::npos);
  EXPECT_NE(error("right@2").find("0.15 to 0.6"), std::string::npos);
  EXPECT_NE(error("right@x").find("0.15 to 0.6"), std::string::npos);
  EXPECT_NE(error("right:position,attitude,rotors,thrust").find("at most 3"), std::string::npos);
}

TEST(ScopePanels, GroupWithoutColumnsIsAnInputError) {
  const PanelLayout layout = read_panel_layout(section("{groups: [rotors]}"));
  try {
    ScopePanels(layout, testing::analytic_trajectory({"w1", "w2", "w3", "w4"}), kWhere);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.yaml:3: field 'panels.groups': panel 'rotors' cannot be drawn"),
              std::string::npos)
        << e.what();
  }
}

TEST(ScopePanels, ViewRectLeavesRoomForThePanels) {
  const TrajectoryTable table = testing::analytic_trajectory();
  const ScopePanels right(read_panel_layout(section("{fraction: 0.35}")), table, kWhere);
  const PixelRect v = right.view_rect(1280, 720);
  EXPECT_EQ(v.width, 1280 - 448);
  EXPECT_EQ(v.height, 720);
  const ScopePanels bottom(read_panel_layout(section("{layout: bottom, fraction: 0.3}")), table, kWhere);
  EXPECT_EQ(bottom.view_rect(1280, 720).height, 720 - 216);
  EXPECT_EQ(bottom.view_rect(1280, 720).width, 1280);
}

TEST(ScopePanels, CurvesGrowWithTimeAndLeaveTheViewAlone) {
  const ScopePanels panels(read_panel_layout(section("{groups: [position]}")), testing::analytic_trajectory(), kWhere);
  const int view_w = panels.view_rect(640, 360).width;
  Image early(640, 360), late(640, 360), end(640, 360);
  panels.draw(0.0, early);
  panels.draw(2.5, late);
  panels.draw(5.0, end);
  // At t = 0 only the legend's line sample is blue (two character heights long, about 27 x 3 px here); by
  // 2.5 s part of the x curve is drawn, at the end all.
  const long b0 = blue_pixels(early, view_w, 640), b1 = blue_pixels(late, view_w, 640), b2 = blue_pixels(end, view_w, 640);
  EXPECT_LT(b0, 110);
  EXPECT_GT(b1, b0 + 100);
  // After 2.5 s x sits on x_ref, whose darker dashes cover the middle of the blue line: less growth.
  EXPECT_GT(b2, b1 + 50);
  // The 3D view region is not touched.
  for (int y = 0; y < 360; y += 7) EXPECT_EQ(late.pixel(view_w - 1, y)[3], 0);
}

TEST(ScopePanels, TinyFramesStayInsideThePanels) {
  // Margins larger than a panel must not push the axes (or the cursor) outside it.
  const ScopePanels panels(PanelLayout{}, testing::analytic_trajectory(), kWhere);
  for (const auto& [w, h] : {std::pair<int, int>{64, 36}, {320, 180}}) {
    Image frame(w, h);
    panels.draw(2.0, frame);
    const PixelRect v = panels.view_rect(w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < v.width; ++x) ASSERT_EQ(frame.pixel(x, y)[3], 0) << w << "x" << h << " at " << x << "," << y;
    }
  }
}

// Right, 3 groups, fraction 0.35: panels lround(0.35 w) wide and h/3 tall (rows split at i*h/3).
TEST(ScopePanels, FramesTooSmallForAnyPanelAreRefusedNotHandedToPlplot) {
  const PanelLayout layout;
  EXPECT_EQ(panel_size_problem(layout, 64, 36), "");  // 22x12 panels, 42x36 view
  EXPECT_EQ(panel_size_problem(layout, 22, 24), "");  // 8x8 panels, 14x24 view: the minimum
  EXPECT_NE(panel_size_problem(layout, 22, 23), "");  // the first row is 7 px
  EXPECT_NE(panel_size_problem(layout, 20, 24), "");  // lround(7) = 7 px wide
  const std::string tiny = panel_size_problem(layout, 2, 2);
  EXPECT_NE(tiny.find("a 2x2 frame leaves 1x0 px per panel (3 panels"), std::string::npos) << tiny;
  EXPECT_NE(tiny.find("at least 8x8 px"), std::string::npos) << tiny;
  PanelLayout off;
  off.enabled = false;
  EXPECT_EQ(panel_size_problem(off, 2, 2), "") << "no panels, nothing to fit";
  // Drawing anyway leaves the panels out (the view takes the frame) instead of PLplot exit()ing the process.
  const ScopePanels panels(layout, testing::analytic_trajectory(), kWhere);
  Image frame(2, 2);
  EXPECT_NO_THROW(panels.draw(0.0, frame));
  EXPECT_EQ(panels.view_rect(2, 2).width, 2);
}

TEST(ScopePanels, DisabledSectionGivesNoOverlay) {
  const TrajectorySampler sampler(testing::analytic_trajectory(), "analytic");
  EXPECT_EQ(make_scope_panels(section("{enabled: false}"), sampler), nullptr);
  EXPECT_NE(make_scope_panels(section("{groups: [position]}"), sampler), nullptr);
}

TEST(ScopePanels, FrameMatchesGolden) {
  const TrajectorySampler sampler(testing::analytic_trajectory(), "analytic");
  const auto panels = make_scope_panels(section("{groups: [position, rotors]}"), sampler);
  Image frame(640, 360);
  const PixelRect v = panels->view_rect(640, 360);
  for (int y = 0; y < v.height; ++y) {  // stand-in for the 3D view: mid grey
    for (int x = 0; x < v.width; ++x) {
      uint8_t* p = frame.pixel(x, y);
      p[0] = p[1] = p[2] = 90;
      p[3] = 255;
    }
  }
  panels->draw(2.0, frame);
  EXPECT_TRUE(rotorlab::testing::expect_matches_golden(frame, "plot_panels_frame"));
}


TEST(ScopePanels, AFrameShowsOnlyThePanelsItHasReadableRoomFor) {
  PanelLayout layout;  // right, 0.35, position attitude rotors
  // 1280x720: 448 px wide, 240 px each: all three.
  EXPECT_EQ(readable_layout(layout, 1280, 720).groups.size(), 3u);
  EXPECT_EQ(readable_layout_note(layout, 1280, 720), "");
  // 640x360: 224 px wide, room for 360 / 150 = 2 panels of 180 px; the first two are kept.
  const PanelLayout small = readable_layout(layout, 640, 360);
  EXPECT_EQ(small.groups, (std::vector<std::string>{"position", "attitude"}));
  const std::string note = readable_layout_note(layout, 640, 360);
  EXPECT_NE(note.find("room for 2 of the 3 panels"), std::string::npos) << note;
  EXPECT_NE(note.find("left out rotors"), std::string::npos) << note;
  // 480x270: 168 px wide, under the 180 px a tick label and a y label need: no panels, the view takes all.
  EXPECT_FALSE(readable_layout(layout, 480, 270).enabled);
  const ScopePanels panels(layout, testing::analytic_trajectory(), kWhere);
  EXPECT_EQ(panels.view_rect(480, 270).width, 480);
  EXPECT_EQ(panels.view_rect(640, 360).width, 640 - 224);
  // Under the view: 260 px per panel across, 100 px tall.
  layout.side = PanelLayout::Side::kBottom;
  layout.fraction = 0.3;
  EXPECT_EQ(readable_layout(layout, 640, 360).groups.size(), 2u);  // 108 px tall, 640 / 260 = 2
  EXPECT_FALSE(readable_layout(layout, 640, 320).enabled);         // 96 px tall
}

TEST(ScopePanels, TheTimeWindowKeepsTheSamplesItShowsAndOneOnEachSide) {
  ScopeData d;
  d.t_s = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  d.series.push_back({"x", {0, 10, 20, 30, 40, 50}, 0, LineKind::kSolid});
  const ScopeData w = scope_in_window(d, 1.5, 3.5);
  EXPECT_EQ(w.t_s, (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
  EXPECT_EQ(w.series[0].y, (std::vector<double>{10, 20, 30, 40}));
  double lo = 0, hi = 0;
  scope_y_range(w, &lo, &hi);
  EXPECT_GT(lo, 5.0);  // the y axis fits the window (10..40 padded), not the whole run (0..50)
  EXPECT_LT(hi, 45.0);
  EXPECT_EQ(scope_in_window(d, 0.0, 5.0).t_s.size(), 6u);
}

}  // namespace
}  // namespace rotorlab
