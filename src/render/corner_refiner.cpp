#include "render/corner_refiner.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/hash.h"
#include "render/corner_quadrature.h"
#include "render/frame_scene.h"
#include "render/lattice_cache.h"
#include "render/packet_tracer.h"

namespace shutter {

namespace {

constexpr int tile_size = 16;

double unit_interval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// A square of the refinement, in lattice units from its tile's corner.
struct Square {
  int x, y, size, level;

  Square child(int i) const {
    const int half = size / 2;
    return {x + (i & 1) * half, y + (i >> 1) * half, half, level + 1};
  }
};

// Where a lattice point lies on the film and when in the shutter it looks. The lattice has
// P = 2^(max_level+1) units per pixel; (X, Y) are absolute lattice coordinates.
class LatticeSampling {
 public:
  LatticeSampling(const AdaptiveSettings& a, std::uint64_t seed, std::int64_t frame)
      : units_per_pixel_(2 << a.max_level),
        max_level_(a.max_level),
        initial_level_(a.min_level),
        jitter_(a.jitter_initial),
        key_(hash_combine(mix64(seed ^ 0x5bd1e9955bd1e995ULL), static_cast<std::uint64_t>(frame))),
        shift_(unit_interval(mix64(key_))) {}

  int units_per_pixel() const { return units_per_pixel_; }

  FilmSample at(long X, long Y) const {
    // The level at which the point is first sampled, as a square corner or a centre, and its
    // coordinates (i, j) in that level's square size.
    int level = 0, kind = 0;
    long size = units_per_pixel_;
    for (; level <= max_level_; ++level, size /= 2) {
      if (X % size == 0 && Y % size == 0) break;
      if (X % size == size / 2 && Y % size == size / 2) {
        kind = 1;
        break;
      }
    }
    const double u = stratified_time(static_cast<std::uint64_t>(X / size),
                                     static_cast<std::uint64_t>(Y / size),
                                     hash_combine(key_, static_cast<std::uint64_t>(2 * level + kind)));
    double x = static_cast<double>(X), y = static_cast<double>(Y);
    if (jitter_ && level <= initial_level_) {
      // Within a quarter of the initial squares' size, so the jittered lattice keeps its order.
      const double reach = 0.5 * (units_per_pixel_ >> initial_level_);
      const std::uint64_t h = mix64(hash_combine(key_, (static_cast<std::uint64_t>(X) << 32) ^
                                                           static_cast<std::uint64_t>(Y)));
      x += (unit_interval(h) - 0.5) * reach;
      y += (unit_interval(mix64(h)) - 0.5) * reach;
    }
    return {.x = x / units_per_pixel_, .y = y / units_per_pixel_, .u = u};
  }

  // Times for the points born at one level: the Owen-scrambled base-4 radical inverse of the
  // Morton index of (i, j). Every aligned 2^k x 2^k block of such points covers 4^k equal
  // strata of the shutter, so neighbours on the film look at well-separated times, and the
  // scrambling (random nested permutations, keyed) keeps the lattice from lining up with a
  // moving edge as a fixed rank-1 lattice does.
  static double stratified_time(std::uint64_t i, std::uint64_t j, std::uint64_t key) {
    constexpr int digits = 10;
    static constexpr std::uint8_t permutations[24][4] = {
        {0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 1, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {0, 3, 2, 1},
        {1, 0, 2, 3}, {1, 0, 3, 2}, {1, 2, 0, 3}, {1, 2, 3, 0}, {1, 3, 0, 2}, {1, 3, 2, 0},
        {2, 0, 1, 3}, {2, 0, 3, 1}, {2, 1, 0, 3}, {2, 1, 3, 0}, {2, 3, 0, 1}, {2, 3, 1, 0},
        {3, 0, 1, 2}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 1, 2, 0}, {3, 2, 0, 1}, {3, 2, 1, 0}};
    std::uint64_t prefix = key, strata = 0;
    for (int k = 0; k < digits; ++k) {
      const unsigned digit = static_cast<unsigned>(((i >> k) & 1) | (((j >> k) & 1) << 1));
      const std::uint64_t h = mix64(prefix);
      const unsigned scrambled = permutations[h % 24][digit];
      strata = strata * 4 + scrambled;
      prefix = hash_combine(prefix, scrambled);
    }
    const double within = unit_interval(mix64(prefix));
    return (static_cast<double>(strata) + within) / static_cast<double>(1u << (2 * digits));
  }

 private:
  int units_per_pixel_, max_level_, initial_level_;
  bool jitter_;
  std::uint64_t key_;
  double shift_;
};

}  // namespace

CornerRefiner::CornerRefiner(const SceneGeometry& geometry, const RenderSettings& settings,
                             const AdaptiveSettings& adaptive)
    : geometry_(geometry),
      settings_(settings),
      adaptive_(adaptive),
      camera_(geometry.scene().camera, settings.width, settings.height) {
  if (adaptive.max_level < 0 || adaptive.max_level > max_refinement_level) {
    throw InputError("--max-level must be from 0 to " + std::to_string(max_refinement_level));
  }
  if (adaptive.min_level < 0 || adaptive.min_level > adaptive.max_level) {
    throw InputError("--min-level must be from 0 to --max-level");
  }
}

Image CornerRefiner::render(std::int64_t frame, FrameStats* stats) const {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const int width = settings_.width, height = settings_.height;
  const Shutter& shutter = settings_.shutter;
  const auto [open, close] = shutter.interval_of(frame, geometry_.scene().frame_duration());
  const FrameScene scene(geometry_, open, close);
  const PacketTracer tracer(scene, camera_, shutter, open, close);
  const auto built = Clock::now();

  const LatticeSampling lattice(adaptive_, settings_.seed, frame);
  const int units = lattice.units_per_pixel();
  const int min_level = adaptive_.min_level, max_level = adaptive_.max_level;
  const RefinementCriteria& criteria = adaptive_.criteria;
  Image image(width, height);
  Image map = adaptive_.record_map ? Image(width, height) : Image();
  const int tiles_x = (width + tile_size - 1) / tile_size;
  const int tiles_y = (height + tile_size - 1) / tile_size;
  std::atomic<std::uint64_t> traced{0}, possible{0};
  std::atomic<std::int64_t> tile_nanoseconds{0};
  tbb::enumerable_thread_specific<LatticeCache> caches;

  tbb::parallel_for(0, tiles_x * tiles_y, [&](int tile) {
    const auto tile_start = Clock::now();
    enable_flush_denormals();
    const int px0 = (tile % tiles_x) * tile_size, py0 = (tile / tiles_x) * tile_size;
    const int tw = std::min(tile_size, width - px0), th = std::min(tile_size, height - py0);
    const long origin_x = static_cast<long>(px0) * units, origin_y = static_cast<long>(py0) * units;
    LatticeCache& cache = caches.local();
    cache.reset(tile_size * units);

    std::vector<FilmSample> pending;
    std::vector<std::pair<int, int>> pending_at;
    std::vector<SampleValue> values;
    std::uint64_t tile_traced = 0;
    auto request = [&](int x, int y) {
      if (!cache.claim(x, y)) return;
      pending.push_back(lattice.at(origin_x + x, origin_y + y));
      pending_at.emplace_back(x, y);
    };
    auto request_square = [&](const Square& s) {
      request(s.x, s.y);
      request(s.x + s.size, s.y);
      request(s.x, s.y + s.size);
      request(s.x + s.size, s.y + s.size);
      request(s.x + s.size / 2, s.y + s.size / 2);
    };
    auto trace_pending = [&] {
      values.resize(pending.size());
      tracer.trace_all(pending, values);
      for (std::size_t i = 0; i < pending.size(); ++i) {
        cache.at(pending_at[i].first, pending_at[i].second) = values[i];
      }
      tile_traced += pending.size();
      pending.clear();
      pending_at.clear();
    };
    auto corners_and_centre = [&](const Square& s) {
      return std::array<SampleValue, 5>{cache.at(s.x, s.y), cache.at(s.x + s.size, s.y),
                                        cache.at(s.x, s.y + s.size),
                                        cache.at(s.x + s.size, s.y + s.size),
                                        cache.at(s.x + s.size / 2, s.y + s.size / 2)};
    };
    auto disagree = [&](const Square& s) {
      const auto five = corners_and_centre(s);
      return needs_refinement(criteria, five);
    };

    // Initial phase: every pixel's squares at min_level, corners and centres.
    std::vector<Square> active, next;
    const int initial_size = units >> min_level;
    for (int py = 0; py < th; ++py) {
      for (int px = 0; px < tw; ++px) {
        for (int sy = 0; sy < units; sy += initial_size) {
          for (int sx = 0; sx < units; sx += initial_size) {
            active.push_back({px * units + sx, py * units + sy, initial_size, min_level});
            request_square(active.back());
          }
        }
      }
    }
    trace_pending();
    // Refinement phase, a level at a time so that each level's samples go out as packets.
    for (int level = min_level; level < max_level; ++level) {
      next.clear();
      for (const Square& s : active) {
        if (!disagree(s)) continue;
        for (int i = 0; i < 4; ++i) {
          next.push_back(s.child(i));
          request_square(next.back());
        }
      }
      trace_pending();
      std::swap(active, next);
    }

    // Reconstruction: the same decisions again, from the same samples.
    auto value = [&](auto&& self, const Square& s, int& depth) -> Color {
      if (s.level < min_level || (s.level < max_level && disagree(s))) {
        double r = 0, g = 0, b = 0;
        for (int i = 0; i < 4; ++i) {
          const Color c = self(self, s.child(i), depth);
          r += c.r, g += c.g, b += c.b;
        }
        return {static_cast<float>(r / 4), static_cast<float>(g / 4), static_cast<float>(b / 4)};
      }
      depth = std::max(depth, s.level);
      const auto f = corners_and_centre(s);
      const Color &a = f[0].color, &b = f[1].color, &c = f[2].color, &d = f[3].color,
                  &e = f[4].color;
      return s.level == max_level && disagree(s) ? split_square_value(a, b, c, d, e)
                                                  : square_value(a, b, c, d, e);
    };
    for (int py = 0; py < th; ++py) {
      for (int px = 0; px < tw; ++px) {
        int depth = 0;
        image.at(px0 + px, py0 + py) = value(value, {px * units, py * units, units, 0}, depth);
        if (adaptive_.record_map) {
          const float shade = max_level > 0 ? static_cast<float>(depth) / max_level : 0.0f;
          map.at(px0 + px, py0 + py) = {shade, shade, shade};
        }
      }
    }

    const std::uint64_t side = std::uint64_t{1} << max_level;
    possible.fetch_add((tw * side + 1) * (th * side + 1) + tw * th * side * side,
                       std::memory_order_relaxed);
    traced.fetch_add(tile_traced, std::memory_order_relaxed);
    tile_nanoseconds.fetch_add(
        std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - tile_start).count(),
        std::memory_order_relaxed);
  });

  if (stats) {
    stats->samples = traced.load();
    stats->possible_samples = possible.load();
    stats->seconds = std::chrono::duration<double>(Clock::now() - start).count();
    stats->build_seconds = std::chrono::duration<double>(built - start).count();
    stats->tile_seconds = tile_nanoseconds.load() * 1e-9;
    stats->refinement_map = std::move(map);
  }
  return image;
}

}  // namespace shutter
