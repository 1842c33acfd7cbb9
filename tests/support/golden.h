#pragma once
// Golden-image check for GoogleTest (header-only; used by render/ and plot/ tests).
//
//   EXPECT_TRUE(rotorlab::testing::expect_matches_golden(image, "quad_x_fixed_camera"));
//
// Baseline: ROTORLAB_SOURCE_DIR/tests/render/golden/NAME.png (committed).
// Match: the pixel-fraction rule plus a limit on the largest connected changed region (see below).
// On mismatch: writes ROTORLAB_BINARY_DIR/golden_failures/NAME.actual.png and NAME.diff.png
// (differences in red over a dimmed actual, see render/image/image_compare.h) and fails with the summary.
// Regenerate baselines: run the tests with ROTORLAB_UPDATE_GOLDEN=1 (then review and commit the PNGs).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image/image_compare.h"
#include "render/image/png_io.h"

namespace rotorlab {
namespace testing {

inline std::filesystem::path golden_dir() {
  return std::filesystem::path(ROTORLAB_SOURCE_DIR) / "tests" / "render" / "golden";
}

// Largest 8-connected region of pixels beyond the tolerance a golden allows. Measured at 320x180:
// re-rendering (OSMesa or EGL) against the baselines leaves regions of at most 1 pixel; the smallest real
// change of golden_sensitivity_test.cc makes one of 37 (spin directions swapped in the flight view).
constexpr long kGoldenMaxRegion_px = 20;

inline bool updating_goldens() {
  const char* v = std::getenv("ROTORLAB_UPDATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

// The golden check: the fraction rule of render/image/image_compare.h plus the limit on the largest connected
// changed region (golden_sensitivity_test.cc shows the changes it catches).
inline CompareOptions golden_compare_options() {
  CompareOptions o;
  o.max_region_px = kGoldenMaxRegion_px;
  return o;
}

// Returns testing::AssertionResult so failures print where the images went.
inline ::testing::AssertionResult expect_matches_golden(const Image& actual, const std::string& name,
                                                        const CompareOptions& options = golden_compare_options()) {
  const std::filesystem::path baseline = golden_dir() / (name + ".png");
  if (updating_goldens()) {
    std::filesystem::create_directories(golden_dir());
    write_png(baseline.string(), actual);
    return ::testing::AssertionSuccess() << "baseline updated: " << baseline.string();
  }
  if (!std::filesystem::exists(baseline)) {
    return ::testing::AssertionFailure() << "no golden image " << baseline.string()
                                         << "; run the test with ROTORLAB_UPDATE_GOLDEN=1 to create it";
  }
  const Image expected = read_png(baseline.string());
  const CompareResult r = compare_images(actual, expected, options);
  if (r.matches) return ::testing::AssertionSuccess() << name << ": " << r.summary();

  const std::filesystem::path failures = std::filesystem::path(ROTORLAB_BINARY_DIR) / "golden_failures";
  std::filesystem::create_directories(failures);
  const std::string actual_png = (failures / (name + ".actual.png")).string();
  write_png(actual_png, actual);
  if (!r.same_size) {
    return ::testing::AssertionFailure() << name << ": size " << actual.width << "x" << actual.height
                                         << " but golden is " << expected.width << "x" << expected.height
                                         << "; actual written to " << actual_png;
  }
  const std::string diff_png = (failures / (name + ".diff.png")).string();
  write_png(diff_png, diff_image(actual, expected, options.tolerance));
  return ::testing::AssertionFailure() << name << ": " << r.summary() << "\n  actual: " << actual_png
                                       << "\n  diff:   " << diff_png << "\n  golden: " << baseline.string();
}

}  // namespace testing
}  // namespace rotorlab
