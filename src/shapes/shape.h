/* The shape interface.  Every shape kind is a const table of functions;
 * the rest of the renderer sees only this table.  Shapes work in object
 * space: the object carries the ray in by its inverse transform and the
 * normal out by the inverse transpose (object.c), so a shape never sees a
 * transform.
 *
 * The direction of a ray given to a shape is not of unit length (it is
 * the world direction carried into object space); distances t are
 * therefore world distances, the same for every object. */
#ifndef SCRY_SHAPES_SHAPE_H
#define SCRY_SHAPES_SHAPE_H

#include <stdbool.h>

#include "math/bbox.h"
#include "math/vec.h"
#include "scene/scene.h"
#include "shapes/spline.h"

typedef struct ray {
  vec3 o, d;
} ray;

typedef struct hit {
  double t;
  const object *obj; /* the primitive hit */
  int part;          /* shape-specific: box face, ... */
  uint32_t top_id;   /* id of the prepared scene's object it belongs to */
} hit;

/* Shape kinds, in the order of the statistics table. */
#define SHAPE_KINDS(X)                                                         \
  X(SPHERE, "Sphere")                                                          \
  X(PLANE, "Plane")                                                            \
  X(BOX, "Box")                                                                \
  X(CYLINDER, "Cylinder")                                                      \
  X(CONE, "Cone")                                                              \
  X(DISC, "Disc")                                                              \
  X(QUADRIC, "Quadric")                                                        \
  X(TORUS, "Torus")                                                            \
  X(POLY, "Poly")                                                              \
  X(SUPERELLIPSOID, "Superellipsoid")                                          \
  X(OVUS, "Ovus")                                                              \
  X(TRIANGLE, "Triangle")                                                      \
  X(SMOOTH_TRIANGLE, "Smooth Triangle")                                        \
  X(POLYGON, "Polygon")                                                        \
  X(MESH, "Mesh")                                                              \
  X(PRISM, "Prism")                                                            \
  X(LATHE, "Lathe")                                                            \
  X(SOR, "Sor")                                                                \
  X(TEXT, "Text")                                                              \
  X(UNION, "CSG Union")                                                        \
  X(INTERSECTION, "CSG Intersection")                                          \
  X(MERGE, "CSG Merge")

typedef enum shape_kind {
#define SHAPE_ENUM(id, name) SHAPE_##id,
  SHAPE_KINDS(SHAPE_ENUM)
#undef SHAPE_ENUM
      SHAPE_KIND_COUNT
} shape_kind;

extern const char *const shape_kind_names[SHAPE_KIND_COUNT];

typedef struct shape_ops {
  shape_kind kind;
  /* Nearest hit with tmin < t < tmax; fills h->t and h->part (and h->obj
   * for CSG nodes, which report the child hit). */
  bool (*intersect)(const object *o, const ray *r, double tmin, double tmax,
                    hit *h);
  /* Every hit with tmin < t < tmax, ascending, at most max of them (for
   * CSG and transparent shadows); returns how many. */
  int (*all_hits)(const object *o, const ray *r, double tmin, double tmax,
                  hit *out, int max);
  /* Is p (object space) inside the solid? */
  bool (*inside)(const object *o, vec3 p);
  /* Outward normal at p (object space), not necessarily of unit length. */
  vec3 (*normal)(const object *o, vec3 p, const hit *h);
  /* Object-space bounds; false for an unbounded shape. */
  bool (*bounds)(const object *o, bbox *b);
  /* Folds t into the shape's own parameters when that is exact (a sphere
   * takes translations and uniform scales); false if it cannot. */
  bool (*absorb)(object *o, const xform *t);
  /* A copy of the shape data (for object { Id } copies). */
  void *(*copy)(arena *a, const void *shape);
} shape_ops;

/* Extruded and turned outlines (prism, lathe, text) find which side of
 * each segment is outside by testing a point this far off the segment's
 * middle, relative to the outline's size: far enough to be off the curve
 * in doubles, near enough to stay clear of the outline's other parts. */
#define OUTLINE_SIDE_PROBE 1e-7

/* An oriented box: the points q with lo[i] <= axis[i] . q <= hi[i] for
 * the three orthonormal axes. */
typedef struct shape_frame {
  vec3 axis[3];
  double lo[3], hi[3];
} shape_frame;

/* Operations only a few kinds have, kept out of shape_ops so that the
 * common table stays as it is; shape_extras_of finds them by kind (the
 * table is in object.c). */
typedef struct shape_extras {
  /* The textures at a hit, for shapes whose texture varies over the
   * surface (a mesh's triangles).  Writes up to SHAPE_MAX_TEXTURES
   * textures with their weights (summing to 1) and returns how many; 0
   * means the object's own texture.  p is in object space, as for
   * normal.  NULL: always the object's own. */
  int (*textures)(const object *o, vec3 p, const hit *h, const texture **tex,
                  double *weight);
  /* Moves the shape's own textures by t, applied after the object's
   * transform so far (object_transform calls it); NULL: none. */
  void (*move_textures)(arena *a, object *o, const xform *t);
  /* Calls fn with each of the shape's own textures (a mesh's triangles'),
   * for what the scene calls for (render/plan.c); NULL: none. */
  void (*each_texture)(const object *o,
                       void (*fn)(void *data, const texture *t), void *data);
  /* The surface's uv coordinates at a hit p (object space), for
   * uv_mapping; false where there are none.  NULL: the shape has no uv
   * (textures using uv_mapping then see the point (0, 0, 0)). */
  bool (*uv)(const object *o, vec3 p, const hit *h, double *u, double *v);
  /* A sphere in object space that contains every hit the shape reports,
   * tighter than the one around its box (accel/bound.c).  NULL: the
   * sphere around the box. */
  void (*sphere)(const object *o, vec3 *centre, double *radius);
  /* An oriented box in object space that contains every hit, for shapes
   * whose box in object space is loose (a cylinder along a diagonal).
   * NULL: the object-space box. */
  void (*frame)(const object *o, shape_frame *f);
} shape_extras;

extern const shape_extras mesh_extras, sphere_extras, box_extras, torus_extras,
    ovus_extras, cone_extras;
/* The extras of a kind, NULL for most. */
const shape_extras *shape_extras_of(shape_kind k);

/* The most textures a shape blends at one point (a mesh triangle's three
 * corner textures). */
#define SHAPE_MAX_TEXTURES 3

extern const shape_ops sphere_ops, plane_ops, box_ops;
extern const shape_ops union_ops, intersection_ops, merge_ops;
extern const shape_ops cylinder_ops, cone_ops, disc_ops, quadric_ops;
extern const shape_ops torus_ops, poly_ops, superellipsoid_ops, ovus_ops;
extern const shape_ops triangle_ops, smooth_triangle_ops, polygon_ops;
extern const shape_ops mesh_ops, prism_ops, lathe_ops, sor_ops, text_ops;

/* The largest number of hits one ray collects from one object for CSG; a
 * ray crossing more surfaces than this in one object loses the farthest. */
#define SHAPE_MAX_HITS 64

/* Constructors: the evaluator's builders call these. */
object *sphere_new(arena *a, vec3 centre, double radius);
object *plane_new(arena *a, vec3 normal, double distance);
object *box_new(arena *a, vec3 c1, vec3 c2);
/* A cone whose radii are equal is a cylinder (and counted as one). */
object *cone_new(arena *a, vec3 base, double r1, vec3 cap, double r2,
                 bool cylinder);
/* `open` on a cylinder, cone or prism; false for shapes that have no caps. */
bool shape_set_open(object *o);
bool prism_set_open(object *o);
bool lathe_set_sturm(object *o, bool on);
bool sor_set_open(object *o);
bool sor_set_sturm(object *o, bool on);
/* sor: n_points <r, y> pairs, heights increasing; NULL and *why when the
 * points do not make one. */
object *sor_new(arena *a, const double *ry, uint32_t n_points,
                const char **why);
/* `sturm` on shapes solved by polynomials; false where it means nothing. */
bool shape_set_sturm(object *o, bool on);
object *disc_new(arena *a, vec3 centre, vec3 normal, double radius,
                 double hole);
/* prism: n_points <x, z> pairs in xz joined by the spline kind into
 * closed outlines (linear: *unclosed says the last one was not, and it is
 * closed here, as POV-Ray does); conic: swept from the origin instead of
 * straight.  NULL when a curved spline runs out of points. */
object *prism_new(arena *a, double y1, double y2, bool conic, spline_kind kind,
                  const double *xz, uint32_t n_points, bool *unclosed);
/* lathe: n_points <r, y> pairs joined by the spline kind, the curve
 * turned about the y axis; NULL when the points do not make a segment
 * (too few, or a bezier count not a multiple of 4). */
object *lathe_new(arena *a, spline_kind kind, const double *ry,
                  uint32_t n_points);
object *quadric_new(arena *a, const double coef[10]);
/* text: the n characters (Unicode code points) of a string in font f,
 * laid out as POV-Ray lays them out (text.c), extruded from z = 0 to
 * thickness, each glyph k moved by k times offset's x and y.  NULL with
 * a message in err when a glyph's data are broken. */
struct ttf_font;
object *text_new(arena *a, const struct ttf_font *f, const uint32_t *codes,
                 uint32_t n, double thickness, vec3 offset, char *err,
                 size_t err_size);
/* torus { major, minor }: about the y axis (radii taken as |r|). */
object *torus_new(arena *a, double major, double minor);
/* poly, cubic (order 3) and quartic (order 4): coef holds
 * poly_term_count(order) coefficients in POV-Ray's order; the caller has
 * checked 2 <= order <= POLY_MAX_ORDER (POV-Ray's limit). */
#define POLY_MAX_ORDER 35
int poly_term_count(int order);
object *poly_new(arena *a, int order, const double *coef);
/* superellipsoid { <e, n> }: the caller has checked e, n > 0. */
object *superellipsoid_new(arena *a, double e, double n);
/* ovus { bottom, top }: the caller has checked 0 <= top < 2 bottom. */
object *ovus_new(arena *a, double bottom, double top);
/* triangle { p0, p1, p2 } and smooth_triangle (with unit or zero vertex
 * normals n); *degenerate tells the caller whether POV-Ray would warn
 * (zero area, or smooth normals not all on one side): such a triangle is
 * never hit. */
object *triangle_new(arena *a, const vec3 p[3], bool *degenerate);
object *smooth_triangle_new(arena *a, const vec3 p[3], const vec3 n[3],
                            bool *degenerate);
/* A CSG node; kids are added with csg_add (builders only). */
object *csg_new(arena *a, const shape_ops *ops);
void csg_add(arena *a, object *csg, object *kid);
/* Before rendering: caches the children's boxes of intersections and
 * merges, so that rays skip children they cannot meet; makes unions
 * that are inverted or inside an inverted node merges, and turns round
 * the normals of primitives inverted an odd number of times
 * (OBJ_NORMAL_FLIP), as POV-Ray's inversion does (csg.c). */
void csg_prepare(arena *a, object *o);
object *object_new(arena *a, const shape_ops *ops, void *shape);
/* Deep copy of an object tree (shapes are shared when immutable). */
object *object_copy(arena *a, const object *o);
/* Applies t to the object, its children, its textures and its light. */
void object_transform(arena *a, object *o, const xform *t);

/* World-space operations (object.c). */
bool object_intersect(const object *o, const ray *r, double tmin, double tmax,
                      hit *h);
int object_all_hits(const object *o, const ray *r, double tmin, double tmax,
                    hit *out, int max);
/* A shape's all_hits built from its intersect: hit after hit, each search
 * starting past the last (for shapes whose hits come out one by one). */
int shape_hits_by_stepping(const object *o, const ray *r, double tmin,
                           double tmax, hit *out, int max);
/* Keeps the hits in (tmin, tmax), sorts them and writes at most max. */
int shape_emit_hits(hit *cand, int n, double tmin, double tmax, hit *out,
                    int max);
/* For shapes that find all their crossings of a ray at once, unsorted
 * (at most max of them): the nearest, and all of them in order, as the
 * intersect and all_hits of the shape table want them. */
typedef int (*shape_crossings_fn)(const object *o, const ray *r, double tmin,
                                  double tmax, hit *out, int max);
bool shape_nearest_crossing(shape_crossings_fn crossings, const object *o,
                            const ray *r, double tmin, double tmax, hit *h);
int shape_sorted_crossings(shape_crossings_fn crossings, const object *o,
                           const ray *r, double tmin, double tmax, hit *out,
                           int max);
vec3 object_normal(const object *o, vec3 p, const hit *h);
bool object_inside(const object *o, vec3 p);
/* World bounds; false for unbounded objects. */
bool object_bounds(const object *o, bbox *b);
/* The textures at a hit p (world space) of o and their weights, as the
 * shape's textures hook gives them; 0 when o's own texture applies. */
int object_textures(const object *o, vec3 p, const hit *h, const texture **tex,
                    double *weight);
/* The uv coordinates at a hit p (world space) of o, as the shape's uv
 * hook gives them; false when the shape has none. */
bool object_uv(const object *o, vec3 p, const hit *h, double *u, double *v);
/* A texture moved by t (the same texture when moving changes nothing),
 * for shapes that keep textures of their own. */
texture *object_texture_moved(arena *a, texture *tex, const xform *t);

/* The tie rule: does hit a, on the object `top` of the prepared scene
 * that produced it, come before the best hit so far (NULL for none)?
 * Nearer wins; at the same distance the object earlier in the scene. */
static inline bool hit_before(const hit *a, const object *top,
                              const hit *best) {
  if (!best) return true;
  if (a->t != best->t) return a->t < best->t;
  return top->id > best->top_id;
}

/* Per-thread intersection test counters by shape kind (render/stats). */
void shape_count_test(shape_kind k, bool hit);

#endif
