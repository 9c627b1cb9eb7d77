#pragma once
// The SFR half-widths the thesis sets beside its friction sweep (Table 6.1): phi = 20, 22, ..., 30
// degrees for Ls = 3 d and 4 d, both wall hypotheses, computed for the campaign's own cell (radii,
// bins, fit window, fitted quantity and SFR model options). The SFR does not depend on the contact
// friction, so one table serves every case of a cell.
#include "scenarios/campaign/campaign_expansion.hpp"

#include <nlohmann/json.hpp>

namespace sfrdem::scenarios::campaign {

// One entry per distinct cell: {inner_radius, outer_radius, fit_window, bin_width, fitted_quantity,
// cases, rows: [{phi, Ls, H1, H2}]}.
nlohmann::json couette_sfr_reference(const Campaign& campaign);

}  // namespace sfrdem::scenarios::campaign
