// printf into a std::string: a number in a message, a line of a report.
// Cut at 511 characters (the reports' lines are shorter).
#ifndef CHUTEDYN_EXAMPLES_CLI_FORMATTED_HPP
#define CHUTEDYN_EXAMPLES_CLI_FORMATTED_HPP

#include <cstdarg>
#include <cstdio>
#include <string>

namespace chutedyn::host {

inline std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));
inline std::string formatted(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CLI_FORMATTED_HPP
