#include "workflow/studies/speed_accuracy_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace sfrdem::workflow {

using nlohmann::json;

namespace {

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(); }

ObservableError compare(const Measurement& m, const Measurement& ref, double k, double inflation) {
  ObservableError e;
  if (!std::isfinite(m.value) || !std::isfinite(ref.value) || ref.value == 0.0) return e;
  e.delta = m.value - ref.value;
  // A missing uncertainty counts as zero: the error is then judged by its size alone.
  const double s = std::isfinite(m.uncertainty) ? m.uncertainty : 0.0;
  const double sr = std::isfinite(ref.uncertainty) ? ref.uncertainty : 0.0;
  e.combined_uncertainty = inflation * std::sqrt(s * s + sr * sr);
  e.relative_error = std::abs(e.delta) / std::abs(ref.value);
  e.significant = std::abs(e.delta) > k * e.combined_uncertainty;
  e.counted_error = std::max(0.0, std::abs(e.delta) - k * e.combined_uncertainty) / std::abs(ref.value);
  return e;
}

// max(1, sample standard deviation of the replicas' values / their rms block error).
double inflation_from_replicas(const std::vector<Measurement>& runs) {
  std::vector<Measurement> ok;
  for (const auto& r : runs)
    if (std::isfinite(r.value) && std::isfinite(r.uncertainty) && r.uncertainty > 0.0) ok.push_back(r);
  if (ok.size() < 2) return 1.0;
  double mean = 0.0, block = 0.0;
  for (const auto& r : ok) {
    mean += r.value / ok.size();
    block += r.uncertainty * r.uncertainty / ok.size();
  }
  double scatter = 0.0;
  for (const auto& r : ok) scatter += (r.value - mean) * (r.value - mean) / (ok.size() - 1);
  return std::max(1.0, std::sqrt(scatter / block));
}

}  // namespace

StudyAssessment assess_variants(const std::vector<VariantResult>& variants, const std::string& reference,
                                const std::vector<Observable>& observables, double k) {
  StudyAssessment out;
  out.significance = k;
  out.reference = reference;
  const auto ref = std::find_if(variants.begin(), variants.end(), [&](const auto& v) { return v.name == reference; });
  for (const auto& o : observables) {
    std::vector<Measurement> runs;
    for (const auto& v : variants)
      if (v.finished && (v.name == reference || v.knob == kReplicaKnob) && v.observed.count(o.key))
        runs.push_back(v.observed.at(o.key));
    out.uncertainty_inflation[o.key] = ref != variants.end() && ref->finished ? inflation_from_replicas(runs) : 1.0;
  }
  for (const auto& v : variants) out.replicas += v.finished && v.knob == kReplicaKnob ? 1 : 0;
  for (const auto& v : variants) {
    VariantAssessment a;
    a.result = v;
    if (ref != variants.end() && ref->finished && v.finished) {
      a.assessed = true;
      a.worst_counted_error = 0.0;
      bool significant = false;
      for (const auto& o : observables) {
        const auto mine = v.observed.find(o.key), theirs = ref->observed.find(o.key);
        const auto measured = [](auto it, const auto& map) { return it != map.end() && std::isfinite(it->second.value); };
        // An observable neither run measured (a height the scene has no slice at) does not apply.
        if (!measured(mine, v.observed) && !measured(theirs, ref->observed)) continue;
        const ObservableError e = (mine != v.observed.end() && theirs != ref->observed.end())
                                      ? compare(mine->second, theirs->second, k, out.uncertainty_inflation[o.key])
                                      : ObservableError{};
        a.errors[o.key] = e;
        if (!std::isfinite(e.relative_error)) {
          a.assessed = false;
          continue;
        }
        significant = significant || e.significant;
        a.worst_counted_error = std::max(a.worst_counted_error, e.counted_error);
      }
      a.faithful = a.assessed && !significant;
      a.speedup = ref->cpu_seconds / v.cpu_seconds;
    }
    out.variants.push_back(std::move(a));
  }
  // The Pareto front: cheapest first, a variant is on it when no cheaper one has an error as small.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < out.variants.size(); ++i)
    if (out.variants[i].assessed && std::isfinite(out.variants[i].result.cpu_seconds)) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return out.variants[a].result.cpu_seconds < out.variants[b].result.cpu_seconds;
  });
  double best = INFINITY;
  for (const std::size_t i : order) {
    VariantAssessment& a = out.variants[i];
    if (a.worst_counted_error < best) {
      a.on_front = true;
      best = a.worst_counted_error;
    }
    if (a.faithful && out.cheapest_faithful.empty()) out.cheapest_faithful = a.result.name;
  }
  return out;
}

json assessment_json(const StudyAssessment& a, const std::vector<Observable>& observables) {
  json out;
  out["reference"] = a.reference;
  out["significance"] = a.significance;
  out["replicas"] = a.replicas;
  out["uncertainty_inflation"] = a.uncertainty_inflation;
  out["cheapest_faithful"] = a.cheapest_faithful.empty() ? json() : json(a.cheapest_faithful);
  out["observables"] = json::array();
  for (const auto& o : observables) out["observables"].push_back({{"key", o.key}, {"label", o.label}, {"unit", o.unit}});
  out["variants"] = json::array();
  for (const auto& v : a.variants) {
    json j;
    j["name"] = v.result.name;
    j["knob"] = v.result.knob;
    j["settings"] = v.result.settings;
    j["finished"] = v.result.finished;
    j["status"] = v.result.status;
    j["assessed"] = v.assessed;
    j["faithful"] = v.faithful;
    j["on_front"] = v.on_front;
    j["worst_counted_error"] = number_or_null(v.worst_counted_error);
    j["speedup"] = number_or_null(v.speedup);
    j["cost"] = {{"cpu_seconds", number_or_null(v.result.cpu_seconds)},
                 {"wall_seconds", number_or_null(v.result.wall_seconds)},
                 {"particle_steps", number_or_null(v.result.particle_steps)},
                 {"bytes_per_particle", number_or_null(v.result.bytes_per_particle)},
                 {"particles", number_or_null(v.result.particles)}};
    for (const auto& o : observables) {
      const auto m = v.result.observed.find(o.key);
      const Measurement value = m == v.result.observed.end() ? Measurement{} : m->second;
      const auto e = v.errors.find(o.key);
      const ObservableError err = e == v.errors.end() ? ObservableError{} : e->second;
      j["observables"][o.key] = {{"value", number_or_null(value.value)},
                                 {"uncertainty", number_or_null(value.uncertainty)},
                                 {"delta", number_or_null(err.delta)},
                                 {"combined_uncertainty", number_or_null(err.combined_uncertainty)},
                                 {"relative_error", number_or_null(err.relative_error)},
                                 {"counted_error", number_or_null(err.counted_error)},
                                 {"significant", err.significant}};
    }
    out["variants"].push_back(j);
  }
  return out;
}

std::string assessment_csv(const StudyAssessment& a, const std::vector<Observable>& observables) {
  std::string csv = "variant,knob,finished,faithful,on_front,cpu_seconds,wall_seconds,particle_steps,bytes_per_particle,speedup";
  for (const auto& o : observables)
    csv += fmt::format(",{0},{0}_uncertainty,{0}_relative_error,{0}_significant", o.key);
  csv += "\n";
  auto num = [](double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : std::string(); };
  for (const auto& v : a.variants) {
    csv += fmt::format("{},\"{}\",{},{},{},{},{},{},{},{}", v.result.name, v.result.knob, v.result.finished ? 1 : 0,
                       v.faithful ? 1 : 0, v.on_front ? 1 : 0, num(v.result.cpu_seconds), num(v.result.wall_seconds),
                       num(v.result.particle_steps),
                       num(v.result.bytes_per_particle), num(v.speedup));
    for (const auto& o : observables) {
      const auto m = v.result.observed.find(o.key);
      const Measurement value = m == v.result.observed.end() ? Measurement{} : m->second;
      const auto e = v.errors.find(o.key);
      const ObservableError err = e == v.errors.end() ? ObservableError{} : e->second;
      csv += fmt::format(",{},{},{},{}", num(value.value), num(value.uncertainty), num(err.relative_error),
                         err.significant ? 1 : 0);
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace sfrdem::workflow
