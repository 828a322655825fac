#include "accel/bound.h"

#include <string.h>

const char *const bound_kind_names[BOUND_KIND_COUNT] = {
#define BOUND_NAME(id, name) name,
    BOUND_KINDS(BOUND_NAME)
#undef BOUND_NAME
};

/* Every volume is grown by this share of its size.  It must cover the
 * difference between where the volume's test and the shape's own test
 * put the same ray: the rounding of carrying the ray into the shape's
 * frame, relative to the distance of its origin (about 1e-16 of it), and
 * the slack of the shapes' solvers and inside tests (cone.c's
 * CONE_INSIDE is 1e-10 of the size).  1e-6 keeps a hundredfold margin
 * for origins up to 1e8 sizes of the object away, and loses nothing
 * measurable of the volume's tightness. */
#define BOUND_PAD 1e-6

/* ---- Spheres ---------------------------------------------------------- */

/* An upper bound of the largest eigenvalue of the symmetric positive
 * semi-definite a (the closed form of Smith 1961, "Eigenvalues of a
 * symmetric 3 x 3 matrix"): that value grown by BOUND_PAD of the trace
 * for its rounding, and never above the trace, which bounds it too. */
static double max_eigen(const double a[3][3]) {
  double tr = a[0][0] + a[1][1] + a[2][2];
  double p1 = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  double q = tr / 3, p2 = 2 * p1, lambda;
  for (int i = 0; i < 3; i++) p2 += (a[i][i] - q) * (a[i][i] - q);
  double p = sqrt(p2 / 6);
  if (p == 0) {
    lambda = q;
  } else {
    double b[3][3];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) b[i][j] = (a[i][j] - (i == j) * q) / p;
    double det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
                 b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
                 b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
    double r = fmax(-1, fmin(1, det / 2));
    lambda = q + 2 * p * cos(acos(r) / 3);
  }
  return fmin(tr, lambda + BOUND_PAD * tr);
}

/* How much the linear part of m stretches a vector at most: the square
 * root of the largest eigenvalue of M^T M (its largest singular value),
 * from above. */
static double max_stretch(const mat43 *m) {
  double a[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      a[i][j] = m->m[i][0] * m->m[j][0] + m->m[i][1] * m->m[j][1] +
                m->m[i][2] * m->m[j][2];
  return sqrt(max_eigen(a));
}

/* The object-space sphere of a shape: its own, or the one around its
 * box. */
static bool shape_sphere(const object *o, vec3 *c, double *r) {
  const shape_extras *x = shape_extras_of(o->ops->kind);
  if (x && x->sphere) {
    x->sphere(o, c, r);
    return true;
  }
  bbox b;
  if (!o->ops->bounds(o, &b) || bbox_is_empty(&b)) return false;
  *c = bbox_centre(&b);
  *r = v3_len(v3_sub(b.hi, *c));
  return true;
}

/* The world sphere of an object, unpadded; false when there is none. */
static bool world_sphere(const object *o, vec3 *c, double *r);

/* A union's: around the centre of the box of its children's spheres,
 * out to the farthest of them (two passes, so that a union of thousands
 * needs no list of them). */
static bool union_sphere(const object *o, vec3 *c, double *r) {
  bbox b = bbox_empty();
  for (uint32_t i = 0; i < o->n_kids; i++) {
    vec3 kc;
    double kr;
    if (!o->kids[i]->ops) continue; /* a light: never hit */
    if (!world_sphere(o->kids[i], &kc, &kr)) return false;
    bbox_add_point(&b, v3_sub(kc, v3(kr, kr, kr)));
    bbox_add_point(&b, v3_add(kc, v3(kr, kr, kr)));
  }
  if (bbox_is_empty(&b)) return false;
  *c = bbox_centre(&b);
  *r = 0;
  for (uint32_t i = 0; i < o->n_kids; i++) {
    vec3 kc;
    double kr;
    if (o->kids[i]->ops && world_sphere(o->kids[i], &kc, &kr))
      *r = fmax(*r, v3_len(v3_sub(kc, *c)) + kr);
  }
  return true;
}

/* An intersection's (a difference's): the smallest of its children's
 * that are not inverted, since the result lies inside each of them. */
static bool intersection_sphere(const object *o, vec3 *c, double *r) {
  bool any = false;
  for (uint32_t i = 0; i < o->n_kids; i++) {
    vec3 kc;
    double kr;
    const object *k = o->kids[i];
    if (!k->ops || (k->flags & OBJ_INVERSE) || !world_sphere(k, &kc, &kr))
      continue;
    if (!any || kr < *r) *c = kc, *r = kr;
    any = true;
  }
  return any;
}

static bool is_csg(const object *o) {
  return o->ops == &union_ops || o->ops == &merge_ops ||
         o->ops == &intersection_ops;
}

/* Clipping and bounded_by only take hits away, so a primitive's sphere
 * holds whatever they leave.  An inverted object is unbounded. */
static bool world_sphere(const object *o, vec3 *c, double *r) {
  if (o->flags & OBJ_INVERSE) return false;
  if (o->ops == &intersection_ops) return intersection_sphere(o, c, r);
  if (is_csg(o)) return union_sphere(o, c, r);
  if (!shape_sphere(o, c, r)) return false;
  if (o->trans) {
    *c = xform_point(o->trans, *c);
    *r *= max_stretch(&o->trans->fwd);
  }
  return true;
}

static bool sphere_candidate(const object *o, bound_set *s) {
  vec3 c;
  double r;
  if (!world_sphere(o, &c, &r) || !(r > 0) || !isfinite(r)) return false;
  r *= 1 + BOUND_PAD;
  s->sphere.c = c;
  s->sphere.r2 = r * r;
  s->area[BOUND_SPHERE] = 4 * M_PI * r * r;
  return true;
}

/* ---- Oriented boxes --------------------------------------------------- */

/* The object-space box of a shape in a frame: its own, or its box with
 * the axes of its space. */
static bool shape_frame_of(const object *o, shape_frame *f) {
  const shape_extras *x = shape_extras_of(o->ops->kind);
  if (x && x->frame) {
    x->frame(o, f);
    return true;
  }
  bbox b;
  if (!o->ops->bounds(o, &b) || bbox_is_empty(&b)) return false;
  for (int i = 0; i < 3; i++) {
    f->axis[i] = v3(i == 0, i == 1, i == 2);
    f->lo[i] = v3_comp(b.lo, i);
    f->hi[i] = v3_comp(b.hi, i);
  }
  return true;
}

/* The surface area of a box with edges e[3]. */
static double edges_area(const vec3 e[3]) {
  return 2 * (v3_len(v3_cross(e[0], e[1])) + v3_len(v3_cross(e[1], e[2])) +
              v3_len(v3_cross(e[2], e[0])));
}

/* The frame f of object space carried into world space by o's transform
 * (NULL: none) into b, padded; returns its world area. */
static double place_frame(const shape_frame *f, const xform *t, bound_obb *b) {
  vec3 e[3];
  double size = 0;
  for (int i = 0; i < 3; i++) {
    /* u_i = axis_i . q with q = p * inv (mat_point's convention) */
    vec3 a = f->axis[i];
    for (int k = 0; k < 4; k++) {
      const double *m = t ? t->inv.m[k] : NULL;
      b->row[i][k] = m       ? m[0] * a.x + m[1] * a.y + m[2] * a.z
                     : k < 3 ? v3_comp(a, k)
                             : 0;
    }
    double ext = f->hi[i] - f->lo[i];
    e[i] = v3_scale(t ? xform_dir(t, a) : a, ext);
    size = fmax(size, ext);
  }
  for (int i = 0; i < 3; i++) {
    b->lo[i] = f->lo[i] - BOUND_PAD * size;
    b->hi[i] = f->hi[i] + BOUND_PAD * size;
  }
  return size > 0 ? edges_area(e) : 0;
}

static bool world_obb(const object *o, bound_obb *b, double *area);

/* An intersection's: the smallest of its children's, as for spheres. */
static bool intersection_obb(const object *o, bound_obb *b, double *area) {
  bool any = false;
  for (uint32_t i = 0; i < o->n_kids; i++) {
    bound_obb kb;
    double ka;
    const object *k = o->kids[i];
    if (!k->ops || (k->flags & OBJ_INVERSE) || !world_obb(k, &kb, &ka))
      continue;
    if (!any || ka < *area) *b = kb, *area = ka;
    any = true;
  }
  return any;
}

/* A primitive's frame under its transform.  Unions have none (their
 * world box serves them); nor has a primitive without a transform or a
 * frame of its own, whose oriented box would be its world box. */
static bool world_obb(const object *o, bound_obb *b, double *area) {
  if (o->flags & OBJ_INVERSE) return false;
  if (o->ops == &intersection_ops) return intersection_obb(o, b, area);
  if (is_csg(o)) return false;
  const shape_extras *x = shape_extras_of(o->ops->kind);
  shape_frame f;
  if ((!o->trans && !(x && x->frame)) || !shape_frame_of(o, &f)) return false;
  *area = place_frame(&f, o->trans, b);
  return *area > 0 && isfinite(*area);
}

void bound_candidates(const object *o, const bbox *box, bound_set *out) {
  memset(out, 0, sizeof *out);
  out->box = *box;
  out->has[BOUND_AABB] = true;
  out->area[BOUND_AABB] = bbox_area(box);
  out->has[BOUND_SPHERE] = sphere_candidate(o, out);
  out->has[BOUND_OBB] = world_obb(o, &out->obb, &out->area[BOUND_OBB]);
}

/* ---- The choice ------------------------------------------------------- */

/* Costs in units of one bounding-sphere test (about 3 ns), as
 * bench/bounds.sh measures them for rays aimed at the object's box, most
 * of which miss: an oriented box's test, and each kind's exact test
 * through object_intersect.  The kinds it does not measure are estimates
 * from their solvers (a quartic or a spline's roots cost tens).  The
 * choice only needs the ratios to within a factor of two or so. */
#define COST_OBB 2.1
/* carrying the ray into a transformed shape: "box, identity" less "box" */
#define COST_TRANSFORM 2.0
#define COST_CSG_KID   1.0 /* each child of a CSG node, beyond its own */
static const double shape_cost[SHAPE_KIND_COUNT] = {
    [SHAPE_SPHERE] = 5.5,
    [SHAPE_PLANE] = 3.0,
    [SHAPE_BOX] = 3.8,
    [SHAPE_CYLINDER] = 8.0,
    [SHAPE_CONE] = 10.0,
    [SHAPE_DISC] = 4.0,
    [SHAPE_QUADRIC] = 6.0,
    [SHAPE_TORUS] = 100.0,
    [SHAPE_POLY] = 150.0,
    [SHAPE_SUPERELLIPSOID] = 200.0,
    [SHAPE_OVUS] = 50.0,
    [SHAPE_TRIANGLE] = 6.8,
    [SHAPE_SMOOTH_TRIANGLE] = 8.0,
    [SHAPE_POLYGON] = 10.0,
    [SHAPE_MESH] = 30.0,
    [SHAPE_PRISM] = 40.0,
    [SHAPE_LATHE] = 100.0,
    [SHAPE_SOR] = 50.0,
    [SHAPE_TEXT] = 60.0,
    [SHAPE_UNION] = 1.0,
    [SHAPE_INTERSECTION] = 1.0,
    [SHAPE_MERGE] = 1.0,
};

double bound_object_cost(const object *o) {
  double c = shape_cost[o->ops->kind];
  for (uint32_t i = 0; i < o->n_kids; i++)
    if (o->kids[i]->ops) c += COST_CSG_KID + bound_object_cost(o->kids[i]);
  if (o->trans) c += COST_TRANSFORM;
  /* a clipped or bounded object tests those objects too */
  for (uint32_t i = 0; i < object_n_clip(o); i++)
    c += bound_object_cost(o->more->clip[i]);
  for (uint32_t i = 0; i < object_n_bound(o); i++)
    c += bound_object_cost(o->more->bound[i]);
  return c;
}

/* The rule.  A ray that has met a node of area A meets a convex volume
 * of area a inside it with probability a / A (Cauchy's formula for the
 * lines meeting a convex body, as in the surface area heuristic), so
 * testing the volume first costs
 *     test + (a / A) * object
 * per ray that reaches the leaf, against `object` for testing the object
 * straight away, which is the AABB kind: the node's box is all it gets.
 * The cheapest wins; ties go to the simpler volume. */
bound_kind bound_choose(const object *o, const bound_set *s, double node_area) {
  static const double test_cost[BOUND_KIND_COUNT] = {0, 1, COST_OBB};
  double obj = bound_object_cost(o);
  if (!(node_area > 0)) return BOUND_AABB;
  bound_kind best = BOUND_AABB;
  double best_cost = obj;
  for (int k = BOUND_SPHERE; k < BOUND_KIND_COUNT; k++) {
    if (!s->has[k]) continue;
    double p = fmin(1, s->area[k] / node_area);
    double cost = test_cost[k] + p * obj;
    if (cost < best_cost) best = (bound_kind)k, best_cost = cost;
  }
  return best;
}
