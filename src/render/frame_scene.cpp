#include "render/frame_scene.h"

#include "core/error.h"
#include "core/hash.h"

namespace shutter {

FrameScene::FrameScene(const SceneGeometry& geometry, double open, double close,
                       Traversal traversal)
    : geometry_(geometry),
      parts_(geometry.parts()),
      background_(geometry.scene().background),
      scene_(rtcNewScene(geometry.device().get())) {
  if (traversal == Traversal::Watertight) rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  for (const auto& s : geometry.static_geometry()) {
    rtcAttachGeometryByID(scene_, s.geometry, static_cast<unsigned>(part_of_geometry_.size()));
    part_of_geometry_.push_back(s.part);
  }
  if (const std::string why = geometry.motion_unsupported(open, close); !why.empty()) {
    throw InputError(why);
  }
  for (const auto& moving : geometry.moving()) moving->add_motion(*this, open, close);
  rtcCommitScene(scene_);
  geometry.device().check("building a frame's scene");
  // Embree's bounds cover the motion of every time step.
  RTCBounds bounds;
  rtcGetSceneBounds(scene_, &bounds);
  top_z_ = bounds.upper_z;
}

FrameScene::~FrameScene() {
  rtcReleaseScene(scene_);
}

void FrameScene::attach(RTCGeometry instance, std::size_t part) {
  rtcCommitGeometry(instance);
  const auto id = static_cast<unsigned>(part_of_geometry_.size());
  rtcAttachGeometryByID(scene_, instance, id);
  rtcReleaseGeometry(instance);
  part_of_geometry_.push_back(part);
}

void FrameScene::intersect(const int* valid, RTCRayHit16& rays) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // Packets are 4x4 neighbouring pixels at one sample index: coherent, which Embree's packet
  // traversal exploits only when told.
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid, scene_, &context, &rays);
}

void FrameScene::shade(const RTCRayHit16& rays, int lane, SampleValue& value) const {
  const Part* part = part_hit(rays, lane);
  if (!part) {
    value = {.color = background_};
    return;
  }
  value.color = color_of(part, rays, lane);
  value.object = part->object_id;
  value.signature = part->hits ? part->hits->signature(rays, lane) : 0;
  value.trace_hash = static_cast<std::uint32_t>(
      mix64((static_cast<std::uint64_t>(value.object) << 32) | value.signature));
}

}  // namespace shutter
