// Monte Carlo shard files (examples/cli/shard.hpp) and summary files
// (campaign_summary.hpp) through `merge`'s readers: the bytes as one file,
// and as the first of two (the second a copy). What must hold, whatever
// the bytes: a refusal has a message that names the file; a shard merge
// that succeeds has every run of the campaign, each flown, with as many
// inputs as the campaign names, and its CSV has a line per run and the
// header; a summary merge that succeeds has consistent counts, and its
// file written and read again is written the same; the copy is always
// refused as a repeat.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "campaign_summary.hpp"
#include "fuzz_support.hpp"
#include "shard.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace chutedyn;
  static const std::string path = [] {
    char name[] = "/tmp/shard_fuzz_XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) fuzz::fail("cannot create the input file");
    close(fd);
    return std::string(name);
  }();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) fuzz::fail("cannot write the input file");
  if (size > 0 && std::fwrite(data, 1, size, f) != size) fuzz::fail("short write");
  std::fclose(f);
  host::CampaignIdentity id;
  host::MonteCarloResult r;
  std::string error;
  if (!host::merge_shards({path}, id, r, error)) {
    if (error.find(path) == std::string::npos && error.find("merge:") == std::string::npos)
      fuzz::fail("a refusal that names neither the file nor the merge");
  } else {
    if (r.runs.size() != static_cast<std::size_t>(id.runs)) fuzz::fail("runs missing");
    for (const host::MonteCarloRun& run : r.runs)
      if (!run.flown || run.inputs.size() != r.input_names.size())
        fuzz::fail("a merged run not flown or with the wrong inputs");
    const std::string csv = host::format_monte_carlo_csv(r);
    std::size_t lines = 0;
    for (const char c : csv)
      lines += c == '\n';
    if (lines != r.runs.size() + 1) fuzz::fail("the CSV's lines are not its runs and the header");
    // The report must not crash on any accepted campaign.
    host::Case c;
    c.name = id.case_name;
    (void)host::format_monte_carlo_report(c, r);
    if (host::merge_shards({path, path}, id, r, error)) fuzz::fail("a shard merged with itself");
  }
  host::CampaignSummary s;
  if (!host::merge_summaries({path}, s, error)) {
    if (error.find(path) == std::string::npos && error.find("merge:") == std::string::npos)
      fuzz::fail("a summary refusal that names neither the file nor the merge");
    return 0;
  }
  if (s.ok > s.flown || s.moments.n != s.ok || s.landing.count != s.ok ||
      s.moments.dimension() != s.variables.size())
    fuzz::fail("a merged summary's counts disagree");
  const std::string text = host::format_summary_file(s);
  (void)host::format_summary_report(s);
  std::FILE* g = std::fopen(path.c_str(), "wb");
  if (g == nullptr || std::fwrite(text.data(), 1, text.size(), g) != text.size())
    fuzz::fail("cannot write the summary again");
  std::fclose(g);
  host::CampaignSummary again;
  if (!host::merge_summaries({path}, again, error)) fuzz::fail("a written summary is refused");
  if (host::format_summary_file(again) != text) fuzz::fail("a summary read back differs");
  if (host::merge_summaries({path, path}, again, error)) fuzz::fail("a summary merged with itself");
  return 0;
}
