#include "io/compositing_layers.h"

#include <functional>
#include <string>
#include <vector>

#include "io/cryptomatte.h"

namespace shutter {

namespace {

// Channels added one layer at a time: each layer names its channels and fills a pixel's.
class ChannelWriter {
 public:
  explicit ChannelWriter(LayeredPixels& out) : out_(out) {}

  template <class Fill>
  void layer(const std::vector<std::string>& names, Fill&& fill) {
    const std::size_t first = out_.channels.size();
    out_.channels.insert(out_.channels.end(), names.begin(), names.end());
    layers_.push_back({first, std::forward<Fill>(fill)});
  }

  void write() {
    const std::size_t stride = out_.channels.size();
    const std::size_t pixels = static_cast<std::size_t>(out_.width) * out_.height;
    out_.values.resize(pixels * stride);
    // Pixel by pixel, so that the interleaved values are written in one pass.
    for (std::size_t i = 0; i < pixels; ++i) {
      float* pixel = &out_.values[i * stride];
      for (const Layer& layer : layers_) layer.fill(i, pixel + layer.first);
    }
  }

 private:
  struct Layer {
    std::size_t first;
    std::function<void(std::size_t, float*)> fill;
  };
  LayeredPixels& out_;
  std::vector<Layer> layers_;
};

}  // namespace

LayeredPixels compositing_layers(const RenderedFrame& frame) {
  const Image& beauty = frame.beauty;
  const FramePasses& passes = frame.passes;
  LayeredPixels out{.width = beauty.width(), .height = beauty.height()};
  ChannelWriter writer(out);  // its layers' fills run in write(), at the end
  std::vector<float> ids;     // of the mattes' objects
  writer.layer({"R", "G", "B"}, [&](std::size_t i, float* c) {
    const Color& v = beauty.data()[i];
    c[0] = v.r, c[1] = v.g, c[2] = v.b;
  });
  if (!passes.vectors.empty()) {
    writer.layer({"forward.u", "forward.v", "backward.u", "backward.v"},
                 [&](std::size_t i, float* c) {
                   const MotionVector& m = passes.vectors[i];
                   c[0] = m.forward_u, c[1] = m.forward_v, c[2] = m.backward_u,
                   c[3] = m.backward_v;
                 });
    // Blender's Vector pass: X, Y towards the previous frame's position, Z, W from the next
    // frame's position back to this one.
    writer.layer({"Vector.X", "Vector.Y", "Vector.Z", "Vector.W"}, [&](std::size_t i, float* c) {
      const MotionVector& m = passes.vectors[i];
      c[0] = m.backward_u, c[1] = m.backward_v, c[2] = -m.forward_u, c[3] = -m.forward_v;
    });
  }
  if (!passes.mattes.empty()) {
    // Object 0, no part, has id 0.
    ids.resize(passes.matte_names->size());
    for (std::size_t id = 1; id < ids.size(); ++id) {
      ids[id] = cryptomatte_id((*passes.matte_names)[id]);
    }
    // Two ranks a layer: id and coverage of the first in r, g, of the second in b, a.
    for (int layer = 0; layer < matte_ranks / 2; ++layer) {
      const std::string name = "CryptoObject0" + std::to_string(layer);
      writer.layer({name + ".r", name + ".g", name + ".b", name + ".a"},
                   [&, layer](std::size_t i, float* c) {
                     for (int k = 0; k < 2; ++k) {
                       const PartShare& share = passes.mattes[i][2 * layer + k];
                       c[2 * k] = ids[share.object];
                       c[2 * k + 1] = share.coverage;
                     }
                   });
    }
    out.attributes = cryptomatte_metadata("CryptoObject", *passes.matte_names);
  }
  if (!passes.samples.empty()) {
    writer.layer({"samples.count"}, [&](std::size_t i, float* c) { c[0] = passes.samples[i]; });
  }
  if (!passes.depth.empty()) {
    writer.layer({"depth.Z"}, [&](std::size_t i, float* c) { c[0] = passes.depth[i]; });
  }
  writer.write();
  return out;
}

}  // namespace shutter
