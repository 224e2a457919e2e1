#include "scene/nearest_name.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace granbox::scene_detail {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

namespace {
std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}
}  // namespace

// Ranked by the case-blind distance, ties broken by the exact one ("type_iv" -> "type_IV").
std::string nearest_name(std::string_view name, const std::vector<std::string_view>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  std::string best;
  std::pair<std::size_t, std::size_t> best_rank{limit + 1, 0};
  for (std::string_view c : candidates) {
    const std::pair rank{edit_distance(lower(name), lower(c)), edit_distance(name, c)};
    if (rank < best_rank) {
      best_rank = rank;
      best = std::string(c);
    }
  }
  return best;
}

}  // namespace granbox::scene_detail
