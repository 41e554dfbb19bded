# A project outside MiniBay that uses an installed MiniBay through find_package.
cmake_minimum_required(VERSION 3.16)
project(MiniBayConsumer LANGUAGES C CXX)
find_package(MiniBay REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE MiniBay::Core)
