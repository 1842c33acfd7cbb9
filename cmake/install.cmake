# cmake --install: the libraries, their headers, a CMake package and a pkg-config file, so that a project
# outside this tree builds against the simulator (tests/install checks both ways):
#   find_package(rotorlab)  target_link_libraries(app rotorlab::sim rotorlab::loader)
#   c++ main.cc $(pkg-config --cflags --libs rotorlab)
# The program, the meshes it renders and the example scenes are installed by app/CMakeLists.txt.
include(CMakePackageConfigHelpers)

get_property(rotorlab_libraries GLOBAL PROPERTY ROTORLAB_LIBRARIES)
get_property(rotorlab_header_dirs GLOBAL PROPERTY ROTORLAB_HEADER_DIRS)
set(ROTORLAB_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rotorlab)

# Every library that was built (render/ and plot/ only where they are), static. rotorlab_glad goes with
# rotorlab_render, which links it privately: a static library's private dependencies are still the
# consumer's to link, so the export names it ($<LINK_ONLY:rotorlab::glad>), as it does yaml-cpp for the loader.
install(TARGETS ${rotorlab_libraries} EXPORT rotorlabTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT rotorlabTargets NAMESPACE rotorlab:: DESTINATION ${ROTORLAB_CMAKE_INSTALL_DIR})

# Headers keep their path under include/rotorlab, the libraries' INSTALL_INTERFACE include folder, so
# #include "sim/run/simulator.h" reads the same installed as in the tree. Only each folder's own headers:
# core/ and core/yaml/ are two libraries.
foreach(dir ${rotorlab_header_dirs})
  file(GLOB headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.h)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotorlab/${dir})
endforeach()
# The render/gl headers include the generated <glad/gl.h>: it goes beside them.
if(TARGET rotorlab_glad)
  get_target_property(glad_include_dir rotorlab_glad ROTORLAB_GENERATED_HEADERS)
  install(DIRECTORY ${glad_include_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotorlab)
endif()

# The package: rotorlabConfig.cmake finds what the exported targets link (cmake/rotorlabConfig.cmake.in).
# 0.x: a new minor version may change the API, so only the same minor version is compatible.
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rotorlabConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/rotorlabConfig.cmake
                              INSTALL_DESTINATION ${ROTORLAB_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/rotorlabConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/rotorlabConfig.cmake ${PROJECT_BINARY_DIR}/cmake/rotorlabConfigVersion.cmake
        DESTINATION ${ROTORLAB_CMAKE_INSTALL_DIR})

# rotorlab.pc: the simulator without render/ and plot/ (core, yaml, trajectory, sim, loader). Paths are
# relative to the .pc file's own folder (${pcfiledir}), so the file stays right when the install moves, as
# `cmake --install --prefix DIR` does after configuring for another prefix.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(ROTORLAB_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(ROTORLAB_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  file(RELATIVE_PATH pc_to_prefix /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
  string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")
  set(ROTORLAB_PC_PREFIX "\${pcfiledir}/${pc_to_prefix}")
  set(ROTORLAB_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(ROTORLAB_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/rotorlab")
else()
  set(ROTORLAB_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}/rotorlab")
endif()
# Link order (each before what it uses), then what Threads::Threads adds here (nothing where libc has it).
string(STRIP "-L\${libdir} -lrotorlab_loader -lrotorlab_sim -lrotorlab_trajectory -lrotorlab_yaml -lrotorlab_core \
${CMAKE_THREAD_LIBS_INIT}" ROTORLAB_PC_LIBS)
configure_file(${PROJECT_SOURCE_DIR}/cmake/rotorlab.pc.in ${PROJECT_BINARY_DIR}/cmake/rotorlab.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/rotorlab.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
