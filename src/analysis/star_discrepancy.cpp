#include "analysis/star_discrepancy.h"

#include <algorithm>
#include <vector>

namespace shutter {

double star_discrepancy_2d(std::span<const SamplePoint> points) {
  const std::size_t n = points.size();
  if (n == 0) return 1.0;
  std::vector<SamplePoint> by_x(points.begin(), points.end());
  std::sort(by_x.begin(), by_x.end(), [](const auto& p, const auto& q) { return p.x < q.x; });
  // The supremum is reached with box corners at point coordinates (or 1): counting the points
  // on the box's far edges gives the excess, leaving them out the deficit.
  std::vector<double> bs;
  for (const auto& p : points) bs.push_back(p.y);
  bs.push_back(1.0);
  std::sort(bs.begin(), bs.end());
  bs.erase(std::unique(bs.begin(), bs.end()), bs.end());

  double worst = 0;
  std::vector<double> open_y, closed_y;  // sorted y of points with x < a, and x <= a
  std::size_t next = 0;
  while (true) {
    const double a = next < n ? by_x[next].x : 1.0;
    closed_y = open_y;
    std::size_t end = next;
    while (end < n && by_x[end].x == a) {
      closed_y.insert(std::upper_bound(closed_y.begin(), closed_y.end(), by_x[end].y),
                      by_x[end].y);
      ++end;
    }
    std::size_t open_count = 0, closed_count = 0;
    for (double b : bs) {
      while (open_count < open_y.size() && open_y[open_count] < b) ++open_count;
      while (closed_count < closed_y.size() && closed_y[closed_count] <= b) ++closed_count;
      const double area = a * b;
      worst = std::max({worst, static_cast<double>(closed_count) / n - area,
                        area - static_cast<double>(open_count) / n});
    }
    if (next >= n) break;
    open_y = std::move(closed_y);
    next = end;
  }
  return worst;
}

}  // namespace shutter
