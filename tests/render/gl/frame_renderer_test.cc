// FrameRenderer: what the image shows, checked against geometry worked out by hand (camera, sun, axes).
#include "render/gl/frame_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/input_error.h"
#include "render/gl/gl_device.h"
#include "render/image/image_compare.h"
#include "render/settings/render_overrides.h"
#include "render/view/demo_flight.h"

namespace rotorlab {
namespace {

constexpr int kW = 160, kH = 120;

RenderSettings small_settings(GlBackendKind backend = GlBackendKind::kOsmesa) {
  RenderSettings s;
  s.backend = backend;
  s.width_px = kW;
  s.height_px = kH;
  s.reference_path = false;
  return s;
}

CameraPose looking_down_at(const Eigen::Vector3d& p, double height_m) {
  CameraPose c;
  c.eye_m = p + Eigen::Vector3d(0, 0, height_m);
  c.target_m = p;
  c.up = Eigen::Vector3d::UnitY();  // image up = +y, so image right = +x
  c.fov_deg = 40.0;
  return c;
}

double luminance(const Image& im, int x, int y) {
  const uint8_t* p = im.pixel(x, y);
  return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

TEST(FrameRenderer, TopRowIsSkyAndBottomRowIsGroundWhenLookingAtTheHorizon) {
  const TrajectorySampler traj(hover_table({0, 0, 1}, {0, 0, 0}, 4, 600.0), "hover");
  FrameRenderer r(small_settings(), demo_airframe("quad_x"), traj);
  CameraPose c;
  c.eye_m = {-6, 0, 1.0};
  c.target_m = {0, 0, 1.0};  // horizontal view: horizon across the middle
  Image im;
  r.render(0.5, c, kW, kH, im);
  ASSERT_EQ(im.width, kW);
  ASSERT_EQ(im.height, kH);
  const uint8_t* sky = im.pixel(5, 2);
  const uint8_t* ground = im.pixel(5, kH - 3);
  EXPECT_GT(sky[2], sky[0] + 30) << "sky is blue above";  // zenith-ward colour is blue
  EXPECT_LT(std::abs(int(ground[0]) - int(ground[2])), 30) << "ground is a neutral grey";
  EXPECT_EQ(sky[3], 255);
}

TEST(FrameRenderer, AirframeAppearsWhereTheCameraLooksAndItsShadowWhereTheSunCasts) {
  const Eigen::Vector3d hover(1.0, 2.0, 1.0);
  const TrajectorySampler traj(hover_table(hover, {0, 0, 0}, 4, 600.0), "hover");
  const Airframe airframe = demo_airframe("quad_x");
  // Shadow of the hub: along -sun from the airframe to z = 0.
  const Eigen::Vector3d sun = sun_direction();
  const Eigen::Vector3d shadow = hover - sun * (hover.z() / sun.z());
  Image lit, unlit, body;
  RenderSettings s = small_settings();
  {
    FrameRenderer r(s, airframe, traj);
    r.render(0.5, looking_down_at(shadow, 3.0), kW, kH, lit);
    r.render(0.5, looking_down_at(hover, 2.0), kW, kH, body);
  }
  s.shadows = false;
  FrameRenderer r(s, airframe, traj);
  r.render(0.5, looking_down_at(shadow, 3.0), kW, kH, unlit);
  // The body (dark graphite) is in the image centre; the ground around it is light.
  EXPECT_LT(luminance(body, kW / 2, kH / 2), 90.0);
  EXPECT_GT(luminance(body, 3, 3), 150.0);
  // The body's shadow darkens the ground at the computed point; without shadows it stays light.
  EXPECT_LT(luminance(lit, kW / 2, kH / 2), 0.8 * luminance(unlit, kW / 2, kH / 2));
  EXPECT_GT(luminance(unlit, kW / 2, kH / 2), 150.0);
}

// How much darker the shadowed image is than the unshadowed one: the sum over pixels of the fraction of
// light taken away (a soft edge counts in part), so it changes smoothly as the view moves.
double shadow_mass_px(const Image& shadowed, const Image& unshadowed) {
  double mass = 0.0;
  for (int y = 0; y < shadowed.height; ++y) {
    for (int x = 0; x < shadowed.width; ++x) {
      const double lit = luminance(unshadowed, x, y);
      if (lit > 1.0) mass += std::clamp(1.0 - luminance(shadowed, x, y) / lit, 0.0, 1.0);
    }
  }
  return mass;
}

TEST(FrameRenderer, ShadowUnderAHoverStaysOnEveryFrameOfAMovingCamera) {
  // A hover seen by a camera circling the shadow slowly (0.6 degrees a frame, like a follow or orbit camera):
  // the shadow's footprint in the image hardly changes between frames, so it may not flicker. Away from
  // the world axes so that only the airframe casts.
  const Eigen::Vector3d hover(3.0, 3.0, 1.0);
  const TrajectorySampler traj(hover_table(hover, {0, 0, 0}, 4, 600.0), "hover");
  const Eigen::Vector3d sun = sun_direction();
  const Eigen::Vector3d shadow = hover - sun * (hover.z() / sun.z());
  RenderSettings s = small_settings();
  s.trail = false;
  constexpr int kWide = 320, kTall = 240, kFrames = 60;
  FrameRenderer with(s, demo_airframe("quad_x"), traj);
  s.shadows = false;
  FrameRenderer without(s, demo_airframe("quad_x"), traj);
  Image lit, unlit;
  std::vector<double> mass_px;
  for (int k = 0; k < kFrames; ++k) {
    const double azimuth_rad = (200.0 + 0.6 * k) * M_PI / 180.0;
    CameraPose c;
    c.eye_m = shadow + Eigen::Vector3d(3.0 * std::cos(azimuth_rad), 3.0 * std::sin(azimuth_rad), 2.0);
    c.target_m = shadow;
    const double t_s = 0.5 + k / 30.0;
    with.render(t_s, c, kWide, kTall, lit);
    without.render(t_s, c, kWide, kTall, unlit);
    mass_px.push_back(shadow_mass_px(lit, unlit));
  }
  // Four arms, a body and four propeller discs about 0.5 m across, 3.6 m away: hundreds of pixels.
  for (int k = 0; k < kFrames; ++k) EXPECT_GT(mass_px[k], 200.0) << "frame " << k;
  for (int k = 1; k < kFrames; ++k) {
    EXPECT_NEAR(mass_px[k], mass_px[k - 1], 0.03 * mass_px[k - 1]) << "frame " << k;
  }
}

// A hover as the simulator logs it: many rows at one point and its reference held there (x_ref, y_ref,
// z_ref), so the flown and the reference paths are each a single point repeated.
TrajectoryTable held_hover_table(const Eigen::Vector3d& p_m, double duration_s) {
  TrajectoryTable table({"t", "x", "y", "z", "roll", "pitch", "yaw", "w1", "w2", "w3", "w4", "x_ref", "y_ref", "z_ref"});
  for (int k = 0; k <= int(duration_s * 100.0); ++k) {
    table.append({0.01 * k, p_m.x(), p_m.y(), p_m.z(), 0, 0, 0, 600, 600, 600, 600, p_m.x(), p_m.y(), p_m.z()});
  }
  return table;
}

// Pixels per square metre of ground around `p_m` in a width x height image from `camera` (the projected
// area of a 10 cm square there).
double ground_px_per_m2(const CameraPose& camera, const Eigen::Vector3d& p_m, int width_px, int height_px) {
  const Eigen::Matrix4f vp = projection_matrix(camera, double(width_px) / height_px, 0.05, 100.0) * view_matrix(camera);
  const auto screen = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector4f c = vp * q.cast<float>().homogeneous();
    return Eigen::Vector2d(0.5 * width_px * c.x() / c.w(), 0.5 * height_px * c.y() / c.w());
  };
  const Eigen::Vector2d o = screen(p_m), dx = screen(p_m + Eigen::Vector3d(0.1, 0, 0)) - o,
                        dy = screen(p_m + Eigen::Vector3d(0, 0.1, 0)) - o;
  return std::abs(dx.x() * dy.y() - dx.y() * dy.x()) / 0.01;
}

TEST(FrameRenderer, AHoverWithItsReferenceHeldCastsAShadowFromEveryCameraThatSeesTheGround) {
  // The paths of a hover are one point each: their tubes have no direction, and must neither vanish nor
  // take the shadows with them. Every camera mode but side (which sees the ground edge-on) shows the shadow:
  // at least a third of the airframe's footprint, four propeller discs of radius 0.12 m (0.18 m^2) projected
  // where the sun casts it.
  const Eigen::Vector3d hover(0.0, 0.0, 1.0);
  const TrajectorySampler traj(held_hover_table(hover, 2.0), "hover");
  const Airframe airframe = demo_airframe("quad_x");
  const Eigen::Vector3d sun = sun_direction();
  const Eigen::Vector3d shadow = hover - sun * (hover.z() / sun.z());
  RenderSettings s = small_settings();
  s.reference_path = true;  // as a scene draws it
  s.world_axes = false;     // only the airframe casts
  constexpr int kWide = 320, kTall = 240;
  FrameRenderer with(s, airframe, traj);
  s.shadows = false;
  FrameRenderer without(s, airframe, traj);
  for (CameraMode mode : {CameraMode::kAuto, CameraMode::kFixed, CameraMode::kFollow, CameraMode::kOrbit,
                          CameraMode::kChase, CameraMode::kTop}) {
    CameraSettings cs;
    cs.mode = mode;
    const CameraPose c = CameraRig(cs, traj, 0.3).at(1.0);
    Image lit, unlit;
    with.render(1.0, c, kWide, kTall, lit);
    without.render(1.0, c, kWide, kTall, unlit);
    const double footprint_px = 4.0 * M_PI * 0.12 * 0.12 * ground_px_per_m2(c, shadow, kWide, kTall);
    EXPECT_GT(shadow_mass_px(lit, unlit), footprint_px / 3.0) << "camera mode " << int(mode);
  }
}

TEST(FrameRenderer, WorldXAxisIsRedAndPointsRightWhenSeenFromBelowY) {
  const TrajectorySampler traj(hover_table({0, 0, 5}, {0, 0, 0}, 4, 600.0), "hover");
  RenderSettings s = small_settings();
  s.trail = false;
  s.world_axes_position_m = Eigen::Vector3d::Zero();
  s.world_axes_length_m = 1.0;
  FrameRenderer r(s, demo_airframe("quad_x"), traj);
  CameraPose c;
  c.eye_m = {0.5, -3.0, 0.6};  // looking along +y: +x is to the right
  c.target_m = {0.5, 0, 0.2};
  Image im;
  r.render(0.5, c, kW, kH, im);
  double red_x = 0, red_n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const uint8_t* p = im.pixel(x, y);
      if (p[0] > 140 && p[1] < 90 && p[2] < 90) {
        red_x += x;
        ++red_n;
      }
    }
  }
  ASSERT_GT(red_n, 10);
  // The origin projects left of the image centre (camera is at x = 0.5); the arrow spans x in [0, 1] m,
  // so its red pixels lie around the centre column, right of the origin's column (about 0.27 kW here).
  EXPECT_GT(red_x / red_n, 0.35 * kW);
}

TEST(FrameRenderer, ImagesHaveTheRequestedSizeAndHideDefaultAirframeHidesIt) {
  // Away from the world axes at the origin.
  const TrajectorySampler traj(hover_table({3, 3, 1}, {0, 0, 0}, 4, 600.0), "hover");
  RenderSettings s = small_settings();
  s.hide_default_airframe = true;
  FrameRenderer r(s, demo_airframe("quad_x"), traj);
  Image im;
  r.render(0.5, looking_down_at({3, 3, 1}, 2.0), 64, 48, im);
  EXPECT_EQ(im.width, 64);
  EXPECT_EQ(im.height, 48);
  EXPECT_GT(luminance(im, 32, 24), 150.0);  // ground, no body
}

// Centres of the runs of pixels, in the middle row, darker than the row's brightest by 12 levels: the ground
// grid's lines x = const where the view looks straight down.
std::vector<double> dark_run_centres(const Image& im) {
  const int y = kH / 2;
  double brightest = 0.0;
  for (int x = 0; x < kW; ++x) brightest = std::max(brightest, luminance(im, x, y));
  std::vector<double> centres;
  int start = -1;
  for (int x = 0; x <= kW; ++x) {
    const bool dark = x < kW && luminance(im, x, y) <= brightest - 12.0;
    if (dark && start < 0) start = x;
    if (!dark && start >= 0) {
      centres.push_back(0.5 * (start + x));  // pixel centres start + 0.5 .. x - 0.5
      start = -1;
    }
  }
  return centres;
}

TEST(FrameRenderer, AGroundMovedToItsHeightIsDrawnThere) {
  // Seen straight down from z = 3 m above x = 0.5, the grid line x = n (metres) lies f (n - 0.5) / (3 - h)
  // pixels right of the centre (pinhole: f = (kH / 2) / tan(fov / 2)): lines 1 m apart are 55 px apart for
  // a ground at h = 0, 82 px at h = 1 and 41 px at h = -1 (where x = -1 and 2 come into view too). Before the
  // ground was drawn at its height, every h gave the h = 0 picture.
  const TrajectorySampler traj(hover_table({20, 20, 5}, {0, 0, 0}, 4, 600.0), "hover");  // out of view
  const double f_px = 0.5 * kH / std::tan(20.0 * M_PI / 180.0);
  for (double h : {0.0, 1.0, -1.0}) {
    RenderSettings s = small_settings();
    s.trail = false;
    s.world_axes = false;
    s.shadows = false;
    s.ground_height_m = h;
    FrameRenderer r(s, demo_airframe("quad_x"), traj);
    CameraPose c;
    c.eye_m = {0.5, 0.3, 3.0};  // the middle row looks at y = 0.3, between the lines y = 0 and y = 1
    c.target_m = {0.5, 0.3, 0.0};
    c.up = Eigen::Vector3d::UnitY();
    c.fov_deg = 40.0;
    Image im;
    r.render(0.5, c, kW, kH, im);
    std::vector<double> expected;
    for (int n = -3; n <= 4; ++n) {
      const double column = 0.5 * kW + f_px * (n - 0.5) / (3.0 - h);
      if (column > 2.0 && column < kW - 2.0) expected.push_back(column);
    }
    const std::vector<double> found = dark_run_centres(im);
    ASSERT_EQ(found.size(), expected.size()) << "h = " << h;
    for (size_t i = 0; i < found.size(); ++i) EXPECT_NEAR(found[i], expected[i], 1.0) << "h = " << h << ", line " << i;
  }
}

TEST(FrameRenderer, OsmesaAndEglDrawTheSameImage) {
  const TrajectorySampler traj(demo_flight_table({}), "demo");
  CameraPose c;
  c.eye_m = {-5, -6, 4};
  c.target_m = {-1, 0, 1};
  Image a, b;
  FrameRenderer(small_settings(GlBackendKind::kOsmesa), demo_airframe("quad_x"), traj).render(6.0, c, kW, kH, a);
  FrameRenderer(small_settings(GlBackendKind::kEgl), demo_airframe("quad_x"), traj).render(6.0, c, kW, kH, b);
  const CompareResult result = compare_images(a, b);
  EXPECT_TRUE(result.matches) << result.summary();
}

TEST(FrameRenderer, TwoBladePropellersLookTheSameAfterHalfATurnAndDifferentAfterAQuarter) {
  // 2 rad/s: 0.07 rad per frame at 30 fps, so blades are drawn. Half a turn takes pi/2 s.
  const Eigen::Vector3d hover(2, 2, 1);
  const TrajectorySampler traj(hover_table(hover, {0, 0, 0}, 4, 2.0, 4.0), "hover");
  RenderSettings s = small_settings();
  s.trail = false;
  FrameRenderer r(s, demo_airframe("quad_x"), traj);
  const CameraPose c = looking_down_at(hover, 1.2);
  Image a, half_turn, quarter_turn;
  r.render(0.5, c, kW, kH, a);
  r.render(0.5 + M_PI / 2, c, kW, kH, half_turn);
  r.render(0.5 + M_PI / 4, c, kW, kH, quarter_turn);
  EXPECT_TRUE(compare_images(half_turn, a, {4, 0.0005}).matches) << compare_images(half_turn, a).summary();
  EXPECT_FALSE(compare_images(quarter_turn, a).matches) << "blades must have moved";
}

TEST(FrameRenderer, MultisamplingGivesEdgePixelsIntermediateTones) {
  // A black box rotated 30 degrees, seen from above: with 4 samples its edge pixels blend with the ground.
  const TrajectorySampler traj(hover_table({-20, -20, 1}, {0, 0, 0}, 4, 600.0), "far away");
  RenderSettings s = small_settings();
  s.trail = false;
  s.shadows = false;
  Obstacle box;
  box.position_m = {7.5, 7.5, 0.25};
  box.size_m = {2.0, 2.0, 0.5};
  box.roll_pitch_yaw_rad = {0, 0, 0.5};
  box.color_rgb = {0.02, 0.02, 0.02};
  s.world = {box};
  const CameraPose c = looking_down_at({7.5, 7.5, 0.5}, 5.5);
  auto render = [&](int samples) {
    s.msaa_samples = samples;
    Image im;
    FrameRenderer(s, demo_airframe("quad_x"), traj).render(0.0, c, 320, 240, im);
    return im;
  };
  const Image one = render(1), four = render(4);
  int blended = 0, hard_in_one = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const double l1 = luminance(one, x, y), l4 = luminance(four, x, y);
      if (std::abs(l1 - l4) < 30) continue;  // same in both: not a geometric edge
      ++hard_in_one;
      if (l4 > 40 && l4 < 160) ++blended;
    }
  }
  // The box outline is about 4 x 2 m at 240 px per 4 m: some 480 edge pixels.
  EXPECT_GT(blended, 150);
  EXPECT_GT(blended, hard_in_one / 2);
}

TEST(FrameRenderer, MissingPartMeshIsAnInputErrorNamingTheFile) {
  const TrajectorySampler traj(hover_table({0, 0, 1}, {0, 0, 0}, 4, 600.0), "hover");
  RenderSettings s = small_settings();
  PartSettings p;
  p.name = "rig";
  p.mesh_file = "no_such_rig.stl";
  s.parts.push_back(p);
  s.scene_dir = "/tmp";
  try {
    FrameRenderer r(s, demo_airframe("quad_x"), traj);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/no_such_rig.stl"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

// The kept background (sky and unshadowed ground, copied back while the camera stands still) must give the
// very pixels a renderer drawing everything afresh gives: a frame after frames from the same camera, after a
// moved camera, and back again, in every AA mode that keeps it (the airframe and its shadow move between
// the frames, so a background that kept the last frame's meshes or shadow would show).
TEST(FrameRendererBackground, StillCameraFramesEqualFreshlyDrawnOnes) {
  const TrajectorySampler traj(demo_flight_table({}), "flight");
  CameraPose still;
  still.eye_m = {-5, -6, 4};
  still.target_m = {0, 0, 1};
  CameraPose moved = still;
  moved.eye_m.x() += 0.7;
  for (const char* aa : {"msaa4", "none", "fxaa"}) {
    RenderSettings s = small_settings();
    set_aa_mode(s, aa);
    GlDevice device(s.backend);  // its shaders serve both renderers; each has its own targets
    FrameRenderer kept(device, s, demo_airframe("quad_x"), traj);
    Image a, b;
    const std::vector<std::pair<double, const CameraPose*>> frames = {
        {0.5, &still}, {1.5, &still}, {3.0, &moved}, {3.5, &still}, {4.0, &still}};
    for (const auto& [t, camera] : frames) {
      kept.render(t, *camera, kW, kH, a);
      FrameRenderer fresh(device, s, demo_airframe("quad_x"), traj);
      fresh.render(t, *camera, kW, kH, b);
      EXPECT_EQ(a.rgba, b.rgba) << aa << " at t = " << t;
    }
  }
}

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

// The layered MSAA (only the meshes' rectangles multisampled, copied in and resolved by shaders) gives
// what multisampling the whole frame gives, where the driver resolves it: the ground and sky are shaded once
// a pixel either way. Frames of a moving camera with the trail and the reference path across them (dozens
// of rectangles). Measured: at most 1 of 255 in 4-8 of the 57 600 pixels; a resolve that reads one sample
// differs by up to 150 levels in 700-1200 pixels.
TEST(FrameRendererLayer, MultisampledLayerGivesTheWholeFrameMultisampledPicture) {
  const TrajectorySampler traj(demo_flight_table({}), "flight");
  constexpr int kLayerW = 320, kLayerH = 180;
  RenderSettings layered = small_settings();
  layered.reference_path = true;
  RenderSettings whole = layered;
  whole.msaa_whole_frame = true;
  GlDevice device(layered.backend);
  FrameRenderer a(device, layered, demo_airframe("quad_x"), traj), b(device, whole, demo_airframe("quad_x"), traj);
  Image ia, ib;
  for (double t : {1.5, 3.0, 4.5}) {
    const Eigen::Vector3d p = traj.at(t).position_m;
    CameraPose camera;
    camera.eye_m = p + Eigen::Vector3d(-1.2, -1.6, 0.9);
    camera.target_m = p;
    a.render(t, camera, kLayerW, kLayerH, ia);
    b.render(t, camera, kLayerW, kLayerH, ib);
    int differ = 0, largest = 0;
    for (size_t i = 0; i < ia.rgba.size(); i += 4) {
      int d = 0;
      for (size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int(ia.rgba[i + c]) - int(ib.rgba[i + c])));
      differ += d > 0;
      largest = std::max(largest, d);
    }
    EXPECT_LE(largest, 1) << "t = " << t;
    EXPECT_LT(differ, kLayerW * kLayerH / 2000) << "t = " << t;  // under 0.05 % of the pixels
  }
}

// Layered MSAA in bands (a multisampled buffer of fewer rows than a large frame, the layer drawn band by band)
// must give the picture of the one-band render: every band copied from the base, drawn with the meshes in the
// right rows and resolved back. Only rasterisation rounding may differ (the viewport is shifted by whole rows):
// a few edge pixels, never a missing or displaced part.
TEST(FrameRendererBands, BandedLayerGivesTheOneBandPicture) {
  const TrajectorySampler traj(demo_flight_table({}), "flight");
  CameraPose camera;
  camera.eye_m = {-3, -3.5, 2.5};
  camera.target_m = {0, 0, 1};
  constexpr int kBandW = 320, kBandH = 180;
  RenderSettings one = small_settings();
  RenderSettings banded = one;
  banded.msaa_layer_max_pixels = kBandW * 13;  // 13-row bands: 14 of them over the whole frame
  GlDevice device(one.backend);
  FrameRenderer a(device, one, demo_airframe("quad_x"), traj), b(device, banded, demo_airframe("quad_x"), traj);
  Image ia, ib;
  for (double t : {0.5, 2.0, 3.5}) {
    a.render(t, camera, kBandW, kBandH, ia);
    b.render(t, camera, kBandW, kBandH, ib);
    int differ = 0;
    for (size_t i = 0; i < ia.rgba.size(); i += 4) {
      differ += std::abs(int(ia.rgba[i]) - int(ib.rgba[i])) + std::abs(int(ia.rgba[i + 1]) - int(ib.rgba[i + 1])) +
                    std::abs(int(ia.rgba[i + 2]) - int(ib.rgba[i + 2])) > 0;
    }
    // Measured: 2-3 pixels and 96-98 dB; a band drawn in the wrong rows gives ~400 pixels and ~30 dB.
    EXPECT_LT(differ, kBandW * kBandH / 2000) << "t = " << t;  // under 0.05 % of the pixels
    EXPECT_GT(psnr_db(ia, ib), 70.0) << "t = " << t;
  }
}

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

// The demo flight moved by `dx_m` along x (another run beside it).
TrajectoryTable shifted(const TrajectoryTable& table, double dx_m) {
  TrajectoryTable out(table.columns());
  const size_t x = *table.index("x");
  for (size_t r = 0; r < table.rows(); ++r) {
    std::vector<double> row;
    for (size_t c = 0; c < table.columns().size(); ++c) row.push_back(table.column(c)[r] + (c == x ? dx_m : 0.0));
    out.append(row);
  }
  return out;
}

// Pixels of `a` and `b` that differ (any channel).
int differing_pixels(const Image& a, const Image& b) {
  int n = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) n += !std::equal(&a.rgba[i], &a.rgba[i] + 4, &b.rgba[i]);
  return n;
}

// A still camera keeps the static part of the frame and redraws only the rectangles that changed: the
// moving airframe with its shadow, and the trail's new segments with theirs. Every frame must be the very
// picture one pass over the whole frame gives (keep_still_frame off), byte for byte: frames 1/30 s apart
// (the trail gains a segment every frame or two) and a second apart (many segments at once), while the airframe's shadow crosses a box on the ground
// (t = 5.5-6.3 s: the box's top is a receiver of a moving shadow, the box a static caster whose shadow
// falls on the ground and on the airframe), after a moved camera and back, with another run in the view
// (two moving rectangles, a second trail), in every AA mode that keeps the frame, and with the multisampled
// layer in bands (1080p's way), and back in time (a shorter trail). The shadows' rectangles are split per
// receiver (the ground under the casters, the trail's and reference's runs of segments, the box): leaving
// out the receivers' rectangles, or the ground's, fails this test.
TEST(FrameRendererDamage, StillCameraFramesEqualOnePassFrames) {
  const TrajectoryTable table = demo_flight_table({});
  const TrajectorySampler traj(table, "flight");
  const TrajectorySampler beside(shifted(table, 1.2), "beside");
  CameraPose still;
  still.eye_m = {-6.0, -4.0, 3.0};
  still.target_m = {-3.0, 0.3, 0.8};
  CameraPose moved = still;
  moved.eye_m.x() += 0.4;
  std::vector<std::pair<double, const CameraPose*>> frames;
  for (int k = 0; k < 8; ++k) frames.push_back({2.0 + k / 30.0, &still});
  frames.push_back({4.0, &moved});
  for (int k = 0; k < 24; ++k) frames.push_back({5.5 + k / 30.0, &still});
  frames.push_back({7.0, &still});  // a second on: many new segments at once, their shadow far behind
  frames.push_back({8.0, &still});
  frames.push_back({6.5, &still});  // back in time: a shorter trail (drawn afresh: its shadow is in the kept map)
  // The lap over the take-off's column: that old stretch left out near the airframe, the trail in two runs.
  for (int k = 0; k < 6; ++k) frames.push_back({9.75 + k / 30.0, &still});
  Obstacle box;
  box.position_m = {-3.2, 0.35, 0.3};
  box.size_m = {1.2, 1.2, 0.6};
  box.color_rgb = {0.7, 0.3, 0.2};
  constexpr int kDw = 320, kDh = 180;
  struct Case {
    const char* aa;
    int layer_rows;  // 0: one band
    bool companion;
  };
  for (const Case& c : {Case{"msaa4", 0, false}, Case{"none", 0, false}, Case{"fxaa", 0, false},
                        Case{"msaa4", 37, false}, Case{"msaa4", 0, true}}) {
    RenderSettings s = small_settings();
    set_aa_mode(s, c.aa);
    s.reference_path = true;
    s.trail_radius_m = 0.04;  // a shadow of a few pixels
    s.world = {box};
    if (c.layer_rows > 0) s.msaa_layer_max_pixels = kDw * c.layer_rows;
    RenderSettings one_pass = s;
    one_pass.keep_still_frame = false;
    std::vector<OverlayRun> companions;
    if (c.companion) {
      RenderSettings cs = s;
      cs.run_color_rgb = Eigen::Vector3d(0.2, 0.4, 0.9);
      companions.push_back({&beside, demo_airframe("quad_x"), cs, ""});
    }
    GlDevice device(s.backend);
    FrameRenderer kept(device, s, demo_airframe("quad_x"), traj, companions);
    FrameRenderer reference(device, one_pass, demo_airframe("quad_x"), traj, companions);
    // Both views share the device's shadow map. The kept view's frames one after the other (it copies back
    // only the texels its moving casters wrote last frame), or, with the companion, interleaved with the
    // other view's (which writes all of the map in between: the kept view copies all of it back).
    std::vector<Image> a(frames.size()), b(frames.size());
    for (size_t k = 0; k < frames.size(); ++k) {
      kept.render(frames[k].first, *frames[k].second, kDw, kDh, a[k]);
      if (c.companion) reference.render(frames[k].first, *frames[k].second, kDw, kDh, b[k]);
    }
    int compared = 0;
    for (size_t k = 0; k < frames.size(); ++k) {
      if (!c.companion) reference.render(frames[k].first, *frames[k].second, kDw, kDh, b[k]);
      EXPECT_EQ(differing_pixels(a[k], b[k]), 0) << c.aa << ", " << c.layer_rows << "-row bands, companion "
                                                 << c.companion << ", t = " << frames[k].first;
      ++compared;
    }
    EXPECT_EQ(compared, 42);
  }
}

// A camera that moves every frame draws each frame once, over the whole frame, on the static casters'
// shadow map kept from frame to frame in light space: every frame must still be the picture one pass from
// nothing gives (keep_still_frame off), byte for byte. Follow, chase and orbit cameras over a growing trail
// with a box as a static caster, the camera stopping for a few frames and moving again (back to the kept
// frame's way and out of it), in every AA mode, with the multisampled layer in bands and with another run in
// the view; and a camera riding on the flown path, 0.4 s behind the airframe and looking at it, so the trail
// runs from behind the camera to in front of it (a tube's layer rectangles bound only its part in front of
// the camera). Leaving the grown trail out of the kept static shadow map fails this test.
TEST(FrameRendererDamage, MovingCameraFramesEqualOnePassFrames) {
  const TrajectoryTable table = demo_flight_table({});
  const TrajectorySampler traj(table, "flight");
  const TrajectorySampler beside(shifted(table, 1.2), "beside");
  Obstacle box;
  box.position_m = {-3.2, 0.35, 0.3};
  box.size_m = {1.2, 1.2, 0.6};
  box.color_rgb = {0.7, 0.3, 0.2};
  constexpr int kDw = 320, kDh = 180;
  struct Case {
    const char* aa;
    CameraMode mode;
    int layer_rows;  // 0: one band
    bool companion;
    bool on_path = false;
  };
  int compared = 0;
  for (const Case& c : {Case{"msaa4", CameraMode::kFollow, 0, false}, Case{"msaa4", CameraMode::kChase, 0, false},
                        Case{"msaa4", CameraMode::kOrbit, 0, false}, Case{"none", CameraMode::kFollow, 0, false},
                        Case{"fxaa", CameraMode::kChase, 0, false}, Case{"msaa4", CameraMode::kFollow, 37, false},
                        Case{"msaa4", CameraMode::kFollow, 0, true}, Case{"msaa4", CameraMode::kFixed, 0, false, true}}) {
    RenderSettings s = small_settings();
    set_aa_mode(s, c.aa);
    s.reference_path = true;
    s.trail_radius_m = 0.04;
    s.world = {box};
    s.camera.mode = c.mode;
    if (c.layer_rows > 0) s.msaa_layer_max_pixels = kDw * c.layer_rows;
    RenderSettings one_pass = s;
    one_pass.keep_still_frame = false;
    std::vector<OverlayRun> companions;
    if (c.companion) {
      RenderSettings cs = s;
      cs.run_color_rgb = Eigen::Vector3d(0.2, 0.4, 0.9);
      companions.push_back({&beside, demo_airframe("quad_x"), cs, ""});
    }
    const CameraRig rig(s.camera, traj, 0.3);
    const auto camera_at = [&](double t) {
      if (!c.on_path) return rig.at(t);
      CameraPose riding;
      riding.eye_m = traj.at(t - 0.4).position_m + Eigen::Vector3d(0.0, 0.0, 0.02);
      riding.target_m = traj.at(t).position_m;
      return riding;
    };
    std::vector<std::pair<double, CameraPose>> frames;
    for (int k = 0; k < 12; ++k) frames.push_back({5.0 + k / 30.0, camera_at(5.0 + k / 30.0)});
    for (int k = 0; k < 4; ++k) frames.push_back({5.5 + k / 30.0, camera_at(5.4)});  // stopped, the flight going on
    for (int k = 0; k < 4; ++k) frames.push_back({6.0 + k / 30.0, camera_at(6.0 + k / 30.0)});
    GlDevice device(s.backend);
    FrameRenderer kept(device, s, demo_airframe("quad_x"), traj, companions);
    FrameRenderer reference(device, one_pass, demo_airframe("quad_x"), traj, companions);
    Image a, b;
    for (const auto& [t, camera] : frames) {
      kept.render(t, camera, kDw, kDh, a);
      reference.render(t, camera, kDw, kDh, b);
      EXPECT_EQ(differing_pixels(a, b), 0) << c.aa << ", camera " << int(c.mode) << ", " << c.layer_rows
                                           << "-row bands, companion " << c.companion << ", t = " << t;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 8 * 20);
}

}  // namespace
}  // namespace rotorlab
