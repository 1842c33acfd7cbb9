# cmake --install: libraries, headers and a CMake package config (filled in below).
