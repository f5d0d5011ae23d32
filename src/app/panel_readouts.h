#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/fence_analyser.h"
#include "analysis/wheel_analyser.h"
#include "core/image.h"
#include "scene/scene.h"

namespace shutter {

// What an analyser measures on each panel of a montage, as a line of text written under it:
// the viewer reads the numbers beside the picture they are about. Measured before anything is
// drawn on the panel.
class PanelReadout {
 public:
  virtual ~PanelReadout() = default;
  virtual std::string line(std::size_t panel, const Image& image, std::int64_t frame) = 0;
  // Marks on the panel what is measured, once its line is taken.
  virtual void mark(Image& /*panel*/) const {}
};

// The wheel analyser's apparent speed beside the scene's true one, and the spokes' contrast;
// "seen --" where the spokes are below the analyser's noise.
class WheelReadout final : public PanelReadout {
 public:
  WheelReadout(const std::string& scene_path, std::size_t panels);
  std::string line(std::size_t panel, const Image& image, std::int64_t frame) override;

 private:
  Scene scene_;
  std::vector<std::optional<WheelTracker>> trackers_;
};

// The fence analyser's apparent shift in its window, and the flicker of the window's mean so
// far; the window is outlined on the panel.
class FenceReadout final : public PanelReadout {
 public:
  FenceReadout(const FenceWindow& window, std::size_t panels);
  std::string line(std::size_t panel, const Image& image, std::int64_t frame) override;
  void mark(Image& panel) const override;

 private:
  FenceWindow window_;
  std::vector<FenceTracker> trackers_;
};

}  // namespace shutter
