# A project that uses an installed chutedyn, as a user would.
cmake_minimum_required(VERSION 3.25)
project(chutedyn_consumer LANGUAGES CXX)
find_package(chutedyn 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE chutedyn::chutedyn)
