#include "render/camera.h"

#include <math.h>

#include "math/xform.h"

/* Angles closer than this to straight up or down make the panoramic
 * camera's ray vertical (POV-Ray's EPSILON). */
#define CAMERA_EPSILON 1e-10

/* The camera's vectors as the ray formulas use them: the kinds other than
 * perspective and orthographic take unit vectors and keep the lengths for
 * their aspect ratio (POV-Ray's TracePixel::SetupCamera). */
typedef struct frame {
  vec3 right, up, dir;
  double len_right, len_up, aspect;
} frame;

static frame camera_frame(const camera *c) {
  frame f = {c->right, c->up, c->direction, v3_len(c->right), v3_len(c->up), 0};
  bool unit = true;
  switch (c->kind) {
  case CAMERA_CYLINDER_1:
  case CAMERA_CYLINDER_3: f.aspect = f.len_up; break;
  case CAMERA_CYLINDER_2:
  case CAMERA_CYLINDER_4: f.aspect = f.len_right; break;
  case CAMERA_ULTRA_WIDE_ANGLE: f.aspect = f.len_up / f.len_right; break;
  case CAMERA_OMNIMAX:
  case CAMERA_FISHEYE: f.aspect = f.len_right / f.len_up; break;
  default:
    f.aspect = f.len_right / f.len_up;
    unit = false;
    break;
  }
  if (unit) {
    f.right = v3_norm(f.right);
    f.up = v3_norm(f.up);
    f.dir = v3_norm(f.dir);
  }
  return f;
}

/* Polar angle of (x, y) as POV-Ray takes it for the fisheye and omnimax
 * cameras. */
static double polar_angle(double x, double y, double rad) {
  if (rad == 0) return 0;
  return x < 0 ? M_PI - asin(y / rad) : asin(y / rad);
}

/* A direction from spherical angles around the frame's axes. */
static vec3 spherical(const frame *f, double phi, double theta) {
  double cx = cos(phi), sx = sin(phi), cy = cos(theta), sy = sin(theta);
  return v3_add(v3_add(v3_scale(f->right, cx * sy), v3_scale(f->up, sx * sy)),
                v3_scale(f->dir, cy));
}

bool camera_ray_at(const camera *c, double x, double y, int width, int height,
                   ray *out) {
  frame f = camera_frame(c);
  /* centred coordinates: x0 in -0.5..0.5 left to right, y0 bottom to top */
  double x0 = x / width - 0.5, y0 = 0.5 - y / height;
  out->o = c->location;
  vec3 d;
  switch (c->kind) {
  case CAMERA_ORTHOGRAPHIC:
    out->o =
        v3_add(c->location, v3_add(v3_scale(f.right, x0), v3_scale(f.up, y0)));
    d = f.dir;
    break;
  case CAMERA_FISHEYE: {
    double px = 2 * x0 * f.len_right, py = 2 * y0 * f.len_up;
    double rad = sqrt(px * px + py * py);
    if (rad > 1) return false; /* outside the circle: no ray */
    d = spherical(&f, polar_angle(px, py, rad), rad * c->angle * M_PI / 360);
    break;
  }
  case CAMERA_OMNIMAX: {
    double px = 2 * x0, py = 2 * y0;
    if (f.aspect > 1) {
      if (f.aspect > 1.283458) {
        px *= f.aspect / 1.283458;
        py = (py - 1) / 1.283458 + 1;
      } else {
        py = (py - 1) / f.aspect + 1;
      }
    } else {
      py /= f.aspect;
    }
    double rad = sqrt(px * px + py * py);
    if (rad > 1) return false;
    double phi = polar_angle(px, py, rad);
    double theta =
        1.411269 * rad - 0.09439 * pow(rad, 3) + 0.25674 * pow(rad, 5);
    /* nothing below 45 degrees under the projection axis */
    if (sin(phi) * sin(theta) < tan(135 * M_PI / 180) * cos(theta))
      return false;
    d = spherical(&f, phi, theta);
    break;
  }
  case CAMERA_PANORAMIC: {
    double a = (1 - x / width) * M_PI, b = M_PI / 2 * (2 * y0);
    double ty =
        fabs(M_PI / 2 - fabs(b)) < CAMERA_EPSILON ? copysign(1e10, b) : tan(b);
    d = v3_add(v3_add(v3_scale(f.right, cos(a)), v3_scale(f.up, ty)),
               v3_scale(f.dir, sin(a)));
    break;
  }
  case CAMERA_ULTRA_WIDE_ANGLE: {
    double a = x0 * c->angle * M_PI / 180;
    double b = y0 * c->angle * f.aspect * M_PI / 180;
    d = v3_add(v3_add(v3_scale(f.right, sin(a)), v3_scale(f.up, sin(b))),
               v3_scale(f.dir, cos(a) * cos(b)));
    break;
  }
  case CAMERA_CYLINDER_1:
  case CAMERA_CYLINDER_3: {
    /* the axis of the cylinder is up: 1 from the location, 3 moving it */
    double a = x0 * c->angle * M_PI / 180;
    double h = y0 * f.aspect;
    d = v3_add(v3_scale(f.right, sin(a)), v3_scale(f.dir, cos(a)));
    if (c->kind == CAMERA_CYLINDER_1)
      d = v3_add(d, v3_scale(f.up, h));
    else
      out->o = v3_add(c->location, v3_scale(f.up, h));
    break;
  }
  case CAMERA_CYLINDER_2:
  case CAMERA_CYLINDER_4: {
    /* the axis is right: 2 from the location, 4 moving it */
    double b = y0 * c->angle * M_PI / 180;
    double h = x0 * f.aspect;
    d = v3_add(v3_scale(f.up, sin(b)), v3_scale(f.dir, cos(b)));
    if (c->kind == CAMERA_CYLINDER_2)
      d = v3_add(d, v3_scale(f.right, h));
    else
      out->o = v3_add(c->location, v3_scale(f.right, h));
    break;
  }
  case CAMERA_SPHERICAL: {
    /* latitude about right, then longitude about up */
    d = vec_axis_rotate(f.dir, f.right, -y0 * c->v_angle);
    d = vec_axis_rotate(d, f.up, x0 * c->h_angle);
    break;
  }
  case CAMERA_PERSPECTIVE:
  default:
    d = v3_add(f.dir, v3_add(v3_scale(f.right, x0), v3_scale(f.up, y0)));
    break;
  }
  out->d = v3_norm(d);
  return true;
}

bool camera_ray_blurred(const camera *c, double x, double y, int width,
                        int height, double lens_u, double lens_v, ray *out) {
  if (!camera_ray_at(c, x, y, width, height, out)) return false;
  /* POV-Ray's lens: the eye moves across the view by (aperture / 2) times
     a point of the unit-width disc, and the ray turns back to the point
     it saw on the focal plane, focal_distance along the direction */
  vec3 xperp = v3_norm(v3_cross(c->up, c->direction));
  vec3 yperp = v3_norm(v3_cross(c->direction, xperp));
  double r = c->aperture * 0.5;
  vec3 shift = v3_sub(v3_scale(xperp, r * lens_u), v3_scale(yperp, r * lens_v));
  double k = c->focal_distance / v3_len(c->direction);
  /* camera_ray_at made a unit direction; POV-Ray scales the unnormalised
     perspective direction, whose length along the view is |direction| */
  double along = v3_dot(out->d, v3_norm(c->direction));
  vec3 to_focus =
      along > 0 ? v3_scale(out->d, v3_len(c->direction) / along) : out->d;
  out->o = v3_add(out->o, shift);
  out->d = v3_norm(v3_sub(v3_scale(to_focus, k), shift));
  return true;
}

bool camera_rays_share_origin(const camera *c) {
  return c->kind != CAMERA_ORTHOGRAPHIC && c->kind != CAMERA_CYLINDER_3 &&
         c->kind != CAMERA_CYLINDER_4 && !camera_focal_blur(c);
}

bool camera_focal_blur(const camera *c) {
  return c->aperture != 0 && c->blur_samples > 0;
}

ray camera_ray(const camera *c, double x, double y, int width, int height) {
  ray r;
  if (!camera_ray_at(c, x, y, width, height, &r)) {
    r.o = c->location;
    r.d = v3(0, 0, 0); /* no ray: trace_camera_ray gives black */
  }
  return r;
}
