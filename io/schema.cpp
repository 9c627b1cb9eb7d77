#include "io/schema.hpp"

#include "io/config_error.hpp"
#include "io/json_path.hpp"

#include <cmath>
#include <functional>
#include <set>
#include <sstream>

namespace sfrdem::io {

using nlohmann::json;

bool Range::contains(double x) const {
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  std::ostringstream s;
  if (std::isinf(lo) && std::isinf(hi)) return "any";
  if (std::isinf(hi)) {
    s << (lo_open ? "> " : ">= ") << lo;
    return s.str();
  }
  if (std::isinf(lo)) {
    s << (hi_open ? "< " : "<= ") << hi;
    return s.str();
  }
  s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  return s.str();
}

namespace {
std::string join_path(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}
const char* type_name(KeyType t) {
  switch (t) {
    case KeyType::number: return "number";
    case KeyType::integer: return "integer";
    case KeyType::boolean: return "boolean";
    case KeyType::text: return "string";
    case KeyType::vector3: return "[x, y, z]";
    case KeyType::flags3: return "[bool, bool, bool]";
    case KeyType::number_list: return "list of numbers";
    case KeyType::object_list: return "list of objects";
  }
  return "?";
}
std::string describe_json(const json& j) { return j.dump(); }
}  // namespace

Schema& Schema::add(KeySpec spec) {
  if (find(spec.path)) throw std::logic_error("schema key declared twice: " + spec.path);
  keys_.push_back(std::move(spec));
  return *this;
}

Schema& Schema::number(const std::string& path, std::optional<double> d, const std::string& unit, Range range,
                       const std::string& doc) {
  KeySpec k;
  k.path = path;
  k.type = KeyType::number;
  if (d) k.default_value = *d;
  k.required = !d;
  k.unit = unit;
  k.range = range;
  k.doc = doc;
  return add(std::move(k));
}

Schema& Schema::nullable_number(const std::string& path, const std::string& unit, Range range, const std::string& doc) {
  KeySpec k;
  k.path = path;
  k.type = KeyType::number;
  k.nullable = true;
  k.unit = unit;
  k.range = range;
  k.doc = doc;
  return add(std::move(k));
}

Schema& Schema::integer(const std::string& path, std::optional<long long> d, Range range, const std::string& doc) {
  KeySpec k;
  k.path = path;
  k.type = KeyType::integer;
  if (d) k.default_value = *d;
  k.required = !d;
  k.range = range;
  k.doc = doc;
  return add(std::move(k));
}

Schema& Schema::boolean(const std::string& path, bool d, const std::string& doc) {
  KeySpec k;
  k.path = path;
  k.type = KeyType::boolean;
  k.default_value = d;
  k.doc = doc;
  return add(std::move(k));
}

Schema& Schema::text(const std::string& path, std::optional<std::string> d, std::vector<std::string> choices,
                     const std::string& doc) {
  KeySpec k;
  k.path = path;
  k.type = KeyType::text;
  if (d) k.default_value = *d;
  k.required = !d;
  k.choices = std::move(choices);
  k.doc = doc;
  return add(std::move(k));
}

Schema& Schema::vector3(const std::string& path, std::optional<std::array<double, 3>> d, const std::string& unit,
                        const std::string& doc) {
  KeySpec k;
  k.path = path;
  k.type = KeyType::vector3;
  if (d) k.default_value = *d;
  k.required = !d;
  k.unit = unit;
  k.doc = doc;
  return add(std::move(k));
}

Schema& Schema::flags3(const std::string& path, std::array<bool, 3> d, const std::string& doc) {
  KeySpec k;
  k.path = path;
  k.type = KeyType::flags3;
  k.default_value = d;
  k.doc = doc;
  return add(std::move(k));
}

Schema& Schema::number_list(const std::string& path, std::optional<std::vector<double>> d, const std::string& unit,
                            Range range, const std::string& doc) {
  KeySpec k;
  k.path = path;
  k.type = KeyType::number_list;
  if (d) k.default_value = *d;
  k.required = !d;
  k.unit = unit;
  k.range = range;
  k.doc = doc;
  return add(std::move(k));
}

Schema& Schema::object_list(const std::string& path, std::map<std::string, std::shared_ptr<const Schema>> variants,
                            const std::string& doc) {
  KeySpec k;
  k.path = path;
  k.type = KeyType::object_list;
  k.default_value = json::array();
  k.variants = std::move(variants);
  k.doc = doc;
  return add(std::move(k));
}

Schema& Schema::include(const Schema& other, const std::string& prefix) {
  for (KeySpec k : other.keys_) {
    k.path = join_path(prefix, k.path);
    add(std::move(k));
  }
  return *this;
}

const KeySpec* Schema::find(const std::string& path) const {
  for (const auto& k : keys_)
    if (k.path == path) return &k;
  return nullptr;
}

void Schema::check_value(const KeySpec& key, const json& value, const std::string& file, const std::string& where,
                         json& resolved) const {
  auto fail = [&](const std::string& reason) { throw ConfigError(file, where, reason); };
  auto in_range = [&](double x) {
    if (!std::isfinite(x)) fail("must be a finite number");
    if (!key.range.contains(x)) {
      std::ostringstream s;
      s << "value " << x << " is out of range (allowed: " << key.range.describe() << ")";
      fail(s.str());
    }
  };
  if (value.is_null()) {
    if (!key.nullable) fail(std::string("must be a ") + type_name(key.type) + ", not null");
    set_path(resolved, key.path, value);
    return;
  }
  switch (key.type) {
    case KeyType::number:
      if (!value.is_number()) fail("must be a number, got " + describe_json(value));
      in_range(value.get<double>());
      break;
    case KeyType::integer:
      if (!value.is_number_integer()) fail("must be an integer, got " + describe_json(value));
      in_range(static_cast<double>(value.get<long long>()));
      break;
    case KeyType::boolean:
      if (!value.is_boolean()) fail("must be true or false, got " + describe_json(value));
      break;
    case KeyType::text: {
      if (!value.is_string()) fail("must be a string, got " + describe_json(value));
      if (!key.choices.empty()) {
        const auto s = value.get<std::string>();
        bool ok = false;
        std::string list;
        for (const auto& c : key.choices) {
          ok = ok || c == s;
          list += (list.empty() ? "" : ", ") + c;
        }
        if (!ok) fail("unknown value '" + s + "' (allowed: " + list + ")");
      }
      break;
    }
    case KeyType::vector3:
      if (!value.is_array() || value.size() != 3) fail("must be a list of 3 numbers, got " + describe_json(value));
      for (const auto& x : value) {
        if (!x.is_number()) fail("must be a list of 3 numbers, got " + describe_json(value));
        if (!std::isfinite(x.get<double>())) fail("must be finite");
      }
      break;
    case KeyType::flags3:
      if (!value.is_array() || value.size() != 3) fail("must be a list of 3 booleans, got " + describe_json(value));
      for (const auto& x : value)
        if (!x.is_boolean()) fail("must be a list of 3 booleans, got " + describe_json(value));
      break;
    case KeyType::number_list:
      if (!value.is_array()) fail("must be a list of numbers, got " + describe_json(value));
      for (const auto& x : value) {
        if (!x.is_number()) fail("must be a list of numbers, got " + describe_json(value));
        in_range(x.get<double>());
      }
      break;
    case KeyType::object_list: {
      if (!value.is_array()) fail("must be a list of objects");
      json items = json::array();
      for (std::size_t n = 0; n < value.size(); ++n) {
        const std::string item_where = where + "[" + std::to_string(n) + "]";
        const json& item = value[n];
        if (!item.is_object()) throw ConfigError(file, item_where, "must be an object");
        if (!item.contains("type") || !item["type"].is_string()) {
          std::string list;
          for (const auto& [name, _] : key.variants) list += (list.empty() ? "" : ", ") + name;
          throw ConfigError(file, item_where + ".type", "missing (allowed: " + list + ")");
        }
        const auto type = item["type"].get<std::string>();
        const auto it = key.variants.find(type);
        if (it == key.variants.end()) {
          std::string list;
          for (const auto& [name, _] : key.variants) list += (list.empty() ? "" : ", ") + name;
          throw ConfigError(file, item_where + ".type", "unknown type '" + type + "' (allowed: " + list + ")");
        }
        json rest = item;
        rest.erase("type");
        json r = it->second->resolve(rest, file, item_where);
        r["type"] = type;
        items.push_back(std::move(r));
      }
      set_path(resolved, key.path, items);
      return;
    }
  }
  set_path(resolved, key.path, value);
}

json Schema::resolve(const json& input, const std::string& file, const std::string& prefix) const {
  if (!input.is_object()) throw ConfigError(file, prefix, "must be a JSON object");
  json resolved = json::object();
  std::set<std::string> seen;
  // Walk the input: every leaf must be a declared key; objects must lead to declared keys.
  std::function<void(const json&, const std::string&)> walk = [&](const json& node, const std::string& path) {
    for (const auto& [name, value] : node.items()) {
      const std::string full = join_path(path, name);
      const std::string where = join_path(prefix, full);
      if (const KeySpec* key = find(full)) {
        check_value(*key, value, file, where, resolved);
        seen.insert(full);
        continue;
      }
      bool is_section = false;
      for (const auto& k : keys_) is_section = is_section || k.path.rfind(full + ".", 0) == 0;
      if (is_section) {
        if (!value.is_object()) throw ConfigError(file, where, "must be an object");
        walk(value, full);
        continue;
      }
      std::string known;
      std::set<std::string> listed;
      for (const auto& k : keys_) {
        if (!path.empty() && k.path.rfind(path + ".", 0) != 0) continue;
        std::string rest = path.empty() ? k.path : k.path.substr(path.size() + 1);
        rest = rest.substr(0, rest.find('.'));
        if (listed.insert(rest).second) known += (known.empty() ? "" : ", ") + rest;
      }
      throw ConfigError(file, where, "unknown key (known keys here: " + known + ")");
    }
  };
  walk(input, "");
  for (const auto& k : keys_) {
    if (seen.count(k.path)) continue;
    if (k.required) throw ConfigError(file, join_path(prefix, k.path), "is required");
    set_path(resolved, k.path, k.default_value);
  }
  return resolved;
}

std::string Schema::describe(const std::string& indent) const {
  std::ostringstream s;
  for (const auto& k : keys_) {
    s << indent << k.path << "  (" << type_name(k.type);
    if (!k.unit.empty()) s << ", " << k.unit;
    s << ")";
    if (k.required) s << "  required";
    else if (k.type != KeyType::object_list) s << "  default " << (k.default_value.is_null() ? "null" : k.default_value.dump());
    if (k.type == KeyType::number || k.type == KeyType::integer || k.type == KeyType::number_list)
      if (k.range.describe() != "any") s << "  range " << k.range.describe();
    if (!k.choices.empty()) {
      s << "  one of";
      for (const auto& c : k.choices) s << " " << c;
    }
    s << "\n" << indent << "    " << k.doc << "\n";
    for (const auto& [name, schema] : k.variants) {
      s << indent << "    type \"" << name << "\":\n" << schema->describe(indent + "      ");
    }
  }
  return s.str();
}

}  // namespace sfrdem::io
