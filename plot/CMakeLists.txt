# rotorlab_plot: scopes — state plots with PLplot (cairo drivers), video panels, step-response analysis.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
file(GLOB ROTORLAB_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(rotorlab_plot STATIC ${ROTORLAB_PLOT_SOURCES})
target_include_directories(rotorlab_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(rotorlab_plot PRIVATE ${ROTORLAB_WARNINGS})
# PLplot is public: the stream tests (and any caller drawing into a PlplotStream) call it directly.
# No GL: plots and panels draw into rotorlab_core's images; the renderer composes them into frames.
target_link_libraries(rotorlab_plot PUBLIC rotorlab_core rotorlab_sim PkgConfig::PLPLOT)
