# rotorlab_render: off-screen OpenGL 3.3 core renderer and H.264 recorder (see README "Renderer").
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)  # the video's changed rows (rgba_to_yuv.cc)

# The GL 3.3 core function loader is generated at build time by glad (Debian's python3-glad) from the
# Khronos XML it ships: each backend hands its own GetProcAddress to gladLoadGL.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --extensions= --out-path ${GLAD_DIR} --reproducible --quiet c
  COMMENT "Generating the OpenGL 3.3 core loader with glad")
add_library(rotorlab_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(rotorlab_glad PUBLIC ${GLAD_DIR}/include)
set_target_properties(rotorlab_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# rotorlab_core: the numeric part that plots, `analyze` and `compare` need without GL, assimp or libav:
# images and PNG files, image comparison, the trajectory sampler (the table itself is in sim/).
set(ROTORLAB_CORE_SOURCES image.cc png_io.cc image_compare.cc trajectory_sampler.cc)
list(TRANSFORM ROTORLAB_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(rotorlab_core STATIC ${ROTORLAB_CORE_SOURCES})
target_include_directories(rotorlab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(rotorlab_core PRIVATE ${ROTORLAB_WARNINGS})
target_link_libraries(rotorlab_core PUBLIC rotorlab_sim PNG::PNG)

file(GLOB ROTORLAB_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM ROTORLAB_RENDER_SOURCES ${ROTORLAB_CORE_SOURCES})
add_library(rotorlab_render STATIC ${ROTORLAB_RENDER_SOURCES})
target_include_directories(rotorlab_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(rotorlab_render PRIVATE ${ROTORLAB_WARNINGS})
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
target_link_libraries(rotorlab_render
  PUBLIC rotorlab_core rotorlab_sim
  PRIVATE rotorlab_glad assimp::assimp PNG::PNG Freetype::Freetype PkgConfig::FONTCONFIG PkgConfig::OSMESA PkgConfig::EGL
          PkgConfig::LIBAV PkgConfig::XXHASH Threads::Threads ${CMAKE_DL_LIBS})
# Tests decode MP4s and read PNGs directly.
target_link_libraries(rotorlab_render INTERFACE PkgConfig::LIBAV PNG::PNG)
