// Library version (kept equal to the CMake project version by a test).
#ifndef CHUTEDYN_VERSION_HPP
#define CHUTEDYN_VERSION_HPP

#define CHUTEDYN_VERSION_MAJOR 0
#define CHUTEDYN_VERSION_MINOR 1
#define CHUTEDYN_VERSION_PATCH 0
#define CHUTEDYN_VERSION_STRING "0.1.0"

#endif  // CHUTEDYN_VERSION_HPP
