#include "objects/checkerboard.h"

#include <cmath>

#include "render/exact_frame.h"
#include "render/scene_geometry.h"
#include "scene/camera.h"
#include "scene/scene_limits.h"
#include "scene/toml_reader.h"

namespace shutter {

namespace {

// A checkerboard without an extent is a square this large; shading recomputes the hit point in
// double precision, so its size costs no accuracy.
constexpr double unbounded_extent = 1e5;

// Which colour a hit sees: the parity of its check.
class CheckerHits final : public PartHits {
 public:
  // `origin`: where Embree's rays start from, in world space (SceneGeometry::origin).
  CheckerHits(const Checkerboard& board, const Vec3& origin)
      : colors_(board.colors),
        check_size_(board.check_size),
        elevation_(board.elevation),
        origin_(origin) {}

  Color color(const RTCRayHit16& rays, int lane) const override {
    return colors_[signature(rays, lane)];
  }

  std::uint32_t signature(const RTCRayHit16& rays, int lane) const override {
    // Recompute the hit on the exact plane in double precision: the huge quad's float hit
    // distance is too coarse for checks near the camera.
    const double oy = origin_.y + rays.ray.org_y[lane], dy = rays.ray.dir_y[lane];
    const double t = (elevation_ - oy) / dy;
    const double x = origin_.x + rays.ray.org_x[lane] + t * rays.ray.dir_x[lane];
    const double z = origin_.z + rays.ray.org_z[lane] + t * rays.ray.dir_z[lane];
    const auto cx = static_cast<long long>(std::floor(x / check_size_));
    const auto cz = static_cast<long long>(std::floor(z / check_size_));
    return static_cast<std::uint32_t>((cx + cz) & 1);
  }

 private:
  std::array<Color, 2> colors_;
  double check_size_, elevation_;
  Vec3 origin_;
};

}  // namespace

Checkerboard Checkerboard::read(TomlReader& t) {
  Checkerboard c;
  c.check_size = t.number("check_size", c.check_size, 1e-6, world_limit);
  c.elevation = t.number("elevation", c.elevation, -world_limit, world_limit);
  c.extent = t.number("extent", c.extent, 0, world_limit);
  c.colors[0] = t.color("color_a", c.colors[0]);
  c.colors[1] = t.color("color_b", c.colors[1]);
  t.finish();
  return c;
}

std::unique_ptr<ObjectGeometry> Checkerboard::build(GeometryBuilder& builder,
                                                    const std::string& label) const {
  const double e = extent > 0 ? extent : unbounded_extent;
  const double y = elevation;
  Mesh mesh;
  mesh.quad({Vec3{-e, y, -e}, Vec3{-e, y, e}, Vec3{e, y, e}, Vec3{e, y, -e}});
  builder.add_static(
      mesh, builder.add_part({.name = label,
                              .hits = std::make_shared<CheckerHits>(*this, builder.origin()),
                              .varies = true}));
  return nullptr;
}

// The board stands still: only the camera moves it across the film.
std::optional<FilmMotion> Checkerboard::film_motion(const Camera& film, Point2 at, double,
                                                    double open, double close, double) const {
  const auto p = film.on_plane(at, open, {0, elevation, 0}, {0, 1, 0});
  if (!p || (extent > 0 && (std::abs(p->x) > extent || std::abs(p->z) > extent))) {
    return std::nullopt;
  }
  const auto still = film.film_shift(*p, open, *p, close);
  if (!still) return std::nullopt;
  return film_motion_of(*still, /*edges_across=*/false);
}

std::unique_ptr<ExactCoverage> Checkerboard::exact(const ExactFrame&) const {
  return nullptr;
}

}  // namespace shutter
