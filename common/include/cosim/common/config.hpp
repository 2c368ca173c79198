// Case-file access with validation that names the JSON path of every error.
//
// A Config is a view of one JSON object inside a case file. Every key a program
// reads is asked for through it, with its type, default and range; check_unknown()
// then reports any key nobody asked for, so that a misspelt key never passes
// silently. Paths are written the way `cosim run --set` takes them: "fluid.cfl",
// "structure.shape.x_m.3".
#pragma once

#include <nlohmann/json.hpp>

#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& path, const std::string& what);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Closed or open bounds for a number; an unset side is unbounded.
struct Bounds {
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  static Bounds positive() { return {0.0, std::nullopt, true, false}; }
  static Bounds non_negative() { return {0.0, std::nullopt, false, false}; }
  static Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
};

class Config {
 public:
  // Reads a case file and applies --set style overrides ("a.b=VALUE"; VALUE is
  // parsed as JSON, and taken as a string when it is not JSON).
  static Config load(const std::string& file, const std::vector<std::string>& overrides = {});
  static Config from_json(nlohmann::json document, const std::string& origin = "<json>");

  // Getters without a fallback require the key; the *_or forms give the fallback
  // when the key is absent (a present key is validated all the same).

  // Sub-objects. section() requires the key; optional_section() gives an empty
  // object when it is absent.
  Config section(const std::string& key) const;
  Config optional_section(const std::string& key) const;
  bool has(const std::string& key) const;

  double real(const std::string& key, Bounds b = {}) const;
  double real_or(const std::string& key, double fallback, Bounds b = {}) const;
  long integer(const std::string& key, long lo = std::numeric_limits<long>::min(),
               long hi = std::numeric_limits<long>::max()) const;
  long integer_or(const std::string& key, long fallback, long lo, long hi) const;
  bool boolean(const std::string& key) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::vector<std::string>& choices = {}) const;
  std::string string_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices = {}) const;
  // A file name; a relative one is taken from the case file's directory
  // (COSIM_CASE_DIR when the launcher started this program).
  std::string file_path(const std::string& key) const;
  std::vector<double> reals(const std::string& key, Bounds b = {}, std::size_t min_size = 0) const;
  std::vector<std::vector<double>> real_table(const std::string& key, Bounds b = {}) const;

  // The full path of a key in this section, for error messages of the caller.
  std::string path_of(const std::string& key) const;
  ConfigError error(const std::string& key, const std::string& what) const;

  // Throws for the first key below this section that was never asked for, with
  // the closest known key as a suggestion.
  void check_unknown() const;
  // Marks a whole subtree as read (for a key that another program validates).
  void accept_subtree(const std::string& key) const;

  const nlohmann::json& json() const { return *node_; }
  const nlohmann::json& document() const { return *root_; }
  const std::string& origin() const { return shared_->origin; }

 private:
  struct Shared {
    std::string origin;
    std::set<std::string> asked;     // every path asked for, present or not
    std::set<std::string> accepted;  // subtrees taken as read
    std::set<std::string> warned;    // deprecated spellings already reported
  };
  Config(std::shared_ptr<const nlohmann::json> root, const nlohmann::json* node, std::string path,
         std::shared_ptr<Shared> shared);
  const nlohmann::json* lookup(const std::string& key) const;
  std::string spelled(const std::string& key) const;
  void check_bounds(const std::string& key, double v, const Bounds& b) const;

  std::shared_ptr<const nlohmann::json> root_;
  const nlohmann::json* node_;
  std::string path_;
  std::shared_ptr<Shared> shared_;
};

// Applies one "a.b.c=VALUE" override to a document; creates missing objects.
void apply_override(nlohmann::json& document, const std::string& assignment);

}  // namespace cosim
