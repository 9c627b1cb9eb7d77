#pragma once
// Case ids: they name the case's scene file and results folder, so they are readable, stable (the
// same campaign gives the same ids) and safe as file names: "<entry name>_<key>-<value>_...", each
// key by its last part ("mu" for contact.mu) unless two keys of the campaign share that part.
#include "workflow/campaign/campaign_spec.hpp"
#include "scenarios/report_text.hpp"

#include <set>
#include <string>
#include <vector>

namespace sfrdem::workflow::campaign {

class CaseNamer {
 public:
  explicit CaseNamer(const std::vector<std::string>& keys);
  // An entry's name (or, without one, its settings) joined with the vary values; "base" if nothing.
  std::string id(const std::string& entry_name, const std::vector<Setting>& entry_settings,
                 const std::vector<Setting>& vary_point) const;
  std::string label(const Setting& setting) const;

 private:
  std::set<std::string> ambiguous_;  // last parts that two different keys share
};

// "contact.mu = 0.1, seed = 3": a case's settings in one line.
std::string describe_settings(const std::vector<Setting>& settings);

// Refuses a case name that could not name a folder (letters, digits and . _ + - only).
void check_case_name(const std::string& file, const std::string& where, const std::string& name);

}  // namespace sfrdem::workflow::campaign
