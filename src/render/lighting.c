#include "render/lighting.h"

#include <math.h>

/* Lengths below this are no direction at all (POV-Ray's EPSILON). */
#define LIGHT_EPSILON 1e-10

void light_ray(const light *l, vec3 p, vec3 offset, vec3 *dir, double *depth) {
  vec3 centre = v3_add(l->pos, offset);
  vec3 d;
  double dist;
  if (l->kind == LIGHT_CYLINDER) {
    /* along the beam, back toward the light: the distance is the point's
       distance from the light measured along the axis */
    d = v3_sub(centre, l->point_at);
    double len = v3_len(d);
    dist = v3_dot(v3_sub(centre, p), d) / len;
    d = v3_scale(d, 1 / len);
  } else {
    d = v3_sub(centre, p);
    dist = v3_len(d);
    d = v3_scale(d, 1 / dist);
  }
  if (l->parallel) {
    if (l->area) {
      /* each point of an area light shines along its own line to point_at */
      vec3 v = v3_norm(v3_sub(centre, l->point_at));
      dist *= v3_dot(v, d);
      d = v;
    } else {
      dist *= -v3_dot(l->dir, d);
      d = v3_neg(l->dir);
    }
  }
  *dir = d;
  *depth = dist;
}

double light_cubic_spline(double low, double high, double pos) {
  if (pos < low) return 0;
  if (pos >= high) return 1;
  double s = (pos - low) / (high - low);
  return (3 - 2 * s) * s * s;
}

double light_attenuation(const light *l, vec3 p, vec3 dir, double depth) {
  double a = 1;
  switch (l->kind) {
  case LIGHT_SPOT: {
    /* the angle between the light's aim and the way to p */
    double c = -v3_dot(dir, l->dir);
    if (c <= 0) return 0;
    a = pow(c, l->tightness);
    if (l->radius > 0 && c < l->radius)
      a *= light_cubic_spline(l->falloff, l->radius, c);
    break;
  }
  case LIGHT_CYLINDER: {
    /* the distance of p from the beam's axis */
    vec3 v = v3_sub(p, l->pos);
    double k = v3_dot(v, l->dir);
    if (k <= 0) return 0;
    double len = v3_len(v3_sub(v, v3_scale(l->dir, k)));
    if (len >= l->falloff) return 0;
    double d = 1 - len / l->falloff;
    a = pow(d, l->tightness);
    if (l->radius > 0 && len > l->radius)
      a *= light_cubic_spline(0, 1 - l->radius / l->falloff, d);
    break;
  }
  case LIGHT_POINT: break;
  }
  if (a > 0 && l->fade_power > 0 && fabs(l->fade_distance) >= LIGHT_EPSILON)
    a *= 2 / (1 + pow(depth / l->fade_distance, l->fade_power));
  return a;
}

vec3 light_area_offset(const light *l, double u, double v, vec3 axis1,
                       vec3 axis2) {
  if (l->circular) {
    /* from the square [-0.5, 0.5]^2 to the disc: each point is pulled in
       along its ray from the centre by max(|u|,|v|)/|(u,v)| (POV-Ray
       nudges the centre by 0.001 so that no point sits exactly on it) */
    u = u / (l->size1 - 1) - 0.5 + 0.001;
    v = v / (l->size2 - 1) - 0.5 + 0.001;
    double s = fmax(fabs(u), fabs(v)) / sqrt(u * u + v * v);
    return v3_add(v3_scale(axis1, u * s), v3_scale(axis2, v * s));
  }
  vec3 o = v3(0, 0, 0);
  if (l->size1 > 1) o = v3_add(o, v3_scale(axis1, u / (l->size1 - 1) - 0.5));
  if (l->size2 > 1) o = v3_add(o, v3_scale(axis2, v / (l->size2 - 1) - 0.5));
  return o;
}

void light_oriented_axes(const light *l, vec3 dir, vec3 *axis1, vec3 *axis2) {
  double len = v3_len(l->axis1);
  /* too close to the z axis for comfort: cross with y instead */
  vec3 t = fabs(fabs(dir.z) - 1) < 0.01 ? v3(0, 1, 0) : v3(0, 0, 1);
  vec3 a1 = v3_norm(v3_cross(dir, t));
  vec3 a2 = v3_norm(v3_cross(dir, a1));
  *axis1 = v3_scale(a1, len);
  *axis2 = v3_scale(a2, len);
}
