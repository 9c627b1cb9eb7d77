// Fuzzed input. Every shipped scene, campaign and study file is damaged at random, the way users and
// editors damage files: wrong types, extreme and non-finite numbers, deleted, renamed and unknown
// keys, emptied or grown arrays, truncated and garbled text. Each damaged file must be accepted, or
// refused with an io::ConfigError that names it; no other exception, no crash, no hang. Refused files
// given to the program itself must exit 2, name the file, and leave no results folder behind.
//
// 1,200 inputs by default (about a minute); SFRDEM_FUZZ_INPUTS=N runs N (the long mode, by hand) and
// SFRDEM_FUZZ_SEED=S another sequence. Failures print the seed and input number that reproduce them.
#include "io/config_error.hpp"
#include "workflow/campaign/campaign_expansion.hpp"
#include "workflow/campaign/campaign_spec.hpp"
#include "scenarios/scenario.hpp"
#include "workflow/studies/speed_accuracy_spec.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace sfrdem::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

enum class FileKind { scene, campaign, study };

struct ShippedFile {
  std::string relative;  // to the source tree, e.g. "campaigns/silo-fast.json"
  FileKind kind;
  std::string text;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// Every JSON file a user is given, with what reads it; copied into `root` with its folders, so that
// the relative paths between them ("base": "../scenarios/silo/fast.json") resolve there.
std::vector<ShippedFile> copy_shipped_files(const fs::path& root) {
  std::vector<ShippedFile> files;
  const fs::path source(SFRDEM_SOURCE_DIR);
  auto add = [&](const fs::path& folder, FileKind kind, bool recursive) {
    std::vector<fs::path> found;
    auto consider = [&](const fs::directory_entry& e) {
      if (e.is_regular_file() && e.path().extension() == ".json") found.push_back(e.path());
    };
    if (recursive)
      for (const auto& e : fs::recursive_directory_iterator(source / folder)) consider(e);
    else
      for (const auto& e : fs::directory_iterator(source / folder)) consider(e);
    std::sort(found.begin(), found.end());
    for (const auto& p : found) {
      const fs::path relative = fs::relative(p, source);
      fs::create_directories((root / relative).parent_path());
      fs::copy_file(p, root / relative, fs::copy_options::overwrite_existing);
      files.push_back({relative.string(), kind, read_text(p)});
    }
  };
  add("examples", FileKind::scene, false);
  add("scenarios", FileKind::scene, true);
  add("campaigns", FileKind::campaign, false);
  add("studies", FileKind::study, false);
  return files;
}

// Reads the file as the program would before it writes anything.
void validate(const fs::path& file, FileKind kind) {
  namespace campaign = workflow::campaign;
  switch (kind) {
    case FileKind::scene:
      scenarios::load_scene_file(file.string());
      return;
    case FileKind::campaign: {
      const auto c = campaign::expand_campaign(campaign::read_campaign_file(file.string()));
      for (const auto& k : c.cases) c.type->make(io::Config(k.scene, file.string() + ", case " + k.id));
      return;
    }
    case FileKind::study: {
      const auto spec = workflow::read_speed_accuracy_file(file.string(), false);
      campaign::expand_campaign(spec.campaign);
      return;
    }
  }
}

// ---- mutations ----

struct Mutant {
  std::string text;
  std::string what;  // how it was damaged, for the failure message
};

void collect_nodes(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const auto child = at / it.key();
      out.push_back(child);
      collect_nodes(it.value(), child, out);
    }
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k) {
      const auto child = at / k;
      out.push_back(child);
      collect_nodes(j[k], child, out);
    }
  }
}

template <class T>
const T& pick(const std::vector<T>& v, std::mt19937_64& rng) {
  return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
}

json extreme_number(std::mt19937_64& rng) {
  static const std::vector<double> values = {0.0,   -1.0, -0.0, 1e308, -1e308, 5e-324, 1e-300, 1e12,
                                             1e18,  2.5,  0.5,  1e6,   -1e6,   3.0,    1e-9,   7e5};
  return pick(values, rng);
}

json other_value(std::mt19937_64& rng) {
  static const std::vector<json> values = {"nan", "NaN", "inf", "-inf", "", "1e999", "abc", "0x10", true, false,
                                           nullptr, json::array(), json::object(), json::array({1, 2}),
                                           json{{"x", 1}}, json::array({"a"}), 18446744073709551615ull,
                                           -9223372036854775807ll - 1};
  return pick(values, rng);
}

// One structural change to the document; false when the document has no node it applies to.
bool mutate_document(json& doc, std::mt19937_64& rng, std::string& what) {
  std::vector<json::json_pointer> nodes;
  collect_nodes(doc, json::json_pointer(), nodes);
  if (nodes.empty()) return false;
  const int op = std::uniform_int_distribution<int>(0, 6)(rng);
  const json::json_pointer at = pick(nodes, rng);
  json& node = doc[at];
  json& parent = doc[at.parent_pointer()];
  switch (op) {
    case 0:
      node = extreme_number(rng);
      what = at.to_string() + " = " + node.dump();
      return true;
    case 1:
      node = other_value(rng);
      what = at.to_string() + " = " + node.dump();
      return true;
    case 2:  // delete
      what = "deleted " + at.to_string();
      if (parent.is_object()) parent.erase(at.back());
      else parent.erase(std::stoul(at.back()));
      return true;
    case 3: {  // rename a key: a typo, a case change, a suffix
      if (!parent.is_object()) return false;
      std::string key = at.back();
      const int how = std::uniform_int_distribution<int>(0, 2)(rng);
      std::string renamed = how == 0 ? key + "_" : (how == 1 ? key.substr(0, key.size() - 1) : key);
      if (how == 2 && !renamed.empty()) renamed[0] = static_cast<char>(std::toupper(renamed[0]));
      if (renamed == key || renamed.empty()) renamed = key + "x";
      json value = node;
      parent.erase(key);
      parent[renamed] = value;
      what = "renamed " + at.to_string() + " to " + renamed;
      return true;
    }
    case 4: {  // an unknown key in an object
      json& target = node.is_object() ? node : (parent.is_object() ? parent : doc);
      if (!target.is_object()) return false;
      target["unexpected_key"] = 1;
      what = "added unexpected_key near " + at.to_string();
      return true;
    }
    case 5: {  // arrays: emptied, one element, or grown
      if (!node.is_array()) {
        node = json::array({node, node});
        what = at.to_string() + " wrapped in an array";
        return true;
      }
      const int how = std::uniform_int_distribution<int>(0, 2)(rng);
      if (how == 0) node = json::array();
      else if (how == 1 && !node.empty()) node = json::array({node[0]});
      else node.push_back(node.empty() ? json(1) : node.back());
      what = at.to_string() + " resized to " + std::to_string(node.size());
      return true;
    }
    default: {  // a number scaled far off, negated or zeroed
      if (!node.is_number()) return false;
      static const std::vector<double> factors = {1e9, -1.0, 1e-9, 0.0, 1e300, -1e-300};
      const double f = pick(factors, rng);
      node = node.get<double>() * f;
      what = at.to_string() + " scaled by " + std::to_string(f);
      return true;
    }
  }
}

Mutant mutate(const std::string& original, std::mt19937_64& rng) {
  const int op = std::uniform_int_distribution<int>(0, 9)(rng);
  Mutant m{original, ""};
  if (op < 6) {  // structural, once or twice
    json doc = json::parse(original);
    const int times = op == 5 ? 2 : 1;
    for (int t = 0; t < times; ++t) {
      std::string what;
      for (int attempt = 0; attempt < 8 && !mutate_document(doc, rng, what); ++attempt) {
      }
      m.what += (m.what.empty() ? "" : "; ") + what;
    }
    m.text = doc.dump(2);
    return m;
  }
  std::uniform_int_distribution<std::size_t> position(0, original.size() - 1);
  if (op == 6) {
    const std::size_t at = position(rng);
    m.text = original.substr(0, at);
    m.what = "truncated to " + std::to_string(at) + " bytes";
  } else if (op == 7) {
    const int flips = std::uniform_int_distribution<int>(1, 20)(rng);
    for (int k = 0; k < flips; ++k) m.text[position(rng)] = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    m.what = std::to_string(flips) + " bytes garbled";
  } else if (op == 8) {
    static const std::string junk = "{}[],:\"\\0123456789.eE+-nultrfas \n\t";
    const std::size_t at = position(rng);
    m.text.insert(at, 1, junk[std::uniform_int_distribution<std::size_t>(0, junk.size() - 1)(rng)]);
    m.what = "a character inserted at byte " + std::to_string(at);
  } else {
    const std::size_t at = position(rng);
    m.text.erase(at, 1);
    m.what = "byte " + std::to_string(at) + " deleted";
  }
  return m;
}

std::size_t from_environment(const char* name, std::size_t fallback) {
  const char* value = std::getenv(name);
  return value && *value ? static_cast<std::size_t>(std::stoull(value)) : fallback;
}

struct Refusal {
  const ShippedFile* file;
  Mutant mutant;
};

TEST(InputFuzz, EveryDamagedFileIsAcceptedOrRefusedByName) {
  const std::size_t inputs = from_environment("SFRDEM_FUZZ_INPUTS", 1200);
  const std::uint64_t seed = from_environment("SFRDEM_FUZZ_SEED", 1);
  const fs::path root = fs::temp_directory_path() / ("sfrdem-fuzz-" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::vector<ShippedFile> files = copy_shipped_files(root);
  ASSERT_GE(files.size(), 20u);

  std::size_t accepted = 0, refused = 0, failures = 0;
  std::vector<Refusal> refusals;
  for (std::size_t k = 0; k < inputs; ++k) {
    const ShippedFile& file = files[k % files.size()];
    std::mt19937_64 rng(seed * 1000003u + k);
    const Mutant mutant = mutate(file.text, rng);
    const fs::path path = root / file.relative;
    write_text(path, mutant.text);
    const std::string where = file.relative + " (input " + std::to_string(k) + ", seed " + std::to_string(seed) +
                              ": " + mutant.what + ")";
    try {
      validate(path, file.kind);
      ++accepted;
    } catch (const io::ConfigError& e) {
      ++refused;
      // The message names the damaged file (a campaign's case errors name the campaign file).
      if (std::string(e.what()).find(path.filename().string()) == std::string::npos) {
        ++failures;
        ADD_FAILURE() << where << ": the refusal does not name the file: " << e.what();
      } else if (refusals.size() < 60 && file.kind == FileKind::scene) {
        refusals.push_back({&file, mutant});
      }
    } catch (const std::exception& e) {
      ++failures;
      ADD_FAILURE() << where << ": escaped validation as another exception: " << e.what();
    }
    write_text(path, file.text);
  }
  std::cout << "fuzzed " << inputs << " inputs over " << files.size() << " files: " << accepted << " accepted, "
            << refused << " refused by name, " << failures << " failures\n";
  EXPECT_EQ(failures, 0u);
  // The damage is real: most mutants break a rule, and some still make a valid file.
  EXPECT_GT(refused, inputs / 3);
  EXPECT_GT(accepted, inputs / 20);

  // The program itself: exit 2, the file named, and no results folder made.
  ASSERT_FALSE(refusals.empty());
  for (std::size_t k = 0; k < refusals.size(); ++k) {
    const Refusal& r = refusals[k];
    const std::string& relative = r.file->relative;
    const fs::path path = root / relative;
    write_text(path, r.mutant.text);
    const fs::path out = root / ("out-" + std::to_string(k)), log = root / "log.txt";
    const std::string command = std::string(SFRDEM_BINARY) + " run '" + path.string() + "' --out '" + out.string() +
                                "' > '" + log.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    const std::string said = read_text(log);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << relative << " (" << r.mutant.what << "): " << said;
    EXPECT_NE(said.find(path.filename().string()), std::string::npos) << said;
    EXPECT_FALSE(fs::exists(out)) << relative << " (" << r.mutant.what << "): a refused input made " << out;
    write_text(path, r.file->text);
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace sfrdem::testing
