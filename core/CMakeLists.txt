# rotorlab_core: what every layer shares and that has no simulation in it (errors and input limits, angles
# and rotations, number formatting, atomic and temporary files, the data folder, the stop request).
rotorlab_library(rotorlab_core DIRS core PUBLIC Eigen3::Eigen Threads::Threads)
# rotorlab_yaml: the one place yaml-cpp is included (typed fields with file:line errors, bounds).
rotorlab_library(rotorlab_yaml DIRS core/yaml PUBLIC rotorlab_core yaml-cpp)
