#include "render/world.h"

#include <stdlib.h>
#include <string.h>

#include "render/camera.h"
#include "util/arena.h"

typedef struct flat {
  const object **inter;
  uint32_t n_inter, cap_inter;
  const object **objs;
  bbox *boxes;
  uint32_t n, cap;
  const object **inf;
  uint32_t n_inf, cap_inf;
} flat;

static void add_bounded(flat *f, const object *o, bbox b) {
  if (f->n == f->cap) {
    f->cap = f->cap ? f->cap * 2 : 256;
    f->objs = xrealloc(f->objs, f->cap * sizeof *f->objs);
    f->boxes = xrealloc(f->boxes, f->cap * sizeof *f->boxes);
  }
  f->objs[f->n] = o;
  f->boxes[f->n] = b;
  f->n++;
}

static void add_unbounded(flat *f, const object *o) {
  if (f->n_inf == f->cap_inf) {
    f->cap_inf = f->cap_inf ? f->cap_inf * 2 : 16;
    f->inf = xrealloc(f->inf, f->cap_inf * sizeof *f->inf);
  }
  f->inf[f->n_inf++] = o;
}

/* A plain union is only a group: its children go into the hierarchy one
 * by one (POV-Ray's split_union, on by default).  A union that is
 * clipped, bounded or inverted acts as a whole and stays one object. */
static void flatten(flat *f, arena *mem, object *o) {
  bool plain =
      !object_n_clip(o) && !object_n_bound(o) && !(o->flags & OBJ_INVERSE);
  if (o->ops == &union_ops && plain) {
    for (uint32_t i = 0; i < o->n_kids; i++) flatten(f, mem, o->kids[i]);
    return;
  }
  if (!o->ops) return; /* a light source */
  o->id = f->n + f->n_inf;
  csg_prepare(mem, o);
  if (o->interior) {
    if (f->n_inter == f->cap_inter) {
      f->cap_inter = f->cap_inter ? f->cap_inter * 2 : 16;
      f->inter = xrealloc(f->inter, f->cap_inter * sizeof *f->inter);
    }
    f->inter[f->n_inter++] = o;
  }
  bbox b;
  if (object_bounds(o, &b))
    add_bounded(f, o, b);
  else
    add_unbounded(f, o);
}

/* Tiles of the first-hit buffer, in pixels on a side: small enough that
 * a tile's list is short, large enough that the lists are few. */
#define FIRST_HIT_TILE 8

void world_build(world *w, scene *s) {
  world_build_with(w, s, &(world_setup){WORLD_BVH, false, 0, 0, false});
}

void world_build_with(world *w, scene *s, const world_setup *how) {
  world_accel accel = how->accel;
  memset(w, 0, sizeof *w);
  w->scene = s;
  w->accel = accel;
  flat f;
  memset(&f, 0, sizeof f);
  for (size_t i = 0; i < s->n_objects; i++) flatten(&f, &s->mem, s->objects[i]);
  if (accel == WORLD_GRID) {
    grid_build(&w->cells, f.objs, f.boxes, f.n);
  } else if (accel == WORLD_NONE) {
    w->bounded = f.objs;
    w->n_bounded = f.n;
    f.objs = NULL;
  } else if (how->aabb_only) {
    bvh_build_boxes_only(&w->tree, f.objs, f.boxes, f.n);
  } else {
    bvh_build(&w->tree, f.objs, f.boxes, f.n);
  }
  if (how->first_hit && camera_rays_share_origin(&s->cam)) {
    const camera *c = &s->cam;
    hitbuf_build(&w->first_hit, f.objs ? f.objs : w->bounded, f.boxes, f.n,
                 c->location, c->right, c->up, c->direction, how->width,
                 how->height, FIRST_HIT_TILE);
    w->use_first_hit = true;
  }
  w->unbounded = f.inf;
  w->n_unbounded = f.n_inf;
  w->n_objects = f.n + f.n_inf;
  w->with_interior = f.inter;
  w->n_with_interior = f.n_inter;
  w->lights = (const light *const *)s->lights;
  w->n_lights = (uint32_t)s->n_lights;
  free(f.objs);
  free(f.boxes);
}

void world_free(world *w) {
  bvh_free(&w->tree);
  grid_free(&w->cells);
  if (w->use_first_hit) hitbuf_free(&w->first_hit);
  free(w->bounded);
  free(w->unbounded);
  free(w->with_interior);
  memset(w, 0, sizeof *w);
}

/* Tests every object of a list, keeping the best hit by the tie rule. */
static bool test_all(const object *const *list, uint32_t n, const ray *r,
                     double tmin, double tmax, uint32_t skip, hit *h,
                     bool found) {
  for (uint32_t i = 0; i < n; i++) {
    hit tmp;
    const object *o = list[i];
    if (o->flags & skip) continue;
    double limit = found ? nextafter(h->t, INFINITY) : tmax;
    if (object_intersect(o, r, tmin, limit, &tmp) &&
        hit_before(&tmp, o, found ? h : NULL)) {
      tmp.top_id = o->id;
      *h = tmp;
      found = true;
    }
  }
  return found;
}

bool world_intersect(const world *w, const ray *r, double tmin, double tmax,
                     uint32_t skip, hit *h) {
  bool found;
  if (w->use_first_hit &&
      hitbuf_intersect(&w->first_hit, r, tmin, tmax, skip, h, &found))
    return test_all(w->unbounded, w->n_unbounded, r, tmin, tmax, skip, h,
                    found);
  switch (w->accel) {
  case WORLD_GRID:
    found = grid_intersect(&w->cells, r, tmin, tmax, skip, h);
    break;
  case WORLD_NONE:
    found = test_all(w->bounded, w->n_bounded, r, tmin, tmax, skip, h, false);
    break;
  default: found = bvh_intersect(&w->tree, r, tmin, tmax, skip, h); break;
  }
  return test_all(w->unbounded, w->n_unbounded, r, tmin, tmax, skip, h, found);
}
