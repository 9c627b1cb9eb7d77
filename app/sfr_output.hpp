#pragma once
// JSON and CSV forms of the sfr module's results for `sfrdem sfr ...`, and atomic file writing.
#include "sfr/couette_prediction.hpp"
#include "sfr/silo_prediction.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace sfrdem::app::sfr_output {

nlohmann::ordered_json to_json(const sfr::Profile& profile);
nlohmann::ordered_json to_json(const sfr::HalfWidthFit& fit);
nlohmann::ordered_json to_json(const sfr::LineFit& fit);
nlohmann::ordered_json to_json(const sfr::MeanSquareWidth& width);
nlohmann::ordered_json to_json(const sfr::GaussianFit& fit);
nlohmann::ordered_json to_json(const sfr::DriftOptions& options);
nlohmann::ordered_json to_json(const sfr::InfluenceOptions& options);

// The summary (options and fitted widths under plain keys) and the profiles of a prediction.
nlohmann::ordered_json couette_summary(const sfr::CouettePrediction& prediction);
nlohmann::ordered_json couette_profiles(const sfr::CouettePrediction& prediction);
std::string couette_csv(const sfr::CouettePrediction& prediction);
nlohmann::ordered_json silo_summary(const sfr::SiloPrediction& prediction);
nlohmann::ordered_json silo_profiles(const sfr::SiloPrediction& prediction);
std::string silo_csv(const sfr::SiloPrediction& prediction);

// Writes `text` to folder/name.tmp and renames it over folder/name, so that a reader never sees a
// half-written file; creates the folder if needed.
void write_atomically(const std::filesystem::path& folder, const std::string& name, const std::string& text);

}  // namespace sfrdem::app::sfr_output
