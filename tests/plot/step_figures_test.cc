// Step-response figures: one PNG per channel that has steps, with the 63.2 % marker and its label drawn
// (in the limit red of the style).
#include "plot/step_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render/image/png_io.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

long red_pixels(const Image& image) {
  long n = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    if (std::abs(image.rgba[i] - 200) < 40 && image.rgba[i + 1] < 80 && image.rgba[i + 2] < 80) ++n;
  }
  return n;
}

TEST(StepFigures, OneFigurePerChannelWithSteps) {
  // z steps (first order, tau 0.3 s) at t = 1 s; yaw holds its reference: no steps, no figure.
  TrajectoryTable table({"t", "z", "z_ref", "yaw", "yaw_ref"});
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.01 * i;
    table.append({t, t < 1 ? 0.0 : 1 - std::exp(-(t - 1) / 0.3), t < 1 ? 0.0 : 1.0, 0.5, 0.5});
  }
  const fs::path dir = fs::path(ROTORLAB_BINARY_DIR) / "test_out" / "step_figures";
  fs::remove_all(dir);
  const auto written = write_step_figures(table, analyze_steps(table), dir.string(), 800, 450);
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(fs::path(written[0]).filename(), "step_z.png");
  EXPECT_FALSE(fs::exists(dir / "step_yaw.png"));
  const Image png = read_png(written[0]);
  EXPECT_EQ(png.width, 800);
  EXPECT_GT(red_pixels(png), 100);  // the 63.2 % dot and its "τ63 0.300 s" label
}

TEST(StepFigures, NoStepsNoFigures) {
  TrajectoryTable table({"t", "x", "x_ref"});
  table.append({0.0, 1.0, 1.0});
  table.append({0.1, 1.0, 1.0});
  const fs::path dir = fs::path(ROTORLAB_BINARY_DIR) / "test_out" / "step_figures_none";
  fs::remove_all(dir);
  EXPECT_TRUE(write_step_figures(table, analyze_steps(table), dir.string()).empty());
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace rotorlab
