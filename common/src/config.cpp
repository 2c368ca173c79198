#include "cosim/common/config.hpp"

#include "cosim/common/key_spellings.hpp"
#include "cosim/common/log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace cosim {
namespace {

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string type_name(const nlohmann::json& j) {
  if (j.is_number_integer()) return "integer";
  if (j.is_number()) return "number";
  return j.type_name();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// An iterator over the case file's text that counts what the JSON parser has
// read, so that a SAX event can be given the line it is on.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  CountingIterator(const char* p, std::size_t* consumed) : p_(p), consumed_(consumed) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    ++*consumed_;
    return *this;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  std::size_t* consumed_;
};

// Builds the document from the parser's SAX events (nlohmann's DOM builder)
// while following the JSON path of the value being read, so that an error
// names the key, the file and the line; and refuses a key given twice in one
// object, which the DOM parser would resolve silently by keeping the last.
class CaseFileReader {
 public:
  using json = nlohmann::json;
  CaseFileReader(json& root, const std::string& file, const std::string& text, const std::size_t& consumed)
      : dom_(root), file_(file), text_(text), consumed_(consumed) {}

  bool null() { return value(), dom_.null(); }
  bool boolean(bool v) { return value(), dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return value(), dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return value(), dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) { return value(), dom_.number_float(v, s); }
  bool string(json::string_t& v) { return value(), dom_.string(v); }
  bool binary(json::binary_t& v) { return value(), dom_.binary(v); }
  bool start_object(std::size_t n) {
    value();
    frames_.push_back(Frame{false, {}, -1, {}});
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    const std::size_t line = line_at(consumed_);
    auto [it, fresh] = f.lines.emplace(k, line);
    if (!fresh)
      throw ConfigError(path(), "given twice in " + file_ + ", at lines " + std::to_string(it->second) + " and " +
                                    std::to_string(line) + " (the keys of an object must be unique)");
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    value();
    frames_.push_back(Frame{true, {}, -1, {}});
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return dom_.end_array();
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string&, const Exception& e) {
    std::string what = e.what();
    if (what.rfind("[json.exception.", 0) == 0 && what.find("] ") != std::string::npos)
      what = what.substr(what.find("] ") + 2);
    if (e.id == 406) what += " (not a finite binary64 number)";
    throw ConfigError(path(), file_ + " line " + std::to_string(line_at(position)) + ": " + what);
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    long index;
    std::map<std::string, std::size_t> lines;  // object: each key's line
  };
  void value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) p = join(p, f.array ? std::to_string(std::max(f.index, 0L)) : f.key);
    return p;
  }
  std::size_t line_at(std::size_t position) const {
    position = std::min(position, text_.size());
    return 1 + static_cast<std::size_t>(std::count(text_.begin(), text_.begin() + static_cast<long>(position), '\n'));
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const std::string& file_;
  const std::string& text_;
  const std::size_t& consumed_;
  std::vector<Frame> frames_;
};

}  // namespace

ConfigError::ConfigError(const std::string& path, const std::string& what)
    : std::runtime_error(path.empty() ? what : path + ": " + what), path_(path) {}

Config::Config(std::shared_ptr<const nlohmann::json> root, const nlohmann::json* node, std::string path,
               std::shared_ptr<Shared> shared)
    : root_(std::move(root)), node_(node), path_(std::move(path)), shared_(std::move(shared)) {}

Config Config::from_json(nlohmann::json document, const std::string& origin) {
  if (!document.is_object()) throw ConfigError("", origin + ": the case file must be a JSON object");
  auto root = std::make_shared<const nlohmann::json>(std::move(document));
  auto shared = std::make_shared<Shared>();
  shared->origin = origin;
  return Config(root, root.get(), "", shared);
}

Config Config::load(const std::string& file, const std::vector<std::string>& overrides) {
  std::ifstream in(file);
  if (!in) throw ConfigError("", "cannot open case file '" + file + "'");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json document;
  std::size_t consumed = 0;
  CaseFileReader reader(document, file, text, consumed);
  nlohmann::json::sax_parse(CountingIterator(text.data(), &consumed),
                            CountingIterator(text.data() + text.size(), &consumed), &reader,
                            nlohmann::json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/true);
  for (const auto& o : overrides) apply_override(document, o);
  return from_json(std::move(document), file);
}

void apply_override(nlohmann::json& document, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("", "--set expects PATH=VALUE, got '" + assignment + "'");
  std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error&) {
    value = text;  // a bare word is a string
  } catch (const nlohmann::json::out_of_range&) {
    throw ConfigError(path, "--set: '" + text + "' is not a finite binary64 number");
  }
  nlohmann::json* node = &document;
  std::string walked;
  std::stringstream parts(path);
  std::string part;
  std::vector<std::string> keys;
  while (std::getline(parts, part, '.')) keys.push_back(part);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string& key = keys[k];
    if (key.empty()) throw ConfigError(path, "--set: empty element in path");
    walked = join(walked, key);
    bool last = k + 1 == keys.size();
    if (node->is_array()) {
      std::size_t index = 0;
      try {
        index = std::stoul(key);
      } catch (...) {
        throw ConfigError(walked, "--set: '" + key + "' is not an index into an array");
      }
      if (index >= node->size()) throw ConfigError(walked, "--set: index out of range");
      node = &(*node)[index];
    } else {
      if (node->is_null()) *node = nlohmann::json::object();
      if (!node->is_object()) throw ConfigError(walked, "--set: parent is not an object");
      node = &(*node)[key];
    }
    if (last) *node = value;
  }
}

const nlohmann::json* Config::lookup(const std::string& key) const {
  const std::string written = spelled(key);
  shared_->asked.insert(join(path_, key));
  shared_->asked.insert(join(path_, written));
  auto it = node_->find(written);
  return it == node_->end() ? nullptr : &*it;
}

// The key as the case file writes it: `key`, or its deprecated spelling when
// only that is given (key_spellings.hpp). Both at once are refused, since they
// could disagree.
std::string Config::spelled(const std::string& key) const {
  if (!node_->is_object() || node_->contains(key)) {
    const std::string old = deprecated_spelling(key);
    if (!old.empty() && node_->is_object() && node_->contains(old))
      throw ConfigError(join(path_, old), "given together with its current spelling " + join(path_, key) +
                                              "; remove the deprecated " + old);
    return key;
  }
  std::string old = deprecated_spelling(key);
  if (old.empty() || !node_->contains(old)) return key;
  const std::string path = join(path_, old);
  if (shared_->warned.insert(path).second)
    log::warn(path + " is deprecated: write " + join(path_, key) +
              " (units are spelled with _per_, docs/case-file.md)");
  return old;
}

std::string Config::path_of(const std::string& key) const { return join(path_, spelled(key)); }

ConfigError Config::error(const std::string& key, const std::string& what) const {
  return ConfigError(path_of(key), what);
}

bool Config::has(const std::string& key) const { return node_->contains(spelled(key)); }

Config Config::section(const std::string& key) const {
  const nlohmann::json* j = lookup(key);
  if (!j) throw error(key, "missing required section");
  if (!j->is_object()) throw error(key, "expected an object, got " + type_name(*j));
  return Config(root_, j, path_of(key), shared_);
}

Config Config::optional_section(const std::string& key) const {
  static const nlohmann::json empty = nlohmann::json::object();
  const nlohmann::json* j = lookup(key);
  if (!j) return Config(root_, &empty, path_of(key), shared_);
  if (!j->is_object()) throw error(key, "expected an object, got " + type_name(*j));
  return Config(root_, j, path_of(key), shared_);
}

void Config::check_bounds(const std::string& key, double v, const Bounds& b) const {
  if (!std::isfinite(v)) throw error(key, "must be a finite number");
  bool low = b.min && (b.min_exclusive ? v <= *b.min : v < *b.min);
  bool high = b.max && (b.max_exclusive ? v >= *b.max : v > *b.max);
  if (low || high) {
    std::string range = std::string(b.min ? (b.min_exclusive ? "(" : "[") + format_number(*b.min) : "(-inf") + ", " +
                        (b.max ? format_number(*b.max) + (b.max_exclusive ? ")" : "]") : "inf)");
    throw error(key, "value " + format_number(v) + " is out of range " + range);
  }
}

double Config::real(const std::string& key, Bounds b) const {
  const nlohmann::json* j = lookup(key);
  if (!j) throw error(key, "missing required key (a number)");
  if (!j->is_number()) throw error(key, "expected a number, got " + type_name(*j));
  double v = j->get<double>();
  check_bounds(key, v, b);
  return v;
}

double Config::real_or(const std::string& key, double fallback, Bounds b) const {
  return has(key) ? real(key, b) : (lookup(key), fallback);
}

long Config::integer(const std::string& key, long lo, long hi) const {
  const nlohmann::json* j = lookup(key);
  if (!j) throw error(key, "missing required key (an integer)");
  bool integral = j->is_number_integer() || (j->is_number_float() && std::floor(j->get<double>()) == j->get<double>());
  if (!integral) throw error(key, "expected an integer, got " + type_name(*j) + " " + j->dump());
  long v = j->get<long>();
  if (v < lo || v > hi)
    throw error(key, "value " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
  return v;
}

long Config::integer_or(const std::string& key, long fallback, long lo, long hi) const {
  return has(key) ? integer(key, lo, hi) : (lookup(key), fallback);
}

bool Config::boolean(const std::string& key) const {
  const nlohmann::json* j = lookup(key);
  if (!j) throw error(key, "missing required key (true or false)");
  if (!j->is_boolean()) throw error(key, "expected true or false, got " + type_name(*j));
  return j->get<bool>();
}

bool Config::boolean_or(const std::string& key, bool fallback) const {
  return has(key) ? boolean(key) : (lookup(key), fallback);
}

std::string Config::string(const std::string& key, const std::vector<std::string>& choices) const {
  const nlohmann::json* j = lookup(key);
  if (!j) throw error(key, "missing required key (a string)");
  if (!j->is_string()) throw error(key, "expected a string, got " + type_name(*j));
  std::string v = j->get<std::string>();
  if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "'" : ", '") + c + "'";
    throw error(key, "'" + v + "' is not one of " + list);
  }
  return v;
}

std::string Config::string_or(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& choices) const {
  return has(key) ? string(key, choices) : (lookup(key), fallback);
}

std::string Config::file_path(const std::string& key) const {
  std::string name = string(key);
  if (name.empty()) throw error(key, "empty file name");
  if (name[0] == '/') return name;
  const char* base = std::getenv("COSIM_CASE_DIR");
  std::string dir = base && *base ? base : shared_->origin.substr(0, shared_->origin.find_last_of('/') + 1);
  if (!dir.empty() && dir.back() != '/') dir += '/';
  return dir + name;
}

std::vector<double> Config::reals(const std::string& key, Bounds b, std::size_t min_size) const {
  const nlohmann::json* j = lookup(key);
  if (!j) throw error(key, "missing required key (an array of numbers)");
  if (!j->is_array()) throw error(key, "expected an array of numbers, got " + type_name(*j));
  if (j->size() < min_size) throw error(key, "needs at least " + std::to_string(min_size) + " values");
  std::vector<double> out;
  for (std::size_t i = 0; i < j->size(); ++i) {
    std::string item = key + "." + std::to_string(i);
    if (!(*j)[i].is_number()) throw error(item, "expected a number, got " + type_name((*j)[i]));
    out.push_back((*j)[i].get<double>());
    check_bounds(item, out.back(), b);
  }
  return out;
}

std::vector<std::vector<double>> Config::real_table(const std::string& key, Bounds b) const {
  const nlohmann::json* j = lookup(key);
  if (!j) throw error(key, "missing required key (an array of arrays of numbers)");
  if (!j->is_array()) throw error(key, "expected an array of arrays, got " + type_name(*j));
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < j->size(); ++i) {
    const auto& row = (*j)[i];
    std::string rkey = key + "." + std::to_string(i);
    if (!row.is_array()) throw error(rkey, "expected an array of numbers, got " + type_name(row));
    if (!out.empty() && row.size() != out.front().size())
      throw error(rkey,
                  "has " + std::to_string(row.size()) + " values, row 0 has " + std::to_string(out.front().size()));
    out.emplace_back();
    for (std::size_t k = 0; k < row.size(); ++k) {
      std::string item = rkey + "." + std::to_string(k);
      if (!row[k].is_number()) throw error(item, "expected a number, got " + type_name(row[k]));
      out.back().push_back(row[k].get<double>());
      check_bounds(item, out.back().back(), b);
    }
  }
  return out;
}

void Config::accept_subtree(const std::string& key) const {
  shared_->asked.insert(path_of(key));
  shared_->accepted.insert(path_of(key));
}

void Config::check_unknown() const {
  // Walks objects only: array elements are read as a whole by reals()/real_table().
  std::vector<std::pair<const nlohmann::json*, std::string>> todo{{node_, path_}};
  while (!todo.empty()) {
    auto [node, path] = todo.back();
    todo.pop_back();
    if (shared_->accepted.count(path)) continue;
    for (auto it = node->begin(); it != node->end(); ++it) {
      std::string full = join(path, it.key());
      if (!shared_->asked.count(full)) {
        std::string best;
        std::size_t best_d = 4;
        std::string prefix = path.empty() ? "" : path + ".";
        for (const auto& known : shared_->asked) {
          if (known.rfind(prefix, 0) != 0 || known.find('.', prefix.size()) != std::string::npos) continue;
          std::size_t d = edit_distance(known.substr(prefix.size()), it.key());
          if (d < best_d) best_d = d, best = known;
        }
        throw ConfigError(full, "unknown key" + (best.empty() ? std::string() : " (did you mean '" + best + "'?)"));
      }
      if (it->is_object()) todo.emplace_back(&*it, full);
    }
  }
}

}  // namespace cosim
