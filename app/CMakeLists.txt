# The rotorlab command-line program. Subcommands are app/cmd_*.cc and register themselves, so they are
# compiled straight into the executable (not a static library, whose unused objects the linker drops).
file(GLOB ROTORLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(rotorlab ${ROTORLAB_APP_SOURCES})
set_target_properties(rotorlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_options(rotorlab PRIVATE ${ROTORLAB_WARNINGS})
target_link_libraries(rotorlab PRIVATE rotorlab_sim)
foreach(lib rotorlab_render rotorlab_plot)
  if(TARGET ${lib})
    target_link_libraries(rotorlab PRIVATE ${lib})
  endif()
endforeach()
