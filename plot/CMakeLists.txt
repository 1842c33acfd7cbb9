# rotorlab_plot: scopes — state plots with PLplot (cairo drivers), video panels, step-response figures.
# No GL: plots and panels draw into render/image's images; the renderer composes them into frames.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
# PLplot is public: the stream tests (and any caller drawing into a PlplotStream) call it directly.
rotorlab_library(rotorlab_plot DIRS plot
  PUBLIC rotorlab_image rotorlab_loader rotorlab_sim PkgConfig::PLPLOT PRIVATE rotorlab_yaml)
