// A trainee's stick: sends command datagrams (trainer_frame.hpp, "CDCC")
// to realtime_drop --listen at the trainer's frame rate, from a script of
// piecewise-constant inputs, as a trainer's input device would.
//
//   trainer_stick --to [HOST:]PORT --channels N [--rate HZ] [--duration S]
//                 [--at T C1,...,CN]... [--bad-every K]
// --at: from T seconds after the start (the stick's own clock), send these
// commands (before the first --at: 0 on every channel). They go out as
// given, NaN, infinity and out of range included: checking them is the
// actuator port's job, on the simulator's side. --bad-every K also sends,
// every K-th frame, a datagram with a broken CRC (the receiver must reject
// it). Prints the number sent. Exit 0; 2 on a bad option or socket error.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "fixed_rate_loop.hpp"
#include "trainer_frame.hpp"

namespace {

using chutedyn::trainer::kMaxChannels;

struct Row {
  double t_s = 0;
  float command[kMaxChannels] = {};
};

int usage(const std::string& why) {
  std::fprintf(stderr,
               "trainer_stick: %s\nusage: trainer_stick --to [HOST:]PORT --channels N "
               "[--rate HZ] [--duration S] [--at T C1,...,CN]... [--bad-every K]\n",
               why.c_str());
  return 2;
}

using chutedyn::realtime::parse_number;

}  // namespace

int main(int argc, char** argv) {
  chutedyn::realtime::Endpoint to_endpoint;
  int channels = 0;
  double rate_hz = 50, duration_s = 5, bad_every = 0;
  std::vector<Row> rows;
  std::vector<std::string> at_texts;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage(a + " needs a value");
    const std::string v = argv[++i];
    double x = 0;
    if (a == "--to") {
      std::string error;
      if (!chutedyn::realtime::parse_endpoint("--to", v, to_endpoint, error)) return usage(error);
    } else if (a == "--channels") {
      if (!parse_number(v, x) || x != std::floor(x) || x < 1 || x > kMaxChannels)
        return usage("--channels must be 1..8");
      channels = static_cast<int>(x);
    } else if (a == "--rate") {
      if (!parse_number(v, x) || x < 1 || x > 1000) return usage("--rate must be 1..1000 Hz");
      rate_hz = x;
    } else if (a == "--duration") {
      if (!parse_number(v, x) || !(x > 0) || x > 86400)
        return usage("--duration must be in (0, 86400] s");
      duration_s = x;
    } else if (a == "--bad-every") {
      if (!parse_number(v, x) || x != std::floor(x) || x < 1 || x > 1e6)
        return usage("--bad-every must be a whole number 1..1e6");
      bad_every = x;
    } else if (a == "--at") {
      if (i + 1 >= argc) return usage("--at needs a time and the commands");
      Row r;
      if (!parse_number(v, r.t_s) || r.t_s < 0 || (!rows.empty() && r.t_s < rows.back().t_s))
        return usage("--at: times must be >= 0 and in order");
      rows.push_back(r);
      at_texts.push_back(argv[++i]);
    } else {
      return usage("unknown option " + a);
    }
  }
  if (!to_endpoint.given || channels == 0) return usage("--to and --channels are required");
  for (size_t k = 0; k < rows.size(); ++k) {
    std::string list = at_texts[k] + ",";
    int n = 0;
    for (size_t start = 0, comma; (comma = list.find(',', start)) != std::string::npos;
         start = comma + 1, ++n) {
      double x = 0;
      if (n >= channels || !parse_number(list.substr(start, comma - start), x, true))
        return usage("--at " + at_texts[k] + ": expected " + std::to_string(channels) +
                     " numbers separated by commas");
      rows[k].command[n] = static_cast<float>(x);
    }
    if (n != channels)
      return usage("--at " + at_texts[k] + ": expected " + std::to_string(channels) + " numbers");
  }
  const int sock = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(to_endpoint.port));
  if (sock < 0 || inet_pton(AF_INET, to_endpoint.host.c_str(), &to.sin_addr) != 1)
    return usage("--to: cannot send to " + to_endpoint.host);

  std::uint64_t sent = 0, corrupted = 0, errors = 0;
  chutedyn::realtime::LoopOptions lo;
  lo.rate_hz = rate_hz;
  lo.duration_s = duration_s;
  const auto send = [&](const unsigned char* data, std::size_t size) {
    if (sendto(sock, data, size, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) < 0)
      ++errors;
  };
  const chutedyn::realtime::LoopReport report =
      chutedyn::realtime::run_fixed_rate(lo, [&](std::uint64_t frame) {
        const double t = static_cast<double>(frame) / rate_hz;
        chutedyn::trainer::CommandFrame f;
        f.sequence = static_cast<std::uint32_t>(frame);
        f.channels = static_cast<std::uint32_t>(channels);
        for (const Row& r : rows)
          if (r.t_s <= t) std::memcpy(f.command, r.command, sizeof f.command);
        std::array<unsigned char, chutedyn::trainer::kCommandBytes> b{};
        (void)chutedyn::trainer::encode(f, b);  // channels checked above
        send(b.data(), b.size());
        ++sent;
        if (bad_every > 0 && (frame + 1) % static_cast<std::uint64_t>(bad_every) == 0) {
          b[20] ^= 0x40;  // a flipped bit in a command: the CRC no longer matches
          send(b.data(), b.size());
          ++corrupted;
        }
        return true;
      });
  close(sock);
  std::printf("sent %llu command frames at %g Hz, %llu corrupted, %llu send errors%s\n",
              static_cast<unsigned long long>(sent), rate_hz,
              static_cast<unsigned long long>(corrupted), static_cast<unsigned long long>(errors),
              report.interrupted ? " (stopped by signal)" : "");
  return 0;
}
