#include "render/data_paths.h"

#include <fontconfig/fontconfig.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

namespace rotorlab {
namespace fs = std::filesystem;

std::string data_dir() {
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("ROTORLAB_DATA_DIR"); env && *env) tried.emplace_back(env);
  std::error_code ec;
  const fs::path exe_dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
  if (!ec) {
    tried.push_back(exe_dir / ".." / "share" / "rotorlab");
    tried.push_back(exe_dir / "share" / "rotorlab");
  }
  std::string list;
  for (const fs::path& p : tried) {
    if (fs::is_directory(p / "meshes", ec)) return fs::weakly_canonical(p, ec).string();
    list += (list.empty() ? "" : ", ") + p.lexically_normal().string();
  }
  throw std::runtime_error("rotorlab's data folder (meshes/) was not found; tried " + list +
                           "; set ROTORLAB_DATA_DIR to the folder that holds meshes/");
}

std::string shipped_mesh_path(const std::string& name) {
  static const std::string dir = data_dir();  // the executable does not move while it runs
  return (fs::path(dir) / "meshes" / name).string();
}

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
