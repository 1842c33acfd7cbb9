#pragma once
// The HUD font, found at run time: asked of fontconfig by family ("DejaVu Sans", from fonts-dejavu-core),
// so no font path is compiled in. The data folder (meshes) is core/data_dir.h.
#include <string>

namespace rotorlab {

// The font file for a family and style ("DejaVu Sans", bold or not); throws std::runtime_error when
// fontconfig finds no file of that family (install fonts-dejavu-core).
std::string font_file(const std::string& family, bool bold);

}  // namespace rotorlab
