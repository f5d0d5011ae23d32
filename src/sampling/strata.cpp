#include "sampling/strata.h"

#include <algorithm>
#include <tuple>

namespace shutter {

namespace {

Strata search_strata(std::size_t n, int dims) {
  Strata best{n, 1, 1};
  // Lexicographic score: smaller spread first, then prefer square space, then more space.
  auto score = [](const Strata& s) {
    std::size_t lo = std::min({s.nx, s.ny, s.nt});
    std::size_t hi = std::max({s.nx, s.ny, s.nt});
    double spread = static_cast<double>(hi) / static_cast<double>(lo);
    return std::make_tuple(spread, s.nx == s.ny ? 0 : 1, -static_cast<double>(s.nx * s.ny));
  };
  auto score2 = [](const Strata& s) {
    double spread = static_cast<double>(std::max(s.nx, s.ny)) / std::min(s.nx, s.ny);
    return std::make_tuple(spread, s.nx >= s.ny ? 0 : 1);
  };
  for (std::size_t a = 1; a <= n; ++a) {
    if (n % a != 0) continue;
    if (dims == 2) {
      Strata s{a, n / a, 1};
      if (score2(s) < score2(best)) best = s;
      continue;
    }
    for (std::size_t b = 1; b <= n / a; ++b) {
      if ((n / a) % b != 0) continue;
      Strata s{a, b, n / a / b};
      if (score(s) < score(best)) best = s;
    }
  }
  return best;
}

}  // namespace

Strata balanced_strata(std::size_t n, int dims) {
  if (n <= 1) return {};
  // Patterns ask for the same count pixel after pixel: remember the last answer per thread.
  thread_local std::size_t last_n = 0;
  thread_local int last_dims = 0;
  thread_local Strata last;
  if (n != last_n || dims != last_dims) {
    last = search_strata(n, dims);
    last_n = n;
    last_dims = dims;
  }
  return last;
}

}  // namespace shutter
