# A program outside the rotorlab tree, built against an installed rotorlab the way a user's project is
# (tests/install/install_test.sh): find_package(rotorlab), then the simulator and the scene loader.
cmake_minimum_required(VERSION 3.16)
project(rotorlab_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rotorlab 0.4 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE rotorlab::sim rotorlab::loader)
