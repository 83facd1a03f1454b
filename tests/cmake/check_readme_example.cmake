# The README's minimal example must be examples/minimal/minimal_drop.cpp,
# character for character (the file is built and run, so the README is true).
# Usage: cmake -DREADME=... -DSOURCE=... -P check_readme_example.cmake
file(READ ${README} readme)
file(READ ${SOURCE} source)
string(FIND "${readme}" "<!-- minimal-example:begin -->" begin)
string(FIND "${readme}" "<!-- minimal-example:end -->" end)
if(begin EQUAL -1 OR end EQUAL -1)
  message(FATAL_ERROR "README.md: minimal-example markers not found")
endif()
math(EXPR length "${end} - ${begin}")
string(SUBSTRING "${readme}" ${begin} ${length} block)
string(REGEX REPLACE "^<!-- minimal-example:begin -->\n```cpp\n" "" block "${block}")
string(REGEX REPLACE "```\n$" "" block "${block}")
if(NOT block STREQUAL source)
  message(FATAL_ERROR "README.md's minimal example differs from ${SOURCE}")
endif()
message(STATUS "README minimal example matches ${SOURCE}")
