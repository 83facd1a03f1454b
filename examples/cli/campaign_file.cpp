#include "campaign_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include "chutedyn/port/host/text_file.hpp"
#include "chutedyn/version.hpp"

namespace chutedyn::host {
namespace {

// No line of a campaign file is near this: a run's line is about 30
// numbers, a summary's longest about 40.
constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

std::uint64_t fnv1a(std::uint64_t h, const std::string& bytes) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace

std::string campaign_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string campaign_escape(const std::string& text) {
  static const char* const hex = "0123456789ABCDEF";
  std::string s;
  for (const char ch : text) {
    const auto b = static_cast<unsigned char>(ch);
    if (b > 0x20 && b < 0x7F && b != '%') {
      s += ch;
    } else {
      s += '%';
      s += hex[b >> 4];
      s += hex[b & 15];
    }
  }
  return s.empty() ? std::string("%") : s;  // "%" alone: the empty text
}

bool campaign_unescape(const std::string& token, std::string& text) {
  text.clear();
  if (token == "%") return true;
  for (std::size_t i = 0; i < token.size(); ++i) {
    if (token[i] != '%') {
      text += token[i];
      continue;
    }
    if (i + 2 >= token.size()) return false;
    const auto digit = [](char c) {
      return c >= '0' && c <= '9' ? c - '0' : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
    };
    const int hi = digit(token[i + 1]), lo = digit(token[i + 2]);
    if (hi < 0 || lo < 0) return false;
    text += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return true;
}

bool campaign_parse_double(const std::string& token, double& v) {
  if (token.empty()) return false;
  char* end = nullptr;
  v = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

bool campaign_parse_whole(const std::string& token, double max, std::uint64_t& v) {
  if (token.empty() || token.size() > 20) return false;
  for (const char c : token)
    if (c < '0' || c > '9') return false;
  errno = 0;
  const unsigned long long x = std::strtoull(token.c_str(), nullptr, 10);
  if (errno != 0 || static_cast<double>(x) > max) return false;
  v = x;
  return true;
}

std::vector<std::string> campaign_split(const std::string& line) {
  std::vector<std::string> t;
  std::size_t start = 0;
  while (start <= line.size()) {
    const std::size_t space = line.find(' ', start);
    const std::size_t end = space == std::string::npos ? line.size() : space;
    t.push_back(line.substr(start, end - start));
    if (space == std::string::npos) break;
    start = space + 1;
  }
  return t;
}

bool for_each_campaign_line(const std::string& path,
                            const std::function<bool(const std::string&)>& line,
                            std::string& error) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  std::string pending;
  char buf[1 << 16];
  bool ok = true;
  while (ok) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f);
    if (n == 0) break;
    for (std::size_t i = 0; i < n && ok; ++i) {
      if (buf[i] == '\0') {
        error = path + ": a NUL byte: not a campaign file";
        ok = false;
      } else if (buf[i] == '\n') {
        ok = line(pending);
        pending.clear();
      } else if (pending.size() >= kMaxLineBytes) {
        error = path + ": a line longer than 1 MiB: not a campaign file";
        ok = false;
      } else {
        pending += buf[i];
      }
    }
  }
  const bool read_error = std::ferror(f) != 0;
  std::fclose(f);
  if (!ok) return false;
  if (read_error) {
    error = path + ": read error";
    return false;
  }
  if (!pending.empty()) {
    error = path + ": the last line has no newline: the file is cut short";
    return false;
  }
  return true;
}

bool campaign_identity(const Case& c, const MonteCarloOptions& o, double duration_s,
                       CampaignIdentity& id, std::string& error) {
  id = CampaignIdentity{};
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const std::string& p : case_input_files(c)) {
    std::string bytes;
    if (!port::host::read_text_file(p, bytes, error)) return false;
    h = fnv1a(h, bytes);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  id.version = CHUTEDYN_VERSION_STRING;
  id.case_name = c.name;
  id.case_digest = hex;
  id.scalar = "double";  // fly() flies every campaign in double
  id.seed = o.seed;
  id.runs = o.runs;
  id.sigma = o.sigma;
  id.sigma_theta_deg = o.sigma_theta_deg;
  id.sigma_wind_direction_deg = o.sigma_wind_direction_deg;
  id.duration_s = duration_s;
  return true;
}

std::string format_campaign_header(const char* magic, const CampaignHeader& h) {
  const CampaignIdentity& id = h.id;
  std::string s = std::string(magic) + "\n";
  s += "version " + campaign_escape(id.version) + "\n";
  s += "case " + campaign_escape(id.case_name) + "\n";
  s += "case_digest " + id.case_digest + "\n";
  s += "scalar " + campaign_escape(id.scalar) + "\n";
  s += "seed " + std::to_string(id.seed) + "\n";
  s += "runs " + std::to_string(id.runs) + "\n";
  s += "sigma " + campaign_number(id.sigma) + "\n";
  s += "sigma_theta_deg " + campaign_number(id.sigma_theta_deg) + "\n";
  s += "sigma_wind_direction_deg " + campaign_number(id.sigma_wind_direction_deg) + "\n";
  s += "duration " + campaign_number(id.duration_s) + "\n";
  s += "shard " + std::to_string(h.index) + " " + std::to_string(h.count) + "\n";
  s += std::string("guided ") + (h.guided ? "1 " : "0 ") + campaign_number(h.target_x_m) + " " +
       campaign_number(h.target_y_m) + "\n";
  s += "release " + campaign_number(h.release_x_m) + " " + campaign_number(h.release_y_m) + "\n";
  s += "inputs " + std::to_string(h.input_names.size());
  for (const std::string& n : h.input_names)
    s += " " + campaign_escape(n);
  s += "\n";
  return s;
}

bool read_campaign_header_line(int line_no, const std::string& line, const char* magic,
                               const char* kind, double max_runs, CampaignHeader& s,
                               std::string& why) {
  static const char* const kFields[] = {"version",
                                        "case",
                                        "case_digest",
                                        "scalar",
                                        "seed",
                                        "runs",
                                        "sigma",
                                        "sigma_theta_deg",
                                        "sigma_wind_direction_deg",
                                        "duration",
                                        "shard",
                                        "guided",
                                        "release",
                                        "inputs"};
  const auto bad = [&](const std::string& reason) {
    why = reason;
    return false;
  };
  if (line_no == 1)
    return line == magic ? true : bad(std::string("not a chutedyn montecarlo ") + kind + " file");
  const std::vector<std::string> t = campaign_split(line);
  const int h = line_no - 2;
  if (t[0] != kFields[h]) return bad(std::string("expected the field '") + kFields[h] + "'");
  const auto one = [&](std::size_t n) { return t.size() == n + 1; };
  std::uint64_t u = 0, v = 0;
  switch (h) {
    case 0:
      return one(1) && campaign_unescape(t[1], s.id.version) ? true : bad("bad version");
    case 1:
      return one(1) && campaign_unescape(t[1], s.id.case_name) ? true : bad("bad case name");
    case 2:
      // Written as it is made (campaign_identity): 16 lowercase hex digits,
      // never escaped, so read only so.
      if (!one(1) || t[1].size() != 16 ||
          t[1].find_first_not_of("0123456789abcdef") != std::string::npos)
        return bad("bad case_digest");
      s.id.case_digest = t[1];
      return true;
    case 3:
      return one(1) && campaign_unescape(t[1], s.id.scalar) ? true : bad("bad scalar");
    case 4:
      return one(1) && campaign_parse_whole(t[1], 2e19, s.id.seed) ? true : bad("bad seed");
    case 5:
      if (!one(1) || !campaign_parse_whole(t[1], max_runs, u) || u < 1) return bad("bad runs");
      s.id.runs = static_cast<int>(u);
      return true;
    case 6:
      return one(1) && campaign_parse_double(t[1], s.id.sigma) ? true : bad("bad sigma");
    case 7:
      return one(1) && campaign_parse_double(t[1], s.id.sigma_theta_deg)
                 ? true
                 : bad("bad sigma_theta_deg");
    case 8:
      return one(1) && campaign_parse_double(t[1], s.id.sigma_wind_direction_deg)
                 ? true
                 : bad("bad sigma_wind_direction_deg");
    case 9:
      return one(1) && campaign_parse_double(t[1], s.id.duration_s) ? true : bad("bad duration");
    case 10:
      if (!one(2) || !campaign_parse_whole(t[1], max_runs, u) ||
          !campaign_parse_whole(t[2], max_runs, v) || v < 1 || u >= v ||
          static_cast<int>(v) > s.id.runs)
        return bad("bad shard: expected K M with 0 <= K < M <= runs");
      s.index = static_cast<int>(u);
      s.count = static_cast<int>(v);
      return true;
    case 11:
      if (!one(3) || (t[1] != "0" && t[1] != "1") || !campaign_parse_double(t[2], s.target_x_m) ||
          !campaign_parse_double(t[3], s.target_y_m))
        return bad("bad guided");
      s.guided = t[1] == "1";
      return true;
    case 12:
      return one(2) && campaign_parse_double(t[1], s.release_x_m) &&
                     campaign_parse_double(t[2], s.release_y_m)
                 ? true
                 : bad("bad release");
    default:
      if (t.size() < 2 || !campaign_parse_whole(t[1], kMaxCampaignInputs, u) || t.size() != u + 2)
        return bad("bad inputs");
      for (std::size_t k = 2; k < t.size(); ++k) {
        std::string name;
        if (!campaign_unescape(t[k], name)) return bad("bad input name");
        s.input_names.push_back(name);
      }
      return true;
  }
}

std::string campaign_difference(const CampaignHeader& ha, const CampaignHeader& hb) {
  const CampaignIdentity& a = ha.id;
  const CampaignIdentity& b = hb.id;
  const auto number = campaign_number;
  if (a.version != b.version) return "version " + b.version + ", not " + a.version;
  if (a.case_name != b.case_name) return "case " + b.case_name + ", not " + a.case_name;
  if (a.case_digest != b.case_digest)
    return "case_digest " + b.case_digest + ", not " + a.case_digest + " (the case's files differ)";
  if (a.scalar != b.scalar) return "scalar " + b.scalar + ", not " + a.scalar;
  if (a.seed != b.seed) return "seed " + std::to_string(b.seed) + ", not " + std::to_string(a.seed);
  if (a.runs != b.runs) return "runs " + std::to_string(b.runs) + ", not " + std::to_string(a.runs);
  if (a.sigma != b.sigma) return "sigma " + number(b.sigma) + ", not " + number(a.sigma);
  if (a.sigma_theta_deg != b.sigma_theta_deg)
    return "sigma_theta_deg " + number(b.sigma_theta_deg) + ", not " + number(a.sigma_theta_deg);
  if (a.sigma_wind_direction_deg != b.sigma_wind_direction_deg)
    return "sigma_wind_direction_deg " + number(b.sigma_wind_direction_deg) + ", not " +
           number(a.sigma_wind_direction_deg);
  if (a.duration_s != b.duration_s)
    return "duration " + number(b.duration_s) + ", not " + number(a.duration_s);
  if (hb.count != ha.count)
    return "shard count " + std::to_string(hb.count) + ", not " + std::to_string(ha.count);
  if (hb.guided != ha.guided || hb.input_names != ha.input_names ||
      hb.target_x_m != ha.target_x_m || hb.target_y_m != ha.target_y_m ||
      hb.release_x_m != ha.release_x_m || hb.release_y_m != ha.release_y_m)
    return "other dispersed inputs, target or release point";
  return {};
}

bool order_campaign_parts(const std::vector<std::string>& paths,
                          const std::vector<const CampaignHeader*>& headers, const char* kind,
                          const std::function<std::string(std::size_t)>& extra,
                          std::vector<std::size_t>& by_shard, std::string& error) {
  std::map<int, std::size_t> index;
  for (std::size_t k = 0; k < headers.size(); ++k) {
    const CampaignHeader& h = *headers[k];
    if (k > 0) {
      std::string d = campaign_difference(*headers[0], h);
      if (d.empty() && extra) d = extra(k);
      if (!d.empty()) {
        error = paths[k] + ": not a " + kind + " of " + paths[0] + "'s campaign: " + d;
        return false;
      }
    }
    const auto seen = index.find(h.index);
    if (seen != index.end()) {
      error = paths[k] + ": shard " + std::to_string(h.index) + " of " + std::to_string(h.count) +
              " again (also " + paths[seen->second] + ")";
      return false;
    }
    index[h.index] = k;
  }
  const int count = headers.empty() ? 0 : headers[0]->count;
  by_shard.clear();
  for (int k = 0; k < count; ++k) {
    const auto at = index.find(k);
    if (at == index.end()) {
      error = "merge: shard " + std::to_string(k) + " of " + std::to_string(count) +
              " of the campaign is missing";
      return false;
    }
    by_shard.push_back(at->second);
  }
  return true;
}

}  // namespace chutedyn::host
