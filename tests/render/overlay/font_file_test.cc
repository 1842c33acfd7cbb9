#include "render/overlay/font_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

namespace rotorlab {
namespace {
namespace fs = std::filesystem;

TEST(FontFile, FontconfigFindsDejaVuAndItsBoldFace) {
  const std::string regular = font_file("DejaVu Sans", false), bold = font_file("DejaVu Sans", true);
  EXPECT_TRUE(fs::is_regular_file(regular)) << regular;
  EXPECT_TRUE(fs::is_regular_file(bold)) << bold;
  EXPECT_NE(regular, bold);
  EXPECT_NE(bold.find("Bold"), std::string::npos) << bold;
}

TEST(FontFile, AFontFamilyNobodyInstalledIsAnErrorNotASubstitute) {
  EXPECT_THROW(font_file("No Such Font Family 12345", false), std::runtime_error);
}

}  // namespace
}  // namespace rotorlab
