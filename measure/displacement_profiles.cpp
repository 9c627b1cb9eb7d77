#include "measure/displacement_profiles.hpp"

#include "measure/profile_serialization.hpp"

#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>

namespace sfrdem {

// ---------------------------------------------------------------------------------------------
// Frame pairs

std::optional<AcceptedPair> FrameSequence::accept(const TimeBlocks& window, const PositionFrame& first,
                                                  const PositionFrame& second) {
  if (!(second.time > first.time))
    throw std::invalid_argument("velocity profile: the second frame (step " + std::to_string(second.step) +
                                ", t = " + std::to_string(second.time) + ") is not later than the first (step " +
                                std::to_string(first.step) + ", t = " + std::to_string(first.time) + ")");
  if (!(first.images == second.images))
    throw std::invalid_argument("velocity profile: frames at steps " + std::to_string(first.step) + " and " +
                                std::to_string(second.step) + " have different periodic boundaries");
  const auto block = window.block_of(first.time, second.time);
  std::optional<AcceptedPair> pair;
  if (block) pair = AcceptedPair{*block, second.time - first.time, match_by_id(first, second)};
  ++statistics_.pairs_offered;
  if (pair) {
    const std::size_t matched = pair->matched.size();
    ++statistics_.pairs_used;
    statistics_.particles_matched += matched;
    statistics_.particles_dropped += (first.size() - matched) + (second.size() - matched);
  }
  return pair;
}

void FrameSequence::save(std::ostream& out) const {
  using namespace binary;
  put_u64(out, statistics_.pairs_offered);
  put_u64(out, statistics_.pairs_used);
  put_u64(out, statistics_.particles_matched);
  put_u64(out, statistics_.particles_dropped);
  put_u32(out, last_ ? 1u : 0u);
  if (last_) save_frame(out, *last_);
}

void FrameSequence::load(binary::Reader& in) {
  statistics_.pairs_offered = in.u64();
  statistics_.pairs_used = in.u64();
  statistics_.particles_matched = in.u64();
  statistics_.particles_dropped = in.u64();
  const auto has_last = in.u32();
  if (has_last > 1) in.fail("is corrupt (bad frame flag)");
  last_.reset();
  if (has_last) last_ = load_frame(in);
}

// ---------------------------------------------------------------------------------------------
// Any geometry

DisplacementProfile::DisplacementProfile(TimeBlocks window, BinAxis axis, std::vector<Slice> slices,
                                         DisplacementMapping mapping, std::string who)
    : mapping_(mapping), who_(std::move(who)), bins_(window, axis, std::move(slices)) {
  check_mapping(mapping_, who_);
}

void DisplacementProfile::add_pair(const PositionFrame& first, const PositionFrame& second) {
  check_images(mapping_, first.images, who_);
  const auto pair = sequence_.accept(bins_.window(), first, second);
  if (!pair) return;
  bins_.count_pair(pair->block);
  for (const auto& [i, j] : pair->matched) {
    const DisplacementSample s = displacement_sample(mapping_, first.images, first.x[i], second.x[j], pair->dt);
    bins_.add(pair->block, s.slice_coordinate, s.bin_coordinate, s.value);
  }
}

void DisplacementProfile::add_frame(PositionFrame frame) {
  if (const PositionFrame* previous = sequence_.last()) add_pair(*previous, frame);
  sequence_.set_last(std::move(frame));
}

void DisplacementProfile::save(std::ostream& out) const {
  bins_.save(out);
  sequence_.save(out);
}

void DisplacementProfile::load(binary::Reader& in) {
  bins_.load(in);
  sequence_.load(in);
}

namespace {

constexpr std::uint32_t kStateVersion = 1;
constexpr std::uint64_t kMaxListLength = 1u << 20;

double mean_or_nan(const BinTotals& t) {
  return t.count ? t.sum / static_cast<double>(t.count) : std::numeric_limits<double>::quiet_NaN();
}

void put_window(std::ostream& out, const TimeBlocks& w) {
  binary::put_f64(out, w.start);
  binary::put_f64(out, w.end);
  binary::put_u32(out, static_cast<std::uint32_t>(w.count));
}
TimeBlocks get_window(binary::Reader& in) {
  TimeBlocks w;
  w.start = in.f64();
  w.end = in.f64();
  w.count = static_cast<int>(in.u32());
  return w;
}

template <class Settings>
void check_same_settings(binary::Reader& in, const Settings& saved, const Settings& current) {
  if (!(saved == current)) in.fail("was saved with other settings than this accumulator was built with");
}

std::vector<Slice> silo_slices(const SiloProfileSettings& s) {
  if (s.heights.empty()) throw std::invalid_argument("silo velocity profile: no heights given");
  if (!(s.slice_thickness > 0.0)) throw std::invalid_argument("silo velocity profile: slice thickness must be > 0");
  std::vector<Slice> slices;
  for (double z0 : s.heights) slices.push_back({z0 - 0.5 * s.slice_thickness, z0 + 0.5 * s.slice_thickness});
  return slices;
}

std::vector<Slice> couette_slices(const CouetteProfileSettings& s) {
  std::vector<Slice> slices{s.measurement_slice};
  for (double z0 : s.height_slice_starts) slices.push_back({z0, z0 + s.height_slice_thickness});
  return slices;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Silo

SiloVelocityProfiles::SiloVelocityProfiles(SiloProfileSettings settings)
    : settings_(std::move(settings)),
      profile_(settings_.window, BinAxis::covering(settings_.x_lo, settings_.x_hi, settings_.bin_width, "silo velocity profile"),
               silo_slices(settings_), SlabMapping{0, 2, 2, -1.0}, "silo velocity profile") {}

void SiloVelocityProfiles::add_pair(const PositionFrame& first, const PositionFrame& second) {
  profile_.add_pair(first, second);
}

void SiloVelocityProfiles::add_frame(PositionFrame frame) { profile_.add_frame(std::move(frame)); }

sfr::Profile SiloVelocityProfiles::velocity_profile(std::size_t height) const {
  return bins().pooled_profile(static_cast<int>(height), "x", "v_down",
                              [](const BinTotals& t, std::uint64_t, double) { return mean_or_nan(t); });
}

sfr::Profile SiloVelocityProfiles::velocity_profile(std::size_t height, BlockRange over, BlockRange left_out) const {
  return bins().profile(static_cast<int>(height), over, left_out, "x", "v_down",
                       [](const BinTotals& t, std::uint64_t, double) { return mean_or_nan(t); });
}

namespace {
BlockedBins::BinValue silo_flux(const SiloProfileSettings& s) {
  const double area = s.bin_width * s.slice_thickness;
  return [area](const BinTotals& t, std::uint64_t pairs, double) {
    return pairs ? t.sum / (static_cast<double>(pairs) * area) : std::numeric_limits<double>::quiet_NaN();
  };
}
}  // namespace

sfr::Profile SiloVelocityProfiles::flux_profile(std::size_t height) const {
  return bins().pooled_profile(static_cast<int>(height), "x", "flux_down", silo_flux(settings_));
}

sfr::Profile SiloVelocityProfiles::flux_profile(std::size_t height, BlockRange over, BlockRange left_out) const {
  return bins().profile(static_cast<int>(height), over, left_out, "x", "flux_down", silo_flux(settings_));
}

namespace {
constexpr char kSiloTag[9] = "SFRPSILO";
void put_settings(std::ostream& out, const SiloProfileSettings& s) {
  put_window(out, s.window);
  binary::put_f64s(out, s.heights);
  binary::put_f64(out, s.slice_thickness);
  binary::put_f64(out, s.x_lo);
  binary::put_f64(out, s.x_hi);
  binary::put_f64(out, s.bin_width);
}
SiloProfileSettings get_silo_settings(binary::Reader& in) {
  SiloProfileSettings s;
  s.window = get_window(in);
  s.heights = binary::get_f64s(in, kMaxListLength);
  s.slice_thickness = in.f64();
  s.x_lo = in.f64();
  s.x_hi = in.f64();
  s.bin_width = in.f64();
  return s;
}
}  // namespace

void SiloVelocityProfiles::save(std::ostream& out) const {
  binary::put_tag(out, kSiloTag);
  binary::put_u32(out, kStateVersion);
  put_settings(out, settings_);
  profile_.save(out);
  if (!out) throw std::runtime_error("could not write the silo velocity-profile state");
}

void SiloVelocityProfiles::load(std::istream& stream) {
  binary::Reader in(stream, "silo velocity-profile state");
  in.expect_tag(kSiloTag);
  if (const auto v = in.u32(); v != kStateVersion) in.fail("has format version " + std::to_string(v));
  check_same_settings(in, get_silo_settings(in), settings_);
  profile_.load(in);
}

// ---------------------------------------------------------------------------------------------
// Couette

CouetteVelocityProfiles::CouetteVelocityProfiles(CouetteProfileSettings settings)
    : settings_(std::move(settings)),
      profile_(settings_.window,
               BinAxis::covering(settings_.r_lo, settings_.r_hi, settings_.bin_width, "Couette velocity profile"),
               couette_slices(settings_), RotationMapping{2, settings_.axis_x, settings_.axis_y},
               "Couette velocity profile") {
  if (!(settings_.wall_angular_velocity != 0.0) || !std::isfinite(settings_.wall_angular_velocity))
    throw std::invalid_argument("Couette velocity profile: the wall angular velocity must be finite and nonzero");
  if (!(settings_.inner_radius > 0.0))
    throw std::invalid_argument("Couette velocity profile: the inner radius must be > 0");
}

void CouetteVelocityProfiles::add_pair(const PositionFrame& first, const PositionFrame& second) {
  profile_.add_pair(first, second);
}

void CouetteVelocityProfiles::add_frame(PositionFrame frame) { profile_.add_frame(std::move(frame)); }

namespace {
BlockedBins::BinValue couette_angular(const CouetteProfileSettings& s) {
  const double w = s.wall_angular_velocity;
  return [w](const BinTotals& t, std::uint64_t, double) { return mean_or_nan(t) / w; };
}
BlockedBins::BinValue couette_linear(const CouetteProfileSettings& s) {
  const double v_wall = s.wall_angular_velocity * s.inner_radius;
  return [v_wall](const BinTotals& t, std::uint64_t, double r) { return mean_or_nan(t) * r / v_wall; };
}
}  // namespace

sfr::Profile CouetteVelocityProfiles::angular_profile(std::size_t slice) const {
  return bins().pooled_profile(static_cast<int>(slice), "r", "omega/omega_w", couette_angular(settings_));
}

sfr::Profile CouetteVelocityProfiles::linear_profile(std::size_t slice) const {
  return bins().pooled_profile(static_cast<int>(slice), "r", "v_theta/v_w", couette_linear(settings_));
}

sfr::Profile CouetteVelocityProfiles::linear_profile(std::size_t slice, BlockRange over, BlockRange left_out) const {
  return bins().profile(static_cast<int>(slice), over, left_out, "r", "v_theta/v_w", couette_linear(settings_));
}

namespace {
constexpr char kCouetteTag[9] = "SFRPCOUE";
void put_settings(std::ostream& out, const CouetteProfileSettings& s) {
  using namespace binary;
  put_window(out, s.window);
  put_f64(out, s.axis_x);
  put_f64(out, s.axis_y);
  put_f64(out, s.r_lo);
  put_f64(out, s.r_hi);
  put_f64(out, s.bin_width);
  put_f64(out, s.measurement_slice.lo);
  put_f64(out, s.measurement_slice.hi);
  put_f64s(out, s.height_slice_starts);
  put_f64(out, s.height_slice_thickness);
  put_f64(out, s.inner_radius);
  put_f64(out, s.wall_angular_velocity);
}
CouetteProfileSettings get_couette_settings(binary::Reader& in) {
  CouetteProfileSettings s;
  s.window = get_window(in);
  s.axis_x = in.f64();
  s.axis_y = in.f64();
  s.r_lo = in.f64();
  s.r_hi = in.f64();
  s.bin_width = in.f64();
  s.measurement_slice.lo = in.f64();
  s.measurement_slice.hi = in.f64();
  s.height_slice_starts = binary::get_f64s(in, kMaxListLength);
  s.height_slice_thickness = in.f64();
  s.inner_radius = in.f64();
  s.wall_angular_velocity = in.f64();
  return s;
}
}  // namespace

void CouetteVelocityProfiles::save(std::ostream& out) const {
  binary::put_tag(out, kCouetteTag);
  binary::put_u32(out, kStateVersion);
  put_settings(out, settings_);
  profile_.save(out);
  if (!out) throw std::runtime_error("could not write the Couette velocity-profile state");
}

void CouetteVelocityProfiles::load(std::istream& stream) {
  binary::Reader in(stream, "Couette velocity-profile state");
  in.expect_tag(kCouetteTag);
  if (const auto v = in.u32(); v != kStateVersion) in.fail("has format version " + std::to_string(v));
  check_same_settings(in, get_couette_settings(in), settings_);
  profile_.load(in);
}

}  // namespace sfrdem
