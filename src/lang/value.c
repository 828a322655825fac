#include "lang/value.h"

#include <string.h>

static const char *const kind_names[VAL_KIND_COUNT] = {
#define VALUE_NAME(id, name) name,
    VALUE_KINDS(VALUE_NAME)
#undef VALUE_NAME
};

const char *value_kind_name(value_kind k) {
  return k < VAL_KIND_COUNT ? kind_names[k] : "value";
}

value value_vector(int dim, const double *c) {
  value v = {.kind = VAL_VECTOR, .dim = (uint8_t)dim};
  for (int i = 0; i < dim; i++) v.u.v[i] = c[i];
  return v;
}

value value_colour(double r, double g, double b, double f, double t) {
  value v = {.kind = VAL_COLOUR, .dim = 5};
  v.u.v[0] = r, v.u.v[1] = g, v.u.v[2] = b, v.u.v[3] = f, v.u.v[4] = t;
  return v;
}

void value_components(const value *v, int dim, double *out) {
  if (v->kind == VAL_FLOAT) {
    for (int i = 0; i < dim; i++) out[i] = v->u.v[0];
    return;
  }
  for (int i = 0; i < dim; i++) out[i] = i < v->dim ? v->u.v[i] : 0;
}

vec3 value_to_vec3(const value *v) {
  double c[3];
  if (v->kind == VAL_FLOAT && v->dim > 1) {
    /* a vector's member, first in a vector expression (value_plain) */
    for (int i = 0; i < 3; i++) c[i] = i < v->dim ? v->u.v[i] : 0;
    return v3(c[0], c[1], c[2]);
  }
  value_components(v, 3, c);
  return v3(c[0], c[1], c[2]);
}

rgbft value_to_rgbft(const value *v) {
  double c[5];
  value_components(v, 5, c);
  rgbft r = {c[0], c[1], c[2], c[3], c[4]};
  return r;
}
