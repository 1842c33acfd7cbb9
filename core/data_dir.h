#pragma once
// Where the program finds what it ships (meshes/), at run time: nothing from the source tree is compiled
// in, so an installed program works wherever it is installed. The data folder is
//   $ROTORLAB_DATA_DIR if set, else <folder of the executable>/../share/rotorlab (the FHS layout that
//   `cmake --install` writes), else <folder of the executable>/share/rotorlab (the build tree, where
//   CMake links share/rotorlab/meshes to the sources).
#include <string>
#include <vector>

namespace rotorlab {

// The data folder; throws std::runtime_error naming the places tried if none has meshes/.
std::string data_dir();
// data_dir()/meshes/NAME.
std::string shipped_mesh_path(const std::string& name);

// A mesh file named in a scene: absolute, else relative to the scene's folder, else one of the shipped
// meshes/. Returns the absolute path found, or "" with `tried` listing where it looked.
std::string find_mesh_file(const std::string& name, const std::string& scene_dir, std::vector<std::string>& tried);

}  // namespace rotorlab
