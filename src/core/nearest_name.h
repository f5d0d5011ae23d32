#pragma once

#include <algorithm>
#include <numeric>
#include <string>
#include <string_view>
#include <vector>

namespace shutter {

// The edit distance between two names: insertions, deletions and substitutions.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// "; did you mean spokes?" for the valid name nearest a typo, or "" when none is near: at most
// a third of the name's letters wrong, so that a suggestion is a likely typo, not a guess.
template <class Names>
std::string did_you_mean(std::string_view typo, const Names& names) {
  std::string best;
  std::size_t best_distance = typo.size() / 3 + 1;
  for (const auto& name : names) {
    const std::size_t d = edit_distance(typo, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best.empty() ? "" : "; did you mean " + best + "?";
}

}  // namespace shutter
