#pragma once
// The judgement of a speed-accuracy study: per variant and observable, the error against the
// reference, whether it exceeds the combined statistical uncertainty (only the excess counts), the
// cost, the Pareto front of cost against counted error, and the cheapest variant that is faithful
// (no observable significantly off the reference).
//
// The uncertainty of one run is its block-averaging error over the window. Blocks a few tau long are
// correlated, and a run's value also depends on its packing, so that error can be too small. Replicas
// (variants with knob "replica": the reference with another seed) measure the run-to-run scatter
// directly; where it exceeds the block errors, every uncertainty of that observable is scaled up by
// the ratio (never down).
#include "scenarios/scene_reporting.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace sfrdem::workflow {

// What the study judges: the observables the scene reports (scenarios/scene_reporting.hpp).
using Observable = scenarios::ReportedObservable;

struct Measurement {
  double value = NAN;
  double uncertainty = NAN;  // one standard error (block averaging over the window)
};

struct VariantResult {
  std::string name;
  std::string knob;
  nlohmann::json settings;  // as written
  bool finished = false;
  std::string status;  // the run's status line ("finished", "failed: physics failure at ...", "not started")
  std::map<std::string, Measurement> observed;
  double wall_seconds = NAN;
  double cpu_seconds = NAN;  // the cost charted: all threads, not inflated by other processes
  double particle_steps = NAN;
  double bytes_per_particle = NAN;
  double particles = NAN;
};

struct ObservableError {
  double delta = NAN;                 // variant - reference
  double combined_uncertainty = NAN;  // sqrt(sigma^2 + sigma_ref^2)
  double relative_error = NAN;        // |delta| / |reference|
  double counted_error = NAN;         // max(0, |delta| - k sigma_combined) / |reference|
  bool significant = false;           // |delta| > k sigma_combined
};

struct VariantAssessment {
  VariantResult result;
  std::map<std::string, ObservableError> errors;
  bool assessed = false;       // finished, and every observable measured on both sides
  bool faithful = false;       // assessed and no observable significant
  double worst_counted_error = NAN;
  double speedup = NAN;        // reference CPU seconds / this one's
  bool on_front = false;       // Pareto-optimal in (CPU seconds, worst counted error)
};

inline constexpr const char* kReplicaKnob = "replica";

struct StudyAssessment {
  double significance = 2.0;
  // Per observable: max(1, scatter of reference and replicas / their rms block error); 1 without replicas.
  std::map<std::string, double> uncertainty_inflation;
  int replicas = 0;  // finished replicas beside the reference
  std::string reference;
  std::vector<VariantAssessment> variants;
  std::string cheapest_faithful;  // empty when the reference itself did not finish
};

// `variants` holds the reference (named `reference`) among them. k = `significance`.
StudyAssessment assess_variants(const std::vector<VariantResult>& variants, const std::string& reference,
                                const std::vector<Observable>& observables, double significance);

nlohmann::json assessment_json(const StudyAssessment& a, const std::vector<Observable>& observables);
std::string assessment_csv(const StudyAssessment& a, const std::vector<Observable>& observables);

}  // namespace sfrdem::workflow
