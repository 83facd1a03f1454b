// Monte Carlo campaigns in shards (lib/docs/dispersion.md, "Shards"):
// `chutedyn montecarlo CASE --shard K/M -o SHARD` flies runs K, K+M, K+2M,
// ... of the campaign and writes them, exactly, to a shard file;
// `chutedyn merge SHARD...` joins the M shards into the result of the
// unsharded campaign, so its CSV and report are the unsharded command's,
// byte for byte. Run i's inputs depend on (seed, i) alone (dispersion.hpp),
// so where it is flown does not matter.
//
// The shard file (campaign_file.hpp: the text format and the header, with
// the magic "chutedyn-montecarlo-shard 1"), then:
//   run I OK INPUTS... METRICS... [UNGUIDED...] ERROR
//                        for each of its runs in order; METRICS: descent rate,
//                        amplitude, period, drift, landing x, landing y, landed
//                        (the unguided flight's too in a guided campaign);
//                        ERROR: the failed run's message, or '-'
//   end COUNT            the number of run lines: a file cut short is refused
#ifndef CHUTEDYN_EXAMPLES_CLI_SHARD_HPP
#define CHUTEDYN_EXAMPLES_CLI_SHARD_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "campaign_file.hpp"
#include "case_file.hpp"
#include "dispersion.hpp"

namespace chutedyn::host {

// The shard file of a shard's result (monte_carlo with o.shard_index and
// o.shard_count).
std::string format_shard(const CampaignIdentity& id, const MonteCarloOptions& o,
                         const MonteCarloResult& r);

// Reads and checks the shards of one campaign (given in any order) and
// joins them into the campaign's result. False with a message naming the
// file and what is wrong: not a shard file or cut short, a field of
// another campaign (which field, and both values), a shard given twice,
// a shard missing, runs that are not the shard's.
// progress: after each shard read (shards done, of how many).
bool merge_shards(const std::vector<std::string>& paths, CampaignIdentity& id,
                  MonteCarloResult& out, std::string& error, const ProgressCallback& progress = {});

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CLI_SHARD_HPP
