#pragma once
// The silo's discharge as a time series: the cumulative number of particles removed through the
// orifice (Simulation::removed_count()) at the times it was recorded, and the mean flow rate over a
// window with its blocked-jackknife standard error over the record intervals, as for the velocity
// profiles.
#include <cstdint>
#include <iosfwd>
#include <vector>

namespace sfrdem {

class Simulation;

struct FlowRate {
  double rate = 0.0;            // particles per tau: removed / duration
  double standard_error = 0.0;  // blocked jackknife over the record intervals; NaN for fewer than 2
  bool plateau = false;         // whether the blocking found its plateau (measure/blocked_jackknife.hpp)
  int intervals = 0;            // record intervals in the window
  std::uint64_t removed = 0;    // between the first and the last record in the window
  double duration = 0.0;        // time between those records
};

class FlowRateSeries {
 public:
  struct Record {
    double time = 0.0;
    std::uint64_t removed = 0;  // cumulative
    bool operator==(const Record&) const = default;
  };

  // Records must come in increasing time with a cumulative count that never decreases.
  void record(double time, std::uint64_t removed_so_far);
  void record(const Simulation& simulation);
  const std::vector<Record>& records() const { return records_; }

  // The mean rate between the first and the last record lying in [t_start, t_end] (with the frame-time
  // tolerance of the profiles). Throws std::invalid_argument when fewer than two records lie in it.
  FlowRate rate(double t_start, double t_end) const;

  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  std::vector<Record> records_;
};

}  // namespace sfrdem
