#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lampyris/core/guided_search.h"
#include "lampyris/core/rng.h"

namespace lampyris {

// The guided lookup must be std::upper_bound − 1 exactly, for every query: on tables that are
// uneven, have repeated values (zero-weight CDF cells) and long flat runs, at the nodes
// themselves, just beside them, and outside the table.
TEST(GuidedSearch, EqualsUpperBoundMinusOneEverywhere) {
  Rng rng(17, 0, 0);
  for (int table = 0; table < 200; ++table) {
    const int n = 2 + int(rng.next32() % 300);
    std::vector<double> xs{rng.uniform() * 10 - 5};
    for (int i = 1; i < n; ++i) {
      const double r = rng.uniform();
      // a third repeats the last value, some jump far (a narrow line in a wide range)
      xs.push_back(xs.back() + (r < 0.33 ? 0.0 : (r < 0.36 ? 1000 * rng.uniform() : rng.uniform())));
    }
    const GuidedSearch search(xs);
    auto expected = [&](double x) { return std::upper_bound(xs.begin(), xs.end(), x) - xs.begin() - 1; };
    std::vector<double> queries{xs.front() - 1, xs.back() + 1, std::nextafter(xs.front(), -INFINITY)};
    for (double x : xs) {
      queries.push_back(x);
      queries.push_back(std::nextafter(x, INFINITY));
      queries.push_back(std::nextafter(x, -INFINITY));
    }
    for (int q = 0; q < 200; ++q)
      queries.push_back(xs.front() + (xs.back() - xs.front()) * (1.2 * rng.uniform() - 0.1));
    for (double x : queries) ASSERT_EQ(search.lastNotAbove(xs, x), expected(x)) << "table " << table << ", x = " << x;
    EXPECT_EQ(search.lastNotAbove(xs, NAN), -1);
  }
}

}  // namespace lampyris
