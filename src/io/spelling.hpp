#pragma once
// Internal: "did you mean" for keys that are misspelt.

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace airplane::io {

/// Levenshtein distance.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// The first of `known` (in its order) nearest to `key` when fewer than 4 edits away, else "".
template <class Keys>
std::string nearest_key(std::string_view key, const Keys& known) {
  std::string best;
  std::size_t best_d = 4;
  for (const auto& k : known) {
    const std::size_t dist = edit_distance(key, k);
    if (dist < best_d) {
      best_d = dist;
      best = std::string(k);
    }
  }
  return best;
}

}  // namespace airplane::io
