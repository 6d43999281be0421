#include "lampyris/yaml/closest_key.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace lampyris {

namespace {
char lower(char c) { return char(std::tolower(static_cast<unsigned char>(c))); }
bool isPrefix(std::string_view shorter, std::string_view longer) {
  return shorter.size() >= 3 && shorter.size() < longer.size() &&
         std::equal(shorter.begin(), shorter.end(), longer.begin(),
                    [](char a, char b) { return lower(a) == lower(b); });
}
}  // namespace

// Optimal string alignment (restricted Damerau–Levenshtein), three rows.
int editDistance(std::string_view a, std::string_view b) {
  const size_t n = b.size();
  std::vector<int> before(n + 1), previous(n + 1), current(n + 1);
  for (size_t j = 0; j <= n; ++j) previous[j] = int(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = int(i);
    for (size_t j = 1; j <= n; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        current[j] = std::min(current[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[n];
}

std::optional<std::string_view> closestKey(std::string_view word, const std::vector<std::string_view>& keys) {
  std::optional<std::string_view> best;
  int bestDistance = 0;
  for (std::string_view key : keys) {
    const int d = editDistance(word, key);
    const int allowed = std::max<int>(1, int(std::max(word.size(), key.size())) / 3);
    const bool near = d <= allowed || isPrefix(word, key) || isPrefix(key, word);
    if (near && (!best || d < bestDistance)) {
      best = key;
      bestDistance = d;
    }
  }
  return best;
}

}  // namespace lampyris
