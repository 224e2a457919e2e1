#pragma once
// Typo suggestions: the valid name closest to a misspelt one (Levenshtein distance).
#include <string>
#include <string_view>
#include <vector>

namespace granbox::scene_detail {

// Number of single-character insertions, deletions and substitutions from a to b.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `name`, or "" when none is close enough to be a likely typo
// (case-blind distance at most max(2, length / 3)).
std::string nearest_name(std::string_view name, const std::vector<std::string_view>& candidates);

}  // namespace granbox::scene_detail
