#include "scenarios/campaign/sfr_reference.hpp"

#include "io/config.hpp"
#include "scenarios/comparison/sfr_settings.hpp"
#include "sfr/couette_prediction.hpp"
#include "sfr/parse_option.hpp"

#include <cmath>
#include <map>

namespace sfrdem::scenarios::campaign {

using nlohmann::json;

namespace {

double or_default(const io::Config& c, const std::string& key, double fallback) {
  return c.is_null(key) ? fallback : c.number(key);
}

json nan_as_null(double x) { return std::isfinite(x) ? json(x) : json(); }

}  // namespace

json couette_sfr_reference(const Campaign& campaign) {
  json out = json::array();
  std::map<std::string, std::size_t> cell_index;
  for (const auto& k : campaign.cases) {
    const io::Config c(k.scene, campaign.spec.file);
    sfr::CouetteParams base;
    base.r_in = c.number("geometry.inner_radius");
    base.r_out = c.number("geometry.outer_radius");
    const sfr::FitWindow fallback = sfr::default_couette_fit_window(base.r_in, base.r_out);
    base.fit_window = {or_default(c, "measure.fit_lo", fallback.lo), or_default(c, "measure.fit_hi", fallback.hi)};
    base.sample_spacing = c.number("measure.bin_width");
    base.fit_quantity = sfr::parse_option<sfr::FitQuantity>(c.text("sfr.fit_quantity"));
    base.drift = drift_options(c);
    base.influence = influence_options(c);
    json sfr_options = k.scene["sfr"];
    for (const char* varied_here : {"Ls", "phi", "wall"}) sfr_options.erase(varied_here);
    const json cell = {{"inner_radius", base.r_in},
                       {"outer_radius", base.r_out},
                       {"fit_window", {base.fit_window.lo, base.fit_window.hi}},
                       {"bin_width", base.sample_spacing},
                       {"fitted_quantity", c.text("sfr.fit_quantity")},
                       {"sfr_options", sfr_options}};
    const auto [it, fresh] = cell_index.emplace(cell.dump(), out.size());
    if (!fresh) {
      out[it->second]["cases"].push_back(k.id);
      continue;
    }
    json entry = cell;
    entry["cases"] = json::array({k.id});
    entry["rows"] = json::array();
    for (const double Ls : {3.0, 4.0})
      for (int phi = 20; phi <= 30; phi += 2) {
        sfr::CouetteParams p = base;
        p.Ls = Ls;
        p.phi_deg = phi;
        json row = {{"phi", phi}, {"Ls", Ls}};
        try {
          const sfr::CouettePrediction prediction = sfr::couette_prediction(p);
          row["H1"] = nan_as_null(prediction.h1.fit(p.fit_quantity).half_width);
          row["H2"] = nan_as_null(prediction.h2.fit(p.fit_quantity).half_width);
        } catch (const std::exception& e) {
          row["H1"] = nullptr;
          row["H2"] = nullptr;
          row["error"] = e.what();
        }
        entry["rows"].push_back(row);
      }
    out.push_back(entry);
  }
  return out;
}

}  // namespace sfrdem::scenarios::campaign
