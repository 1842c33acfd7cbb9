// rotorlab compare A.png B.png [--tolerance T] [--fraction F] [--diff D.png]
// The golden-image check of the test suite, for students' own renders (metric: render/image_compare.h).
// Exit codes: 0 within tolerance, 1 outside, 2 bad input (missing or unreadable file, size mismatch, bad option).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/command.h"
#include "render/image_compare.h"
#include "render/png_io.h"
#include "sim/input_error.h"

namespace rotorlab {
namespace {

constexpr const char* kUsage = "compare A.png B.png [--tolerance T] [--fraction F] [--diff D.png]";

int run_compare(const std::vector<std::string>& args) {
  const std::vector<std::string> valued = {"--tolerance", "--fraction", "--diff"};
  check_flags(args, valued);
  const std::vector<std::string> files = positionals(args, valued);
  if (files.size() != 2) {
    throw InputError("expected two PNG files, got " + std::to_string(files.size()) + "; usage: rotorlab " + kUsage);
  }
  CompareOptions options;
  const double tolerance = number_flag(args, "--tolerance", 0, 255,
                                       "an integer 0..255 (largest per-channel difference a pixel may have)")
                                 .value_or(options.tolerance);
  if (tolerance != std::floor(tolerance)) throw InputError("option --tolerance: allowed: an integer 0..255");
  options.tolerance = static_cast<int>(tolerance);
  options.max_fraction = number_flag(args, "--fraction", 0, 1,
                                     "a number 0..1 (fraction of pixels allowed beyond the tolerance)")
                             .value_or(options.max_fraction);
  const Image a = read_png(files[0]);
  const Image b = read_png(files[1]);
  if (a.width != b.width || a.height != b.height) {
    throw InputError("size mismatch: " + files[0] + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                     ", " + files[1] + " is " + std::to_string(b.width) + "x" + std::to_string(b.height));
  }
  const CompareResult result = compare_images(a, b, options);
  const std::string diff = flag_value(args, "--diff", "");
  if (!diff.empty()) write_png(diff, diff_image(a, b, options.tolerance));
  std::printf("%s (tolerance %d, allowed fraction %.3f %%)\n", result.summary().c_str(), options.tolerance,
              100.0 * options.max_fraction);
  if (!diff.empty()) std::printf("diff image: %s\n", diff.c_str());
  return result.matches ? 0 : 1;
}

const bool kRegistered = register_command({"compare", kUsage, &run_compare});

}  // namespace
}  // namespace rotorlab
