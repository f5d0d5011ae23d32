#include "scene/toml_reader.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/nearest_name.h"

namespace shutter {

namespace {

// The shortest text that reads back as v, so a value just past a limit never prints as the
// limit itself (179.0001, not 179).
std::string format_number(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

std::string range_text(double min, double max) {
  return "between " + format_number(min) + " and " + format_number(max);
}

}  // namespace

TomlReader::TomlReader(const toml::table& table, std::string source, std::string path)
    : table_(table), source_(std::move(source)), path_(std::move(path)) {}

std::string TomlReader::key_path(const std::string& key) const {
  if (path_.empty()) return key;
  return key.empty() ? path_ : path_ + "." + key;
}

void TomlReader::fail_at(const toml::source_region& where, const std::string& key,
                         const std::string& message) const {
  std::ostringstream s;
  s << source_ << ":" << where.begin.line << ":" << where.begin.column << ": ";
  // The whole file's errors (no key, top level) name the file and position alone.
  if (const std::string path = key_path(key); !path.empty()) s << path << ": ";
  s << message;
  throw InputError(s.str());
}

void TomlReader::fail(const std::string& key, const std::string& message) const {
  const toml::node* n = table_.get(key);
  fail_at(n ? n->source() : table_.source(), key, message);
}

bool TomlReader::has(const std::string& key) const {
  return table_.contains(key);
}

const toml::node* TomlReader::node(const std::string& key) {
  asked_.insert(key);
  return table_.get(key);
}

double TomlReader::element(const toml::node& n, const std::string& key, double min,
                           double max) const {
  double v;
  if (auto i = n.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (auto f = n.as_floating_point()) {
    v = f->get();
  } else {
    fail_at(n.source(), key, "expected a number");
  }
  if (!std::isfinite(v))
    fail_at(n.source(), key, "must be a finite number, not " + format_number(v));
  if (v < min || v > max) {
    fail_at(n.source(), key, "must be " + range_text(min, max) + " (got " + format_number(v) + ")");
  }
  return v;
}

double TomlReader::number(const std::string& key, double fallback, double min, double max) {
  const toml::node* n = node(key);
  return n ? element(*n, key, min, max) : fallback;
}

std::int64_t TomlReader::integer(const std::string& key, std::int64_t fallback, std::int64_t min,
                                 std::int64_t max) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  auto i = n->as_integer();
  if (!i) fail_at(n->source(), key, "expected an integer");
  std::int64_t v = i->get();
  if (v < min || v > max) {
    fail_at(n->source(), key,
            "must be " + range_text(static_cast<double>(min), static_cast<double>(max)) + " (got " +
                std::to_string(v) + ")");
  }
  return v;
}

std::string TomlReader::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  auto s = n->as_string();
  if (!s) fail_at(n->source(), key, "expected a string");
  std::string list;
  for (const std::string& c : choices) {
    if (s->get() == c) return s->get();
    list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
  }
  fail_at(
      n->source(), key,
      "must be one of " + list + " (got \"" + s->get() + "\")" + did_you_mean(s->get(), choices));
}

std::array<double, 3> TomlReader::triple(const std::string& key, const char* what, double min,
                                         double max) {
  const toml::node* n = node(key);
  auto a = n->as_array();
  if (!a || a->size() != 3) fail_at(n->source(), key, std::string("expected ") + what);
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) v[i] = element(*a->get(i), key, min, max);
  return v;
}

Color TomlReader::color(const std::string& key, Color fallback) {
  if (!has(key)) {
    asked_.insert(key);
    return fallback;
  }
  auto v = triple(key, "a colour [r, g, b] of linear values in [0, 1]", 0.0, 1.0);
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

Vec3 TomlReader::vec3(const std::string& key, Vec3 fallback, double limit) {
  if (!has(key)) {
    asked_.insert(key);
    return fallback;
  }
  auto v = triple(key, "a vector [x, y, z]", -limit, limit);
  return {v[0], v[1], v[2]};
}

std::array<double, 2> TomlReader::two_numbers(const toml::node& n, const std::string& key,
                                              double min, double max) const {
  auto a = n.as_array();
  if (!a || a->size() != 2) fail_at(n.source(), key, "expected two numbers [a, b]");
  return {element(*a->get(0), key, min, max), element(*a->get(1), key, min, max)};
}

std::array<double, 2> TomlReader::pair(const std::string& key, std::array<double, 2> fallback,
                                       double min, double max) {
  const toml::node* n = node(key);
  return n ? two_numbers(*n, key, min, max) : fallback;
}

std::vector<std::array<double, 2>> TomlReader::pairs(const std::string& key,
                                                     std::size_t max_count) {
  std::vector<std::array<double, 2>> out;
  const toml::node* n = node(key);
  if (!n) return out;
  auto a = n->as_array();
  if (!a) fail_at(n->source(), key, "expected an array of pairs [[a, b], ...]");
  if (a->size() > max_count) {
    fail_at(n->source(), key, "at most " + std::to_string(max_count) + " pairs");
  }
  const double any = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < a->size(); ++i) {
    out.push_back(two_numbers(*a->get(i), key + "[" + std::to_string(i) + "]", -any, any));
  }
  return out;
}

void TomlReader::fail_element(const std::string& key, std::size_t index,
                              const std::string& message) const {
  const toml::node* n = table_.get(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  const std::string at = key + "[" + std::to_string(index) + "]";
  if (a && index < a->size()) fail_at(a->get(index)->source(), at, message);
  fail(key, message);
}

std::optional<TomlReader> TomlReader::table(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  auto t = n->as_table();
  if (!t) fail_at(n->source(), key, "expected a table [" + key_path(key) + "]");
  return TomlReader(*t, source_, key_path(key));
}

std::vector<TomlReader> TomlReader::tables(const std::string& key) {
  std::vector<TomlReader> out;
  const toml::node* n = node(key);
  if (!n) return out;
  auto a = n->as_array();
  if (!a || !a->is_array_of_tables()) {
    fail_at(n->source(), key, "expected an array of tables [[" + key_path(key) + "]]");
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    out.emplace_back(*a->get(i)->as_table(), source_,
                     key_path(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

void TomlReader::finish() const {
  for (const auto& [k, v] : table_) {
    std::string key(k.str());
    if (!asked_.count(key)) fail_at(k.source(), key, "unknown key" + did_you_mean(key, asked_));
  }
}

}  // namespace shutter
