#pragma once
// Cases that agree on every key that shapes the packing start from one packing, as the thesis did
// (one packing per friction value, shared by the shear-rate runs): the first such case makes it and
// saves packing.dump; the others read that file (packing.method = file) and are run after it.
#include "workflow/campaign/campaign_expansion.hpp"

#include <string>
#include <vector>

namespace sfrdem::workflow::campaign {

// The key prefixes a scene reads only after its packing has settled: the Couette's shear.*, the
// silo's drain.*, and both scenes' measure.*, sfr.*, output.*. Empty for a scene without a packing
// phase (box), which never shares.
std::vector<std::string> post_packing_prefixes(const std::string& scenario);

// Groups the cases, rewrites the scenes of those that reuse a packing (and gives every case of a
// group the seed derived from the id of the case that makes the packing), and records who makes
// which packing in packing_from / packing_users.
void share_packings(Campaign& campaign);

// The packing a case starts from, relative to its scene file scenes/<id>.json.
std::string shared_packing_file(const std::string& producer_id);

}  // namespace sfrdem::workflow::campaign
