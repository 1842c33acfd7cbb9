#include "render/overlay/font_file.h"

#include <fontconfig/fontconfig.h>

#include <memory>
#include <stdexcept>

namespace rotorlab {

std::string font_file(const std::string& family, bool bold) {
  FcInit();
  const std::string query = family + (bold ? ":weight=bold" : ":weight=regular");
  const std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> pattern(
      FcNameParse(reinterpret_cast<const FcChar8*>(query.c_str())), &FcPatternDestroy);
  FcConfigSubstitute(nullptr, pattern.get(), FcMatchPattern);
  FcDefaultSubstitute(pattern.get());
  FcResult result = FcResultNoMatch;
  const std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> match(
      FcFontMatch(nullptr, pattern.get(), &result), &FcPatternDestroy);
  FcChar8* file = nullptr;
  FcChar8* found_family = nullptr;
  // fontconfig always answers with its best match; only a font of the family asked for will do.
  if (match && FcPatternGetString(match.get(), FC_FILE, 0, &file) == FcResultMatch &&
      FcPatternGetString(match.get(), FC_FAMILY, 0, &found_family) == FcResultMatch &&
      family == reinterpret_cast<const char*>(found_family)) {
    return reinterpret_cast<const char*>(file);
  }
  throw std::runtime_error("font '" + family + "' not found by fontconfig (install fonts-dejavu-core)");
}

}  // namespace rotorlab
