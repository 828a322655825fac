/* Constructive solid geometry.  union { ... }: the children as one object.
 * Plain unions are split into their children for bounding (prepare); this
 * table serves unions inside other objects. */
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

/* Never called: a union reports the child that was hit. */
static vec3 union_normal(const object *o, vec3 p, const hit *h) {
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

const shape_ops union_ops = {SHAPE_UNION,  union_intersect, union_all_hits,
                             union_inside, union_normal,    union_bounds,
                             NULL,         NULL};
