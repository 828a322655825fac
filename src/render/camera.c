#include "render/camera.h"

ray camera_ray(const camera *c, double x, double y, int width, int height) {
  double sx = x / width - 0.5;
  double sy = 0.5 - y / height;
  vec3 offset = v3_add(v3_scale(c->right, sx), v3_scale(c->up, sy));
  ray r;
  switch (c->kind) {
  case CAMERA_ORTHOGRAPHIC:
    r.o = v3_add(c->location, offset);
    r.d = v3_norm(c->direction);
    break;
  case CAMERA_PERSPECTIVE:
  default:
    r.o = c->location;
    r.d = v3_norm(v3_add(c->direction, offset));
    break;
  }
  return r;
}
