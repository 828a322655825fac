/* Warps: how a world point reaches pattern space (POV-Ray reference
 * 3.4.9.2 and the pattern modifiers of 3.4.9.1).
 *
 * A pattern keeps its warps in the order they apply to a world point:
 * the modifier declared last comes first, because it was applied to the
 * pattern last.  Consecutive transforms are merged into one, as POV-Ray
 * merges them.  The pattern's own ("classic") turbulence always applies
 * last, nearest to the pattern. */
#include "texture/warp.h"

#include <math.h>
#include <string.h>

#include "texture/noise.h"

/* POV-Ray clips warped coordinates to this (they feed integer lattice
 * code, which must not overflow). */
#define COORDINATE_LIMIT 1.0e17
/* POV-Ray's EPSILON: black hole repeat vectors smaller than this do not
 * repeat. */
#define BH_REPEAT_MIN 1.0e-10

static warp *copy_warps(arena *a, const pattern *p, uint32_t extra) {
  warp *w = ARENA_ARRAY(a, warp, p->n_warps + extra);
  if (p->n_warps) memcpy(w + extra, p->warps, sizeof *w * p->n_warps);
  return w;
}

void warp_add_transform(arena *a, pattern *p, const xform *t) {
  if (p->n_warps && p->warps[0].kind == WARP_TRANSFORM) {
    warp *w = copy_warps(a, p, 0);
    xform_then(&w[0].u.trans, t);
    p->warps = w;
    return;
  }
  warp *w = copy_warps(a, p, 1);
  w[0].kind = WARP_TRANSFORM;
  w[0].u.trans = *t;
  p->warps = w;
  p->n_warps++;
}

void warp_add(arena *a, pattern *p, const warp *nw) {
  warp *w = copy_warps(a, p, 1);
  w[0] = *nw;
  p->warps = w;
  p->n_warps++;
}

void warp_turb_default(turb_params *t) {
  t->amount = v3(0, 0, 0);
  t->octaves = TURB_OCTAVES_DEFAULT;
  t->omega = TURB_OMEGA_DEFAULT;
  t->lambda = TURB_LAMBDA_DEFAULT;
}

static vec3 turbulate(vec3 p, const turb_params *t) {
  return v3_add(p, v3_mul(noise_dturbulence(p, t), t->amount));
}

/* repeat: the block number along the axis, the point moved back into the
 * first block, flipped in odd blocks and offset per block. */
static vec3 repeat(vec3 p, const warp *w) {
  double c[3] = {p.x, p.y, p.z};
  int axis = w->u.repeat.axis;
  double block = floor(c[axis] / w->u.repeat.width);
  c[axis] -= block * w->u.repeat.width;
  vec3 r = v3(c[0], c[1], c[2]);
  if ((long)block & 1) {
    vec3 flip = w->u.repeat.flip;
    r = v3_mul(r, flip);
    double f = v3_comp(flip, axis);
    if (f < 0) {
      double rc[3] = {r.x, r.y, r.z};
      rc[axis] += w->u.repeat.width;
      r = v3(rc[0], rc[1], rc[2]);
    }
  }
  return v3_madd(r, w->u.repeat.offset, block);
}

static double block_of(double x, double rep) {
  return rep >= BH_REPEAT_MIN ? floor(x / rep) : 0;
}

/* black_hole: points within the radius are pulled toward the centre (or
 * pushed out with inverse) by strength * ((r - d) / r)^falloff. */
static vec3 black_hole(vec3 p, const warp *w) {
  vec3 centre = w->u.black_hole.centre;
  if (w->u.black_hole.repeating) {
    vec3 rep = w->u.black_hole.repeat;
    double bx = block_of(p.x, rep.x), by = block_of(p.y, rep.y),
           bz = block_of(p.z, rep.z);
    if (w->u.black_hole.uncertain) {
      vec3 u = w->u.black_hole.uncertainty;
      double r[3];
      noise_cell_rands((int)bx, (int)by, (int)bz, r);
      centre.x += r[0] * u.x;
      centre.y += r[1] * u.y;
      centre.z += r[2] * u.z;
    }
    centre = v3_add(centre, v3(rep.x * bx, rep.y * by, rep.z * bz));
  }
  vec3 delta = v3_sub(p, centre);
  double len = v3_len(delta);
  double radius = w->u.black_hole.radius;
  if (len >= radius) return p;
  double s = pow((radius - len) / radius, w->u.black_hole.power) *
             w->u.black_hole.strength;
  if (s > 1) s = 1;
  return v3_madd(p, delta, w->u.black_hole.inverse ? -s : s);
}

/* The angle of (x, z) from +x, 0..2 pi, as POV-Ray's mapping warps
 * compute it (acos form, so that the rounding is the same). */
static double angle_xz(double x, double z, double len) {
  if (z == 0) return x > 0 ? 0 : M_PI;
  double theta = acos(x / len);
  return z < 0 ? 2 * M_PI - theta : theta;
}

/* The mapping warps produce (x, y, z) in their own frame; orientation
 * turns that frame unless it is the default <0, 0, 1>. */
static vec3 orient(vec3 r, vec3 o) {
  if (o.x == 0 && o.y == 0 && o.z == 1) return r;
  return v3(o.x * r.z + o.y * r.x + o.z * r.x,
            o.x * r.y - o.y * r.z + o.z * r.y,
            -o.x * r.x + o.y * r.y + o.z * r.z);
}

static double dist_scale(double v, double len, double e) {
  if (e == 1) return v * len;
  if (e != 0) return v * pow(len, e);
  return v;
}

static vec3 warp_planar(vec3 p, const warp *w) {
  return orient(v3(p.x, p.y, w->u.map.offset), w->u.map.orientation);
}

static vec3 warp_cylindrical(vec3 p, const warp *w) {
  double len = sqrt(p.x * p.x + p.z * p.z);
  if (len == 0) return p;
  double theta = angle_xz(p.x, p.z, len) / (2 * M_PI);
  theta = dist_scale(theta, len, w->u.map.dist_exp);
  return orient(v3(theta, p.y, len), w->u.map.orientation);
}

static vec3 warp_spherical(vec3 p, const warp *w) {
  double dist = v3_len(p);
  if (dist == 0) return p;
  double x = p.x / dist, y = p.y / dist, z = p.z / dist;
  double phi = 0.5 + asin(y) / M_PI;
  double len = sqrt(x * x + z * z);
  double theta = len == 0 ? 0 : angle_xz(x, z, len) / (2 * M_PI);
  theta = dist_scale(theta, dist, w->u.map.dist_exp);
  phi = dist_scale(phi, dist, w->u.map.dist_exp);
  return orient(v3(theta, phi, dist), w->u.map.orientation);
}

static vec3 warp_toroidal(vec3 p, const warp *w) {
  double len = sqrt(p.x * p.x + p.z * p.z);
  if (len == 0) return p;
  double theta = -angle_xz(p.x, p.z, len);
  double x = len - w->u.map.major_radius;
  len = sqrt(x * x + p.y * p.y);
  double phi = acos(-x / len);
  if (p.y > 0) phi = 2 * M_PI - phi;
  theta /= -2 * M_PI;
  phi /= 2 * M_PI;
  theta = dist_scale(theta, len, w->u.map.dist_exp);
  phi = dist_scale(phi, len, w->u.map.dist_exp);
  return orient(v3(theta, phi, len), w->u.map.orientation);
}

/* cubic: the surface of a cube around the origin unfolded onto the xy
 * plane, six faces in a cross, as a uv-mapped box is. */
static vec3 warp_cubic(vec3 p) {
  double x = p.x, y = p.y, z = p.z;
  double ax = fabs(x), ay = fabs(y), az = fabs(z);
  const double third = 1.0 / 3.0;
  if (x >= 0 && x >= ay && x >= az)
    return v3(0.75 - 0.25 * (z / x + 1) / 2, third + third * (y / x + 1) / 2,
              x);
  if (y >= 0 && y >= ax && y >= az)
    return v3(0.25 + 0.25 * (x / y + 1) / 2, 1 - third * (z / y + 1) / 2, y);
  if (z >= 0 && z >= ax && z >= ay)
    return v3(0.25 + 0.25 * (x / z + 1) / 2, third + third * (y / z + 1) / 2,
              z);
  if (x < 0 && x <= -ay && x <= -az) {
    x = -x;
    return v3(0.25 * (z / x + 1) / 2, third + third * (y / x + 1) / 2, x);
  }
  if (y < 0 && y <= -ax && y <= -az) {
    y = -y;
    return v3(0.25 + 0.25 * (x / y + 1) / 2, third * (z / y + 1) / 2, y);
  }
  z = -z;
  return v3(1 - 0.25 * (x / z + 1) / 2, third + third * (y / z + 1) / 2, z);
}

vec3 warp_apply(const warp *w, vec3 p) {
  switch (w->kind) {
  case WARP_TRANSFORM: return xform_inv_point(&w->u.trans, p);
  case WARP_TURBULENCE: return turbulate(p, &w->u.turb);
  case WARP_REPEAT: return repeat(p, w);
  case WARP_BLACK_HOLE: return black_hole(p, w);
  case WARP_PLANAR: return warp_planar(p, w);
  case WARP_SPHERICAL: return warp_spherical(p, w);
  case WARP_CYLINDRICAL: return warp_cylindrical(p, w);
  case WARP_TOROIDAL: return warp_toroidal(p, w);
  case WARP_CUBIC: return warp_cubic(p);
  }
  return p;
}

static double clip_coordinate(double c) {
  return c > COORDINATE_LIMIT    ? COORDINATE_LIMIT
         : c < -COORDINATE_LIMIT ? -COORDINATE_LIMIT
                                 : c;
}

vec3 pattern_warp(const pattern *p, vec3 point, const pattern_ctx *ctx) {
  (void)ctx;
  for (uint32_t i = 0; i < p->n_warps; i++)
    point = warp_apply(&p->warps[i], point);
  /* marble and wood bend their own value with the turbulence instead */
  if (p->has_turb && p->kind != PAT_MARBLE && p->kind != PAT_WOOD)
    point = turbulate(point, &p->turb);
  return v3(clip_coordinate(point.x), clip_coordinate(point.y),
            clip_coordinate(point.z));
}

/* Normals go into pattern space and back through the transforms only
 * (POV-Ray's Warp_Normal and UnWarp_Normal). */
vec3 warp_normal_in(const pattern *p, vec3 n) {
  for (uint32_t i = 0; i < p->n_warps; i++)
    if (p->warps[i].kind == WARP_TRANSFORM)
      n = mat_normal_from_inv(&p->warps[i].u.trans.fwd, n);
  return n;
}

vec3 warp_normal_out(const pattern *p, vec3 n) {
  for (uint32_t i = p->n_warps; i-- > 0;)
    if (p->warps[i].kind == WARP_TRANSFORM)
      n = xform_normal(&p->warps[i].u.trans, n);
  return n;
}
