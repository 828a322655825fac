/* Constructive solid geometry (reference 3.4.5.4).
 *
 *   union        the children as one object; plain unions are split into
 *                their children for bounding (prepare), this table serves
 *                unions inside other objects;
 *   intersection a child's hit counts where the point is inside every
 *                other child;
 *   difference   an intersection whose children after the first are
 *                inverted (POV-Ray builds it the same way);
 *   merge        a union without the surfaces inside other children.
 *
 * A hit is tested against the other children at its own point, as
 * POV-Ray does, rather than by combining inside intervals along the ray:
 * a ray that starts on a child's surface cannot know which side of it it
 * starts on, and the interval method turns that doubt into a wrong
 * answer for the whole ray.  Where two children's surfaces coincide the
 * answer depends on which inside test rounds which way; the rule is that
 * a point on another child's surface counts as outside it (object.c's
 * inside tests are strict). */
#include <stdlib.h>

#include "render/stats.h"
#include "shapes/shape.h"

object *csg_new(arena *a, const shape_ops *ops) {
  return object_new(a, ops, NULL);
}

/* Children arrive one at a time during evaluation; the array grows by
 * doubling inside the scene arena (the old array is left behind, which
 * costs at most as much again). */
void csg_add(arena *a, object *csg, object *kid) {
  uint32_t n = csg->n_kids;
  if ((n & (n - 1)) == 0) {
    uint32_t cap = n ? n * 2 : 4;
    object **k = ARENA_ARRAY(a, object *, cap);
    for (uint32_t i = 0; i < n; i++) k[i] = csg->kids[i];
    csg->kids = k;
  }
  csg->kids[n] = kid;
  csg->n_kids = n + 1;
}

/* ---- Union ------------------------------------------------------------ */

static bool union_intersect(const object *o, const ray *r, double tmin,
                            double tmax, hit *h) {
  bool found = false;
  hit tmp;
  for (uint32_t i = 0; i < o->n_kids; i++) {
    const object *k = o->kids[i];
    if (!k->ops) continue; /* light sources */
    if (object_intersect(k, r, tmin, tmax, &tmp)) {
      *h = tmp;
      tmax = tmp.t;
      found = true;
    }
  }
  return found;
}

static int union_all_hits(const object *o, const ray *r, double tmin,
                          double tmax, hit *out, int max) {
  hit cand[SHAPE_MAX_HITS * 2];
  int n = 0;
  for (uint32_t i = 0; i < o->n_kids; i++) {
    const object *k = o->kids[i];
    if (!k->ops) continue;
    int room = (int)(sizeof cand / sizeof *cand) - n;
    if (room <= 0) break;
    n += object_all_hits(k, r, tmin, tmax, cand + n, room < max ? room : max);
  }
  return shape_emit_hits(cand, n, tmin, tmax, out, max);
}

static bool union_inside(const object *o, vec3 p) {
  for (uint32_t i = 0; i < o->n_kids; i++)
    if (o->kids[i]->ops && object_inside(o->kids[i], p)) return true;
  return false;
}

/* Never called: CSG reports the child that was hit. */
static vec3 csg_normal(const object *o, vec3 p, const hit *h) {
  (void)o, (void)p, (void)h;
  return v3(0, 1, 0);
}

static bool union_bounds(const object *o, bbox *b) {
  *b = bbox_empty();
  for (uint32_t i = 0; i < o->n_kids; i++) {
    bbox kb;
    if (!o->kids[i]->ops) continue;
    if (!object_bounds(o->kids[i], &kb)) return false;
    *b = bbox_union(*b, kb);
  }
  return true;
}

/* ---- Intersection, difference, merge ---------------------------------- */

typedef struct kid_hit {
  hit h;
  uint32_t kid;
} kid_hit;

static int by_t(const void *a, const void *b) {
  double x = ((const kid_hit *)a)->h.t, y = ((const kid_hit *)b)->h.t;
  return x < y ? -1 : x > y;
}

/* Does the ray meet child i's world box (in [tmin, tmax])? */
static bool meets_box(const object *o, uint32_t i, const ray *r, double tmin,
                      double tmax) {
  if (!o->more || !o->more->kid_box || o->more->kid_unbounded[i]) return true;
  const bbox *b = &o->more->kid_box[i];
  stats_bbox();
  double lo[3] = {b->lo.x, b->lo.y, b->lo.z},
         hi[3] = {b->hi.x, b->hi.y, b->hi.z};
  double org[3] = {r->o.x, r->o.y, r->o.z}, dir[3] = {r->d.x, r->d.y, r->d.z};
  for (int a = 0; a < 3; a++) {
    double inv = 1 / dir[a];
    double t0 = (lo[a] - org[a]) * inv, t1 = (hi[a] - org[a]) * inv;
    if (t0 > t1) {
      double t = t0;
      t0 = t1, t1 = t;
    }
    if (t0 > tmin) tmin = t0;
    if (t1 < tmax) tmax = t1;
    if (tmin > tmax) return false;
  }
  return true;
}

/* Every child's hits, nearest first, with the child each came from.  For
 * an intersection a child whose box the ray misses empties the whole
 * result (*none). */
static int gather(const object *o, const ray *r, double tmin, double tmax,
                  kid_hit *cand, int cap, bool intersection, bool *none) {
  int n = 0;
  *none = false;
  for (uint32_t i = 0; i < o->n_kids; i++) {
    const object *k = o->kids[i];
    if (!k->ops) continue;
    if (!meets_box(o, i, r, tmin, tmax)) {
      if (intersection) {
        *none = true;
        return 0;
      }
      continue;
    }
    hit tmp[SHAPE_MAX_HITS];
    int m = object_all_hits(k, r, tmin, tmax, tmp, SHAPE_MAX_HITS);
    for (int j = 0; j < m && n < cap; j++) cand[n++] = (kid_hit){tmp[j], i};
  }
  qsort(cand, (size_t)n, sizeof *cand, by_t);
  return n;
}

/* Is the hit of child `kid` at p on the surface of the result? */
static bool keeps(const object *o, uint32_t kid, vec3 p, bool intersection) {
  for (uint32_t j = 0; j < o->n_kids; j++) {
    const object *k = o->kids[j];
    if (j == kid || !k->ops) continue;
    bool in = object_inside(k, p);
    if (intersection ? !in : in) return false;
  }
  return true;
}

/* Up to max hits of the result in (tmin, tmax), nearest first. */
static int filtered_hits(const object *o, const ray *r, double tmin,
                         double tmax, hit *out, int max, bool intersection) {
  kid_hit cand[SHAPE_MAX_HITS * 4];
  bool none;
  int n = gather(o, r, tmin, tmax, cand, (int)(sizeof cand / sizeof *cand),
                 intersection, &none);
  int m = 0;
  for (int i = 0; i < n && m < max; i++) {
    vec3 p = v3_madd(r->o, r->d, cand[i].h.t);
    if (keeps(o, cand[i].kid, p, intersection)) out[m++] = cand[i].h;
  }
  return m;
}

static bool intersection_intersect(const object *o, const ray *r, double tmin,
                                   double tmax, hit *h) {
  return filtered_hits(o, r, tmin, tmax, h, 1, true) == 1;
}

static int intersection_all_hits(const object *o, const ray *r, double tmin,
                                 double tmax, hit *out, int max) {
  return filtered_hits(o, r, tmin, tmax, out, max, true);
}

static bool intersection_inside(const object *o, vec3 p) {
  for (uint32_t i = 0; i < o->n_kids; i++)
    if (o->kids[i]->ops && !object_inside(o->kids[i], p)) return false;
  return true;
}

/* An intersection lies within every bounded child's box. */
static bool intersection_bounds(const object *o, bbox *b) {
  bool any = false;
  bbox acc = bbox_empty();
  for (uint32_t i = 0; i < o->n_kids; i++) {
    bbox kb;
    const object *k = o->kids[i];
    if (!k->ops || (k->flags & OBJ_INVERSE) || !object_bounds(k, &kb)) continue;
    acc = any ? bbox_intersect(acc, kb) : kb;
    any = true;
  }
  *b = acc;
  return any;
}

static bool merge_intersect(const object *o, const ray *r, double tmin,
                            double tmax, hit *h) {
  return filtered_hits(o, r, tmin, tmax, h, 1, false) == 1;
}

static int merge_all_hits(const object *o, const ray *r, double tmin,
                          double tmax, hit *out, int max) {
  return filtered_hits(o, r, tmin, tmax, out, max, false);
}

const shape_ops union_ops = {
    SHAPE_UNION, union_intersect, union_all_hits, union_inside,
    csg_normal,  union_bounds,    NULL,           NULL};
const shape_ops intersection_ops = {SHAPE_INTERSECTION,
                                    intersection_intersect,
                                    intersection_all_hits,
                                    intersection_inside,
                                    csg_normal,
                                    intersection_bounds,
                                    NULL,
                                    NULL};
const shape_ops merge_ops = {
    SHAPE_MERGE, merge_intersect, merge_all_hits, union_inside,
    csg_normal,  union_bounds,    NULL,           NULL};

void csg_prepare(arena *a, object *o) {
  for (uint32_t i = 0; i < o->n_kids; i++) csg_prepare(a, o->kids[i]);
  if (o->ops != &intersection_ops && o->ops != &merge_ops) return;
  object_more_of(a, o);
  object_more *m = o->more;
  m->kid_box = ARENA_ARRAY(a, bbox, o->n_kids ? o->n_kids : 1);
  m->kid_unbounded = ARENA_ARRAY(a, uint8_t, o->n_kids ? o->n_kids : 1);
  for (uint32_t i = 0; i < o->n_kids; i++) {
    const object *k = o->kids[i];
    /* an inverted child is everywhere but a hole: its box bounds nothing */
    bool bounded =
        k->ops && !(k->flags & OBJ_INVERSE) && object_bounds(k, &m->kid_box[i]);
    m->kid_unbounded[i] = !bounded;
  }
}
