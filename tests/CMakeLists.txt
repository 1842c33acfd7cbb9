# Tests mirror the source tree: tests/sim/model/mixer_test.cc tests sim/mixer.{h,cc}.
# rotorlab_tests_in(DIR LIBS...): the DIR/*_test.cc files become two GoogleTest binaries, DIR_tests and
# DIR_cli_tests (the files that run the real program), rather than one binary per file: linking ~70
# binaries against the GL, assimp, libav and PLplot libraries cost more of a clean build than compiling
# them. ctest still runs every test case in its own process (gtest_discover_tests).
function(rotorlab_tests_in dir)
  cmake_parse_arguments(T "" "" "DIRS;LIBS" ${ARGN})
  set(sources "")
  foreach(d ${T_DIRS})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/*_test.cc)
    list(APPEND sources ${found})
  endforeach()
  set(unit_sources "")
  set(cli_sources "")
  foreach(src ${sources})
    file(STRINGS ${src} uses_exe REGEX "ROTORLAB_EXE|cli_run\\.h")
    if(uses_exe)
      list(APPEND cli_sources ${src})
    else()
      list(APPEND unit_sources ${src})
    endif()
  endforeach()
  if(unit_sources)
    rotorlab_test(${dir}_tests SOURCES ${unit_sources} LIBS ${T_LIBS})
    target_precompile_headers(${dir}_tests PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry>)
  endif()
  # Tests that run the real program build it first and are told where it is; the others (all of sim/)
  # do not wait for the GL and plot libraries the program links.
  if(cli_sources)
    rotorlab_test(${dir}_cli_tests SOURCES ${cli_sources} LIBS ${T_LIBS})
    target_precompile_headers(${dir}_cli_tests PRIVATE <gtest/gtest.h> <Eigen/Core>)
    add_dependencies(${dir}_cli_tests rotorlab)
    target_compile_definitions(${dir}_cli_tests PRIVATE ROTORLAB_EXE="$<TARGET_FILE:rotorlab>")
  endif()
endfunction()

# nlohmann/json: the schema tests read trajectory.schema.json with the library, not through rotorlab's reader.
rotorlab_tests_in(sim DIRS core trajectory sim LIBS rotorlab_loader rotorlab_sim rotorlab_yaml nlohmann_json::nlohmann_json)
if(TARGET rotorlab_render)
  # Tests decode MP4s and read PNGs directly.
  rotorlab_tests_in(render DIRS render LIBS rotorlab_render PkgConfig::LIBAV PNG::PNG)
endif()
if(TARGET rotorlab_plot)
  rotorlab_tests_in(plot DIRS plot LIBS rotorlab_plot rotorlab_render PkgConfig::LIBAV)  # the golden checks render
endif()
rotorlab_tests_in(app DIRS app LIBS rotorlab_app nlohmann_json::nlohmann_json)

# MuJoCo is the oracle of the coupled vehicle + arm dynamics (tests/sim/dynamics/multibody_mujoco_test.cc): an
# optional, test-only dependency (Debian's libmujoco-dev, installed by .ci/install-deps.sh). Without it
# the test skips with a message; with it the test links MuJoCo, and so does the arm benchmark.
find_package(mujoco CONFIG QUIET)
if(mujoco_FOUND)
  message(STATUS "MuJoCo ${mujoco_VERSION} found: the multibody oracle test runs")
  target_link_libraries(sim_tests PRIVATE mujoco::mujoco)
  set_source_files_properties(sim/dynamics/multibody_mujoco_test.cc PROPERTIES COMPILE_DEFINITIONS ROTORLAB_HAVE_MUJOCO)
else()
  message(STATUS "MuJoCo not found (libmujoco-dev): the multibody oracle test will skip")
endif()
