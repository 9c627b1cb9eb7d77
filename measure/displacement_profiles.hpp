#pragma once
// Velocity profiles by the thesis's displacement method (docs/physics/dem.md §4.4 silo, §5.4 Couette):
// every particle present in two frames gives one sample, its displacement over the time between
// them, placed at the midpoint. Frames come from snapshot files or from the live simulation
// (capture_positions); the accumulators see only PositionFrames, so both routes give the same numbers.
//
// Feeding: add_frame(frame) pairs each frame with the one before (consecutive snapshots, as the
// thesis does); add_pair(first, second) takes any pair. Pairs are used only when both frames lie
// in the averaging window, and each goes to the time block holding its midpoint. The blocks are fine
// (one per pair by default); the errors of the pooled profile, and of anything read off it, are the
// blocked jackknife over them (profiles re-pooled without a group of blocks: the *_without forms).
// save()/load() carry the whole state, the last frame included, so a resumed run continues bit for bit.
//
// DisplacementProfile is the method over any geometry (measure/displacement_mapping.hpp); the silo's
// and the Couette cell's profiles are two settings of it, with the profiles they report.
#include "measure/displacement_mapping.hpp"
#include "measure/profile_bins.hpp"
#include "measure/profile_frame.hpp"

#include <iosfwd>
#include <optional>
#include <vector>

namespace sfrdem {

struct PairStatistics {
  std::uint64_t pairs_offered = 0;      // pairs given to the accumulator
  std::uint64_t pairs_used = 0;         // of those, the pairs inside the averaging window
  std::uint64_t particles_matched = 0;  // over the used pairs
  std::uint64_t particles_dropped = 0;  // present in only one frame of a used pair
};

// A pair of frames inside the averaging window: its time block, its time step and its particles.
struct AcceptedPair {
  int block = 0;
  double dt = 0.0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> matched;  // slots (first, second), by id
};

// Keeps the last frame so that frames can be added one at a time, and the pair statistics.
class FrameSequence {
 public:
  // Checks the pair (a later second frame, the same periodic images, no repeated id) and matches its
  // particles; nothing when it lies outside the window. Throws std::invalid_argument for a bad pair,
  // leaving the statistics untouched.
  std::optional<AcceptedPair> accept(const TimeBlocks& window, const PositionFrame& first,
                                     const PositionFrame& second);
  const PairStatistics& statistics() const { return statistics_; }
  const PositionFrame* last() const { return last_ ? &*last_ : nullptr; }
  void set_last(PositionFrame frame) { last_ = std::move(frame); }
  void save(std::ostream& out) const;
  void load(binary::Reader& in);

 private:
  std::optional<PositionFrame> last_;
  PairStatistics statistics_;
};

// ---------------------------------------------------------------------------------------------
// Any geometry: the samples of `mapping`, binned by `axis`, in every slice of `slices` that holds
// them, blocked over `window`.
class DisplacementProfile {
 public:
  // Throws std::invalid_argument, naming `who`, for a mapping or bins that cannot hold.
  DisplacementProfile(TimeBlocks window, BinAxis axis, std::vector<Slice> slices, DisplacementMapping mapping,
                      std::string who);

  void add_pair(const PositionFrame& first, const PositionFrame& second);
  void add_frame(PositionFrame frame);

  const DisplacementMapping& mapping() const { return mapping_; }
  const BlockedBins& bins() const { return bins_; }
  const PairStatistics& statistics() const { return sequence_.statistics(); }

  // The bins and the frame sequence; the owner writes what settings it was built with.
  void save(std::ostream& out) const;
  void load(binary::Reader& in);

 private:
  DisplacementMapping mapping_;
  std::string who_;
  BlockedBins bins_;
  FrameSequence sequence_;
};

// ---------------------------------------------------------------------------------------------
// Silo: the downward velocity -u_z in bins of x, in thin horizontal slices at given heights.
struct SiloProfileSettings {
  TimeBlocks window{120.0, 200.0, 10};  // thesis: 120 tau <= t <= 200 tau
  std::vector<double> heights{10.0, 30.0};  // slice centres z0 (the thesis shows 10 d and 30 d)
  double slice_thickness = 1.0;             // samples with |z_mid - z0| < thickness / 2
  double x_lo = -75.0;                      // bins cover [x_lo, x_hi): the thesis silo's walls
  double x_hi = 75.0;
  double bin_width = 1.0;
  bool operator==(const SiloProfileSettings&) const = default;
};

class SiloVelocityProfiles {
 public:
  explicit SiloVelocityProfiles(SiloProfileSettings settings);

  void add_pair(const PositionFrame& first, const PositionFrame& second);
  void add_frame(PositionFrame frame);

  const SiloProfileSettings& settings() const { return settings_; }
  std::size_t height_count() const { return settings_.heights.size(); }
  int blocks() const { return settings_.window.count; }
  // Number-weighted mean of -u_z per bin ("v_down", d/tau), with its blocked-jackknife standard error.
  sfr::Profile velocity_profile(std::size_t height) const;
  // Pooled over the blocks in `over` except those in `left_out`; no uncertainties.
  sfr::Profile velocity_profile(std::size_t height, BlockRange over, BlockRange left_out = {}) const;
  // The downward flux per unit length of x, sum(-u_z) / (pairs x bin width x slice thickness)
  // ("flux_down", particles per d per tau, summed over the periodic depth): the flux-weighted
  // view of the same samples. Its integral over x is the flow rate through the slice.
  sfr::Profile flux_profile(std::size_t height) const;
  sfr::Profile flux_profile(std::size_t height, BlockRange over, BlockRange left_out = {}) const;

  const BlockedBins& bins() const { return profile_.bins(); }  // raw counts, sums and sums of squares
  const PairStatistics& statistics() const { return profile_.statistics(); }

  void save(std::ostream& out) const;
  // Restores a state saved with the same settings (throws std::runtime_error otherwise).
  void load(std::istream& in);

 private:
  SiloProfileSettings settings_;
  DisplacementProfile profile_;
};

// ---------------------------------------------------------------------------------------------
// Couette: the angular velocity omega = d(theta)/dt in bins of r about the cell axis.
struct CouetteProfileSettings {
  TimeBlocks window{500.0, 1100.0, 10};  // thesis: 500 tau <= t <= 1100 tau at omega = 0.01
  double axis_x = 0.0;  // the cell axis (vertical line through (axis_x, axis_y))
  double axis_y = 0.0;
  double r_lo = 40.0;  // bins cover [r_lo, r_hi)
  double r_hi = 60.0;
  double bin_width = 0.5;
  Slice measurement_slice{3.0, 8.0};                     // thesis: 3 d < z < 8 d
  std::vector<double> height_slice_starts{1, 3, 5, 7, 9};  // height study: z0 < z < z0 + thickness
  double height_slice_thickness = 1.0;
  double inner_radius = 40.0;           // r_in: the wall speed is v_w = omega_wall r_in
  double wall_angular_velocity = 0.01;  // omega_wall, tau^-1
  bool operator==(const CouetteProfileSettings&) const = default;
};

class CouetteVelocityProfiles {
 public:
  explicit CouetteVelocityProfiles(CouetteProfileSettings settings);

  void add_pair(const PositionFrame& first, const PositionFrame& second);
  void add_frame(PositionFrame frame);

  const CouetteProfileSettings& settings() const { return settings_; }
  // Slice 0 is the measurement slice; slices 1.. are the height-study slices in the order given.
  std::size_t slice_count() const { return bins().slices().size(); }
  const Slice& slice(std::size_t k) const { return bins().slices()[k]; }
  int blocks() const { return settings_.window.count; }
  // omega(r) / omega_wall ("omega/omega_w"), number-weighted per bin.
  sfr::Profile angular_profile(std::size_t slice = 0) const;
  // v_theta(r) / v_w = omega(r) r / (omega_wall r_in) at the bin centre r ("v_theta/v_w").
  sfr::Profile linear_profile(std::size_t slice = 0) const;
  // Pooled over the blocks in `over` except those in `left_out`; no uncertainties.
  sfr::Profile linear_profile(std::size_t slice, BlockRange over, BlockRange left_out = {}) const;

  const BlockedBins& bins() const { return profile_.bins(); }  // raw sums of omega samples (tau^-1)
  const PairStatistics& statistics() const { return profile_.statistics(); }

  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  CouetteProfileSettings settings_;
  DisplacementProfile profile_;
};

}  // namespace sfrdem
