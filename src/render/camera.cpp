#include "render/camera.h"

namespace strale::render {

math::Ray CameraModel::ray(double u, double v) const {
  if (cam_.kind == scene::CameraKind::Orthographic) {
    return {cam_.location + cam_.right * u + cam_.up * v, normalize(cam_.direction)};
  }
  // Perspective, and the fallback for projections not drawn yet.
  return {cam_.location, normalize(cam_.direction + cam_.right * u + cam_.up * v)};
}

}  // namespace strale::render
