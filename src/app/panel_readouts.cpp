#include "app/panel_readouts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <stdexcept>

#include "core/error.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"

namespace shutter {

WheelReadout::WheelReadout(const std::string& scene_path, std::size_t panels)
    : scene_(load_scene(scene_path)), trackers_(panels) {}

std::string WheelReadout::line(std::size_t panel, const Image& image, std::int64_t frame) {
  auto& tracker = trackers_[panel];
  if (!tracker) {
    tracker.emplace(ring_for_wheel(scene_, 0, image.width(), image.height()),
                    scene_.animation.fps);
  }
  const WheelMotion m = tracker->add(image);
  const Wheel& w = scene_.object<Wheel>(0);
  const double speed =
      w.speed_at(static_cast<double>(frame) / scene_.animation.fps, scene_.duration());
  char text[160];
  if (m.apparent_speed && m.spokes.readable()) {
    std::snprintf(text, sizeof text,
                  "true %+.2f rev/s   seen %+.2f rev/s   spokes %+.0f dB of full contrast", speed,
                  *m.apparent_speed, std::round(contrast_db(m.spokes.contrast)));
  } else if (m.apparent_speed) {
    // Below the noise the phase, and so the speed, is noise: nothing is seen turning.
    std::snprintf(text, sizeof text, "true %+.2f rev/s   seen --   spokes below the noise",
                  speed);
  } else {
    std::snprintf(text, sizeof text, "true %+.2f rev/s", speed);
  }
  return text;
}

FenceReadout::FenceReadout(const FenceWindow& window, std::size_t panels)
    : window_(window), trackers_(panels, FenceTracker(window)) {}

std::string FenceReadout::line(std::size_t panel, const Image& image, std::int64_t) {
  FenceMotion m;
  try {
    m = trackers_[panel].add(image);
  } catch (const std::invalid_argument& outside) {
    throw InputError(std::string("montage: --fence-window: ") + outside.what());
  }
  char text[160];
  if (m.apparent_shift) {
    std::snprintf(text, sizeof text, "in the box: pickets seen moving %+.2f px/frame   flicker %.4f",
                  *m.apparent_shift, trackers_[panel].flicker());
  } else {
    std::snprintf(text, sizeof text, "in the box: the fence analyser's window");
  }
  return text;
}

void FenceReadout::mark(Image& panel) const {
  // A dark line around a light one, so that the box shows on any picture.
  auto outline = [&](int inset, Color colour) {
    const int x0 = std::clamp(window_.x0 - 2 + inset, 0, panel.width() - 1);
    const int x1 = std::clamp(window_.x1 + 1 - inset, 0, panel.width() - 1);
    const int y0 = std::clamp(window_.y0 - 2 + inset, 0, panel.height() - 1);
    const int y1 = std::clamp(window_.y1 + 1 - inset, 0, panel.height() - 1);
    for (int x = x0; x <= x1; ++x) panel.at(x, y0) = panel.at(x, y1) = colour;
    for (int y = y0; y <= y1; ++y) panel.at(x0, y) = panel.at(x1, y) = colour;
  };
  outline(0, {0.0f, 0.0f, 0.0f});
  outline(1, {1.0f, 0.85f, 0.3f});
}

}  // namespace shutter
