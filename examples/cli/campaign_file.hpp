// What the campaign files have in common (shard.hpp: a shard's runs;
// campaign_summary.hpp: a shard's statistics): a text of one field per
// line, every number with 17 significant digits (a double's exact round
// trip) and every text percent-encoded (bytes outside '!'..'~', and '%',
// as %XX), opening with the campaign's header:
//   MAGIC                the file's kind and format version
//   version V            the library's (CHUTEDYN_VERSION_STRING)
//   case NAME            the case's name
//   case_digest HEX      FNV-1a 64 of the bytes of the case's files (case_input_files)
//   scalar double        the scalar the campaign flies in
//   seed S
//   runs N               of the whole campaign
//   sigma F
//   sigma_theta_deg D
//   sigma_wind_direction_deg W
//   duration T           of each run, s
//   shard K M
//   guided G X Y         0 or 1; the target's x1, y1 (m)
//   release X Y          the release point's x1, y1 (m): the initial position
//   inputs COUNT NAME... the dispersed inputs' names
#ifndef CHUTEDYN_EXAMPLES_CLI_CAMPAIGN_FILE_HPP
#define CHUTEDYN_EXAMPLES_CLI_CAMPAIGN_FILE_HPP

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "dispersion.hpp"

namespace chutedyn::host {

// What makes two shards parts of the same campaign.
struct CampaignIdentity {
  std::string version, case_name, case_digest, scalar;
  std::uint64_t seed = 0;
  int runs = 0;
  double sigma = 0, sigma_theta_deg = 0, sigma_wind_direction_deg = 0, duration_s = 0;
};

// The campaign's identity: digest of the case's files (false with a
// message if one cannot be read again).
bool campaign_identity(const Case& c, const MonteCarloOptions& o, double duration_s,
                       CampaignIdentity& id, std::string& error);

// The header of a campaign file.
struct CampaignHeader {
  CampaignIdentity id;
  int index = 0, count = 1;  // shard K of M
  bool guided = false;
  double target_x_m = 0, target_y_m = 0;
  double release_x_m = 0, release_y_m = 0;
  std::vector<std::string> input_names;
};
inline constexpr int kCampaignHeaderLines = 15;  // the magic and 14 fields
// At most this many dispersed inputs (a case has about 20).
inline constexpr std::uint64_t kMaxCampaignInputs = 64;

std::string format_campaign_header(const char* magic, const CampaignHeader& h);

// Reads header line line_no (1 to kCampaignHeaderLines) into h: kind
// names the file's kind in the message for another magic ("shard"), and
// max_runs bounds the runs and shard fields. False with the reason (the
// caller names the file and line).
bool read_campaign_header_line(int line_no, const std::string& line, const char* magic,
                               const char* kind, double max_runs, CampaignHeader& h,
                               std::string& why);

// The first field in which b's campaign differs from a's, as "name X, not
// Y" (shard count, inputs, target and release included); empty if none.
std::string campaign_difference(const CampaignHeader& a, const CampaignHeader& b);

// Checks that the headers of the files (headers[k] read from paths[k]) are
// the M parts of one campaign, given in any order: each the first's
// campaign (campaign_difference, then extra(k) for what the kind adds),
// no shard twice, none missing. by_shard gets the files' indices in shard
// order. False with a message naming the file ("F: not a KIND of G's
// campaign: seed 2, not 1", "F: shard 1 of 3 again (also G)", "merge:
// shard 1 of 3 of the campaign is missing").
bool order_campaign_parts(const std::vector<std::string>& paths,
                          const std::vector<const CampaignHeader*>& headers, const char* kind,
                          const std::function<std::string(std::size_t)>& extra,
                          std::vector<std::size_t>& by_shard, std::string& error);

// Text pieces of the format.
std::string campaign_number(double v);  // %.17g
std::string campaign_escape(const std::string& text);
bool campaign_unescape(const std::string& token, std::string& text);
bool campaign_parse_double(const std::string& token, double& v);  // the whole token, finite or not
bool campaign_parse_whole(const std::string& token, double max, std::uint64_t& v);
std::vector<std::string> campaign_split(const std::string& line);  // at each space

// Calls line() for each line of the file (without its newline), reading it
// in pieces: a file may be hundreds of megabytes, so it is never held
// whole. False with a message naming the path: it cannot be read, a NUL
// byte, a line over 1 MiB, a last line without its newline, or line()
// returned false (its message).
bool for_each_campaign_line(const std::string& path,
                            const std::function<bool(const std::string&)>& line,
                            std::string& error);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CLI_CAMPAIGN_FILE_HPP
