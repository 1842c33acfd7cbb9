#pragma once
// Where the program finds what it ships and what the system provides, at run time (nothing from the
// source tree is compiled in, so an installed program works wherever it is installed):
//   data folder: $ROTORLAB_DATA_DIR if set, else <folder of the executable>/../share/rotorlab (the FHS
//   layout `cmake --install` writes), else <folder of the executable>/share/rotorlab (the build tree,
//   where CMake links share/rotorlab/meshes to the sources).
//   fonts: asked of fontconfig by family ("DejaVu Sans", from fonts-dejavu-core).
#include <string>

namespace rotorlab {

// The data folder (see above); throws std::runtime_error naming the places tried if none has meshes/.
std::string data_dir();
// data_dir()/meshes/NAME.
std::string shipped_mesh_path(const std::string& name);
// The font file for a family and style ("DejaVu Sans", bold or not); throws std::runtime_error when
// fontconfig finds no file of that family (install fonts-dejavu-core).
std::string font_file(const std::string& family, bool bold);

}  // namespace rotorlab
