#include "scene/scene.h"

namespace shutter {

Scene::Scene(const Scene& other)
    : source(other.source),
      camera(other.camera),
      animation(other.animation),
      background(other.background) {
  for (const auto& o : other.objects) objects.push_back(o->clone());
}

Scene& Scene::operator=(const Scene& other) {
  if (this != &other) *this = Scene(other);
  return *this;
}

std::string Scene::label(std::size_t index) const {
  const std::string_view kind = objects.at(index)->kind();
  std::size_t before = 0;
  for (std::size_t i = 0; i < index; ++i) before += objects[i]->kind() == kind;
  return std::string(kind) + "[" + std::to_string(before) + "]";
}

}  // namespace shutter
