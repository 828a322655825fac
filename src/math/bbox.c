#include "math/bbox.h"

/* Arvo's method (Graphics Gems 1990): each output interval is the sum of
 * the extreme products of the matrix entries with the input interval. */
bbox bbox_transform(const bbox *b, const mat43 *m) {
  if (bbox_is_empty(b)) return *b;
  double lo[3], hi[3];
  const double in_lo[3] = {b->lo.x, b->lo.y, b->lo.z};
  const double in_hi[3] = {b->hi.x, b->hi.y, b->hi.z};
  for (int j = 0; j < 3; j++) {
    lo[j] = hi[j] = m->m[3][j];
    for (int i = 0; i < 3; i++) {
      double a = m->m[i][j] * in_lo[i], c = m->m[i][j] * in_hi[i];
      lo[j] += a < c ? a : c;
      hi[j] += a < c ? c : a;
    }
  }
  bbox r = {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
  return r;
}
