# rotorlab_sim: the multirotor model as the paper's blocks, one folder per layer (docs/architecture.md).
# No YAML: a scene is a typed struct (sim/spec), built in code or by the loader.
rotorlab_library(rotorlab_sim
  DIRS sim/model sim/reference sim/forces sim/dynamics sim/control sim/sensors sim/estimators sim/planar
       sim/spec sim/run sim/tune
  PUBLIC rotorlab_trajectory rotorlab_core)
# rotorlab_loader: YAML scene files -> sim/spec (one reader per section and per controller). Nothing in
# sim/ includes it.
rotorlab_library(rotorlab_loader DIRS sim/loader PUBLIC rotorlab_sim PRIVATE rotorlab_yaml)
# Meshes are found at run time (core/data_dir.h): in the build tree through this link, installed under
# share/rotorlab.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/rotorlab)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/meshes ${PROJECT_BINARY_DIR}/share/rotorlab/meshes SYMBOLIC)
