# Tests mirror the source tree: tests/sim/mixer_test.cc tests sim/mixer.{h,cc}.
# rotorlab_tests_in(DIR LIBS...): every DIR/*_test.cc becomes one GoogleTest binary DIR_NAME.
function(rotorlab_tests_in dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    rotorlab_test(${dir}_${name} SOURCES ${src} LIBS ${ARGN})
    # CLI tests run the real program: build it first and tell the test where it is.
    add_dependencies(${dir}_${name} rotorlab)
    target_compile_definitions(${dir}_${name} PRIVATE ROTORLAB_EXE="$<TARGET_FILE:rotorlab>")
  endforeach()
endfunction()

rotorlab_tests_in(sim rotorlab_sim)
if(TARGET rotorlab_render)
  rotorlab_tests_in(render rotorlab_render)
endif()
if(TARGET rotorlab_plot)
  rotorlab_tests_in(plot rotorlab_plot)
endif()
rotorlab_tests_in(app rotorlab_app)
