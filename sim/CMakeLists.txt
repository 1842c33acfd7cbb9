# rotorlab_sim: the multirotor model as blocks (see README "Blocks").
file(GLOB ROTORLAB_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(rotorlab_sim STATIC ${ROTORLAB_SIM_SOURCES})
target_include_directories(rotorlab_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(rotorlab_sim PRIVATE ${ROTORLAB_WARNINGS})
target_link_libraries(rotorlab_sim PUBLIC Eigen3::Eigen yaml-cpp)
# Meshes are found at run time (sim/data_dir.h): in the build tree through this link, installed under
# share/rotorlab.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/rotorlab)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/meshes ${PROJECT_BINARY_DIR}/share/rotorlab/meshes SYMBOLIC)
