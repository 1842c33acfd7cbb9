# The rotorlab command-line program. Subcommands are app/cmd_*.cc and register themselves, so they form an
# OBJECT library (a static library's linker would drop their unreferenced objects): the executable and the
# in-process tests in tests/app link every command.
file(GLOB ROTORLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/batch/*.cc)
list(REMOVE_ITEM ROTORLAB_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(rotorlab_app OBJECT ${ROTORLAB_APP_SOURCES})
target_compile_options(rotorlab_app PRIVATE ${ROTORLAB_WARNINGS})
target_compile_definitions(rotorlab_app PRIVATE ROTORLAB_VERSION="${PROJECT_VERSION}")
target_include_directories(rotorlab_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorlab_app PUBLIC rotorlab_loader rotorlab_sim rotorlab_yaml)
foreach(lib rotorlab_render rotorlab_plot)
  if(TARGET ${lib})
    target_link_libraries(rotorlab_app PUBLIC ${lib})
  endif()
endforeach()

add_executable(rotorlab main.cc)
set_target_properties(rotorlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_options(rotorlab PRIVATE ${ROTORLAB_WARNINGS})
target_link_libraries(rotorlab PRIVATE rotorlab_app)

# cmake --install: the program under bin/, what it reads at run time under share/rotorlab/ (it finds them
# relative to itself, core/data_dir.h), the example scenes beside them.
install(TARGETS rotorlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/meshes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorlab/meshes)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorlab/scenes)
