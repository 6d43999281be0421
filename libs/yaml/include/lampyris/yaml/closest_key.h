#pragma once
// "Did you mean": the valid key closest to a misspelt one.
#include <optional>
#include <string_view>
#include <vector>

namespace lampyris {

// Edit distance (insertions, deletions, substitutions and swaps of neighbours), ignoring case.
int editDistance(std::string_view a, std::string_view b);

// The key of `keys` nearest to `word` when it is near enough to be a likely misspelling (within
// a third of the longer word's length, or one a prefix of the other); ties go to the first listed.
std::optional<std::string_view> closestKey(std::string_view word, const std::vector<std::string_view>& keys);

}  // namespace lampyris
