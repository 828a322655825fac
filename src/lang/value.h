/* Values of the scene language.  A value is small and copied by value:
 * numbers and vectors inline, everything heavier by pointer to data that
 * is immutable once bound (the evaluator copies before modifying). */
#ifndef SCRY_LANG_VALUE_H
#define SCRY_LANG_VALUE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "math/vec.h"
#include "math/xform.h"
#include "scene/scene.h"

/* Value kinds with the names used in messages.  The order is fixed: the
 * token source maps each kind to the identifier token the parser sees. */
#define VALUE_KINDS(X)                                                         \
  X(NONE, "nothing")                                                           \
  X(FLOAT, "float")                                                            \
  X(VECTOR, "vector")                                                          \
  X(COLOUR, "color")                                                           \
  X(STRING, "string")                                                          \
  X(OBJECT, "object")                                                          \
  X(TEXTURE, "texture")                                                        \
  X(PIGMENT, "pigment")                                                        \
  X(FINISH, "finish")                                                          \
  X(INTERIOR, "interior")                                                      \
  X(TRANSFORM, "transform")                                                    \
  X(CAMERA, "camera")                                                          \
  X(ARRAY, "array")                                                            \
  X(FUNCTION, "function")                                                      \
  X(FNPARAM, "function parameter")                                             \
  X(FILE, "file")                                                              \
  X(MACRO, "macro")                                                            \
  X(NORMAL, "normal")                                                          \
  X(COLOUR_MAP, "color_map")                                                   \
  X(PIGMENT_MAP, "pigment_map")                                                \
  X(NORMAL_MAP, "normal_map")                                                  \
  X(TEXTURE_MAP, "texture_map")                                                \
  X(SLOPE_MAP, "slope_map")                                                    \
  X(MATERIAL, "material")                                                      \
  X(SKY_SPHERE, "sky_sphere")                                                  \
  X(FOG, "fog")                                                                \
  X(SPLINE, "spline")

typedef enum value_kind {
#define VALUE_ENUM(id, name) VAL_##id,
  VALUE_KINDS(VALUE_ENUM)
#undef VALUE_ENUM
      VAL_KIND_COUNT
} value_kind;

/* A string: immutable, NUL-terminated, with its length. */
typedef struct vstring {
  size_t len;
  char s[];
} vstring;

struct macro_def;
struct fn_code;
struct vfile;

/* An array of up to five dimensions, stored flat in row-major order.  An
 * element of kind VAL_NONE has not been given a value yet. */
#define ARRAY_MAX_DIMS 5
typedef struct varray {
  int ndims;
  uint32_t dims[ARRAY_MAX_DIMS];
  size_t n;
  struct value *elem;
} varray;

typedef struct value {
  uint8_t kind; /* value_kind */
  uint8_t dim;  /* VAL_VECTOR: 2..5 components; VAL_COLOUR: 5 */
  union {
    double v[5]; /* VAL_FLOAT uses v[0] */
    const vstring *str;
    object *obj;
    texture *tex;
    const pigment *pig;
    const finish *fin;
    const tnormal *nor;
    const blend_map *map; /* the map kinds */
    const material *mat;
    const interior *inter;
    const xform *xf;
    const camera *cam;
    const sky_sphere *sky;
    const fog *fog;
    const struct macro_def *macro;
    varray *arr;
    const struct fn_code *fn;
    const struct vspline *spl;
    struct vfile *file;
  } u;
} value;

const char *value_kind_name(value_kind k);

static inline value value_float(double f) {
  value v = {.kind = VAL_FLOAT, .dim = 1};
  v.u.v[0] = f;
  return v;
}

/* A float made by a member of a vector (V.y) keeps, in dim and u.v[1..],
 * the rest of the vector: where POV-Ray reads a vector (a position, a
 * direction, vlength's argument ...) and such a float comes first in the
 * expression, it reads that vector with the member in its first place
 * (<1, 2, 3>.y as <2, 2, 3>), as POV-Ray 3.7 does; an operator with a
 * float on its right, or a unary one, changes the first component only.
 * Everywhere else it is the float, and so it is in parentheses.  A
 * stored value is always the float alone. */
static inline value value_plain(value v) {
  if (v.kind == VAL_FLOAT) v.dim = 1;
  return v;
}
value value_vector(int dim, const double *c);
static inline value value_vec3(vec3 a) {
  double c[3] = {a.x, a.y, a.z};
  return value_vector(3, c);
}
value value_colour(double r, double g, double b, double f, double t);
/* A user's number as an integer, truncated toward zero and saturated to the
   range of long (NaN becomes 0): the conversion a cast would leave undefined.
 */
static inline long value_to_long(double d) {
  if (!(d == d)) return 0;
  if (d >= 9.2e18) return 9200000000000000000L;
  if (d <= -9.2e18) return -9200000000000000000L;
  return (long)d;
}
static inline int value_to_int(double d) {
  long l = value_to_long(d);
  return l > 2147483647L ? 2147483647 : l < -2147483647L ? -2147483647 : (int)l;
}
/* Whether b may join an array whose elements are like a: POV-Ray's arrays
 * hold one kind of value (vectors of one size). */
static inline bool value_same_kind(const value *a, const value *b) {
  return a->kind == b->kind && (a->kind != VAL_VECTOR || a->dim == b->dim);
}
static inline bool value_is_numeric(const value *v) {
  return v->kind == VAL_FLOAT || v->kind == VAL_VECTOR || v->kind == VAL_COLOUR;
}

/* Promotion as POV-Ray does it: a float fills every component; a shorter
 * vector is padded with zeros.  The value must be numeric. */
void value_components(const value *v, int dim, double *out);
vec3 value_to_vec3(const value *v);
/* Colour from a numeric value: a float fills all five components, a
 * vector is padded with zeros (POV-Ray's promotion). */
rgbft value_to_rgbft(const value *v);

#endif
