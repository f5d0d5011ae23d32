#pragma once

#include <algorithm>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/name_list.h"
#include "core/nearest_name.h"

namespace shutter {

// The one list of an option family's choices (patterns, filters, shutter shapes, criteria,
// integrators, refiners): each Entry has a `name` and a one-line `help`, and whatever else the
// family needs (a factory, a value). The CLI's choices, its help text and every error about
// an unknown name come from here, so a new choice is one entry and nothing else.
template <class Entry>
class NamedTable {
 public:
  // `option` names the family in messages: "--filter".
  NamedTable(std::string option, std::initializer_list<Entry> entries)
      : option_(std::move(option)), entries_(entries) {}

  // The entry called `name`; InputError naming the valid choices when there is none.
  const Entry& at(std::string_view name) const {
    const auto it = std::ranges::find(entries_, name, &Entry::name);
    if (it == entries_.end()) {
      const std::string suggestion = did_you_mean(name, names());
      throw InputError(option_ + " " + std::string(name) + ": unknown" +
                       (suggestion.empty() ? "." : suggestion) + " The choices: " +
                       join(names()));
    }
    return *it;
  }

  bool contains(std::string_view name) const {
    return std::ranges::find(entries_, name, &Entry::name) != entries_.end();
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }

  // "a: what a does; b: what b does", for an option's help text.
  std::string help() const {
    std::string out;
    for (const Entry& e : entries_) out += (out.empty() ? "" : "; ") + e.name + ": " + e.help;
    return out;
  }

  auto begin() const { return entries_.begin(); }
  auto end() const { return entries_.end(); }

 private:
  std::string option_;
  std::vector<Entry> entries_;
};

}  // namespace shutter
