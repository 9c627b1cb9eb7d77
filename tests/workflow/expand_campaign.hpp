#pragma once
// A campaign expanded in memory, for the tests of what expansion, packing sharing and cost plans make
// of it without running a case.
#include "workflow/campaign/campaign_expansion.hpp"

#include <nlohmann/json.hpp>

namespace sfrdem::testing {

// The campaign of `blocks` ("vary", "cases", as JSON text) on the scene `base`, expanded.
inline workflow::campaign::Campaign expand_with_base(const nlohmann::json& base, const char* blocks) {
  nlohmann::ordered_json c = nlohmann::ordered_json::parse(blocks);
  c["campaign"] = "t";
  c["base"] = nlohmann::ordered_json::parse(base.dump());
  return workflow::campaign::expand_campaign(workflow::campaign::parse_campaign(c, "/tmp/sfrdem-campaign/t.json"));
}

}  // namespace sfrdem::testing
