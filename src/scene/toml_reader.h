#pragma once

#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/vec3.h"

namespace shutter {

// A view of one TOML table that reads typed, range-checked values and remembers which keys it
// was asked for, so that finish() can reject the keys nobody asked for (typos, mostly). Every
// error names file:line:column and the dotted key path.
class TomlReader {
 public:
  TomlReader(const toml::table& table, std::string source, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback, double min, double max);
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t min,
                       std::int64_t max);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);
  Color color(const std::string& key, Color fallback);
  Vec3 vec3(const std::string& key, Vec3 fallback, double limit);
  std::array<double, 2> pair(const std::string& key, std::array<double, 2> fallback, double min,
                             double max);

  // An array of [a, b] pairs of finite numbers, at most max_count; empty when the key is absent.
  std::vector<std::array<double, 2>> pairs(const std::string& key, std::size_t max_count);

  std::optional<TomlReader> table(const std::string& key);
  // The tables of an array of tables ([[key]] in TOML); empty when the key is absent.
  std::vector<TomlReader> tables(const std::string& key);

  // Throws for the first key of the table that no accessor asked for.
  void finish() const;
  // The keys asked for so far: after a reader has read a table, every key the table may have.
  const std::set<std::string>& asked() const { return asked_; }

  // An error located at `key` (or at the table itself when the key is absent).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // An error located at element `index` of the array at `key`, and named key[index].
  [[noreturn]] void fail_element(const std::string& key, std::size_t index,
                                 const std::string& message) const;

 private:
  const toml::node* node(const std::string& key);
  [[noreturn]] void fail_at(const toml::source_region& where, const std::string& key,
                            const std::string& message) const;
  std::string key_path(const std::string& key) const;
  std::array<double, 3> triple(const std::string& key, const char* what, double min, double max);
  double element(const toml::node& n, const std::string& key, double min, double max) const;
  std::array<double, 2> two_numbers(const toml::node& n, const std::string& key, double min,
                                    double max) const;

  const toml::table& table_;
  std::string source_;
  std::string path_;
  std::set<std::string> asked_;
};

}  // namespace shutter
