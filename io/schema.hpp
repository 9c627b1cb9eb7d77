#pragma once
// One declaration per configuration key gives its type, default, unit, allowed range and one line of
// documentation; validation, defaults and the `sfrdem schema` listing all come from it, so they
// cannot drift apart (the Yade attribute idea).
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sfrdem::io {

struct Range {
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = false, hi_open = false;
  static Range any() { return {}; }
  static Range positive() { return {0.0, INFINITY, true, false}; }
  static Range non_negative() { return {0.0, INFINITY, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range left_open(double a, double b) { return {a, b, true, false}; }
  static Range at_least(double a) { return {a, INFINITY, false, false}; }
  bool contains(double x) const;
  std::string describe() const;
};

enum class KeyType { number, integer, boolean, text, vector3, flags3, number_list, object_list };

class Schema;

struct KeySpec {
  std::string path;  // dotted, e.g. "contact.kn"
  KeyType type = KeyType::number;
  nlohmann::json default_value;  // null: no default (required, unless nullable)
  bool nullable = false;         // null is a meaningful value (documented in `doc`)
  bool required = false;
  std::string unit;
  Range range;
  std::vector<std::string> choices;  // text keys
  std::string doc;
  // object_list: items are objects whose "type" selects one of these schemas.
  std::map<std::string, std::shared_ptr<const Schema>> variants;
};

class Schema {
 public:
  Schema& number(const std::string& path, std::optional<double> default_value, const std::string& unit, Range range,
                 const std::string& doc);
  Schema& nullable_number(const std::string& path, const std::string& unit, Range range, const std::string& doc);
  Schema& integer(const std::string& path, std::optional<long long> default_value, Range range, const std::string& doc);
  Schema& boolean(const std::string& path, bool default_value, const std::string& doc);
  Schema& text(const std::string& path, std::optional<std::string> default_value, std::vector<std::string> choices,
               const std::string& doc);
  Schema& vector3(const std::string& path, std::optional<std::array<double, 3>> default_value, const std::string& unit,
                  const std::string& doc);
  Schema& flags3(const std::string& path, std::array<bool, 3> default_value, const std::string& doc);
  Schema& number_list(const std::string& path, std::optional<std::vector<double>> default_value,
                      const std::string& unit, Range range, const std::string& doc);
  Schema& object_list(const std::string& path, std::map<std::string, std::shared_ptr<const Schema>> variants,
                      const std::string& doc);
  // Merges another schema's keys under `prefix` (for example the engine keys every scene shares).
  Schema& include(const Schema& other, const std::string& prefix = "");

  // Validates `input` and returns it with every default filled in. Throws ConfigError naming `file`
  // and the JSON path of the first problem.
  nlohmann::json resolve(const nlohmann::json& input, const std::string& file, const std::string& prefix = "") const;

  const std::vector<KeySpec>& keys() const { return keys_; }
  const KeySpec* find(const std::string& path) const;
  // Human-readable listing: key, type, default, unit, allowed values, documentation.
  std::string describe(const std::string& indent = "") const;

 private:
  Schema& add(KeySpec spec);
  void check_value(const KeySpec& key, const nlohmann::json& value, const std::string& file,
                   const std::string& where, nlohmann::json& resolved) const;
  std::vector<KeySpec> keys_;
};

}  // namespace sfrdem::io
