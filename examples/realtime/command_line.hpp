// The real-time examples' command-line values (realtime_drop,
// trainer_stick): numbers and UDP endpoints, checked whole.
#ifndef CHUTEDYN_EXAMPLES_REALTIME_COMMAND_LINE_HPP
#define CHUTEDYN_EXAMPLES_REALTIME_COMMAND_LINE_HPP

#include <arpa/inet.h>
#include <netinet/in.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace chutedyn::realtime {

// The whole of text as a number, finite unless any_value (a trainee's NaN
// on purpose).
inline bool parse_number(const std::string& text, double& v, bool any_value = false) {
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && (any_value || std::isfinite(v));
}

// A UDP endpoint, [HOST:]PORT: an IPv4 address and a port 1..65535.
struct Endpoint {
  bool given = false;
  std::string host = "127.0.0.1";
  int port = 0;
};

// Reads [HOST:]PORT into e (the host stays e's if none is given); false
// with a message naming the option.
inline bool parse_endpoint(const char* option, const std::string& text, Endpoint& e,
                           std::string& error) {
  std::string port = text, host = e.host;
  const auto colon = text.rfind(':');
  if (colon != std::string::npos) {
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  double v = 0;
  if (!parse_number(port, v) || v != std::floor(v) || v < 1 || v > 65535) {
    error = std::string(option) + ": port must be 1..65535";
    return false;
  }
  in_addr a{};
  if (inet_pton(AF_INET, host.c_str(), &a) != 1) {
    error = std::string(option) + ": '" + host + "' is not an IPv4 address";
    return false;
  }
  e.host = host;
  e.port = static_cast<int>(v);
  e.given = true;
  return true;
}

}  // namespace chutedyn::realtime

#endif  // CHUTEDYN_EXAMPLES_REALTIME_COMMAND_LINE_HPP
