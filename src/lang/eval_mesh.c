/* The evaluator's part for triangles, polygons and meshes (eval_mesh.h).
 * The rules and messages follow POV-Ray 3.7's parser (Parse_Triangle,
 * Parse_Smooth_Triangle, Parse_Polygon, Parse_Mesh, Parse_Mesh2): what
 * it rejects is an error here, what it warns about a warning. */
#include "lang/eval_mesh.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "lang/eval.h"
#include "lang/expr.h"
#include "lang/lang.h"
#include "lang/lex.h"
#include "lang/source.h"
#include "parser.h"
#include "shapes/mesh.h"
#include "shapes/polygon.h"
#include "shapes/triangle.h"

/* POV-Ray's EPSILON: a mesh normal whose every component is smaller is
 * zero (and replaced), and mesh vertex normals closer than this (squared
 * difference) make a flat triangle. */
#define MESH_EPSILON 1e-10

/* ---- triangle, smooth_triangle ---------------------------------------- */

object *eval_triangle(lang *L, ast *node) {
  bool smooth = node->kind == K_SMOOTH_TRIANGLE;
  vec3 p[3], n[3];
  for (int k = 0; k < 3; k++) {
    int i = smooth ? 2 * k : k;
    p[k] = expr_get_vec3(L, &node->v[i], node->vloc[i], "a triangle's corner");
    if (smooth)
      n[k] = expr_get_vec3(L, &node->v[i + 1], node->vloc[i + 1],
                           "a smooth_triangle's normal");
  }
  bool degenerate;
  object *o = smooth ? smooth_triangle_new(L->mem, p, n, &degenerate)
                     : triangle_new(L->mem, p, &degenerate);
  if (!degenerate) return o;
  bool zero = false;
  for (int k = 0; smooth && k < 3; k++) zero |= v3_len(n[k]) == 0;
  if (tri_degenerate(p[0], p[1], p[2]))
    diag_warning(node->loc, "degenerate triangle: its corners are on one "
                            "line, so it is never hit (POV-Ray warns too)");
  else if (zero)
    diag_warning(node->loc, "degenerate smooth_triangle: a normal is the "
                            "zero vector, so it is never hit (as in POV-Ray)");
  else
    diag_warning(node->loc,
                 "degenerate smooth_triangle: its normals are not all on one "
                 "side of it, so POV-Ray never shows it; nor does scry");
  return o;
}

/* ---- polygon ---------------------------------------------------------- */

object *eval_polygon(lang *L, ast *node) {
  double c = expr_get_float(L, &node->v[0], node->vloc[0],
                            "the number of points of a polygon");
  long want = value_to_long(c);
  ast *list = node->kids;
  uint32_t got = 0;
  for (ast *k = list->kids; k; k = k->next) got++;
  if (want < 3) {
    diag_error(node->vloc[0], "a polygon needs at least 3 points, not %ld",
               want);
    return NULL;
  }
  if ((long)got != want) {
    diag_error(got < want ? node->loc : node->vloc[0],
               "this polygon says it has %ld points but gives %u", want, got);
    return NULL;
  }
  vec3 *pts = arena_alloc(&L->ast_mem, (got + 1) * sizeof *pts);
  uint32_t n = 0;
  for (ast *k = list->kids; k; k = k->next)
    pts[n++] = expr_get_vec3(L, &k->v[0], k->loc, "a polygon's point");
  if (polygon_close(pts, &n))
    diag_warning(node->loc, "polygon not closed: closing it with its first "
                            "point, as POV-Ray does");
  bool degenerate;
  object *o = polygon_new(L->mem, pts, n, &degenerate);
  if (degenerate)
    diag_warning(node->loc, "the points of this polygon are all on one line "
                            "or not all in one plane: it is never hit (as in "
                            "POV-Ray)");
  return o;
}

/* ---- Meshes being read ------------------------------------------------ */

/* mesh2's sections in the order POV-Ray reads them: the vectors (any
 * order), texture_list, face_indices, then the index lists (any order)
 * and inside_vector. */
enum { PHASE_VECTORS, PHASE_TEXTURES, PHASE_FACES, PHASE_INSIDE };

typedef struct mesh_parse {
  struct mesh_parse *prev;
  mesh_build *b;
  bool mesh2;
  bool failed; /* an error was reported: the mesh makes no object */
  srcloc at;
  bool zero_normal_warned;
  /* mesh2: the section being read (its keyword), its count and progress */
  int section, phase;
  uint32_t want, got;
  bool too_many; /* reported once per section */
  bool seen_vertices, seen_normals, seen_uvs, seen_faces;
  bool seen_normal_indices, seen_uv_indices;
  /* face_indices: texture indices read after the current face (-1: no
   * face yet), and where that face was */
  int tex_after;
  srcloc face_at;
  /* the faces face_indices gave (its count, once it is complete: a
     shorter list is an error), and the room in the texture indices */
  uint32_t n_faces, cap_ft;
  /* mesh: the triangle being read */
  arena_mark tri_mark;
  bool tri_uv;
  double uv[3][2];
  int tri_n_tex;
  texture *tri_tex[3];
  /* a texture_list item's AST, released once evaluated */
  arena_mark tex_mark;
} mesh_parse;

static const char *plural(uint32_t n) {
  return n == 1 ? "" : "s";
}

static void fail(mesh_parse *m) {
  m->failed = true;
}

void eval_mesh_begin(lang *L, bool mesh2, srcloc at) {
  mesh_parse *m = xcalloc(1, sizeof *m);
  m->prev = L->mesh;
  m->b = mesh_build_new();
  m->mesh2 = mesh2;
  m->at = at;
  m->tex_after = -1;
  L->mesh = m;
}

static void pop(lang *L) {
  mesh_parse *m = L->mesh;
  L->mesh = m->prev;
  mesh_build_free(m->b);
  free(m);
}

void eval_mesh_abandon(lang *L) {
  while (L->mesh) pop(L);
}

void eval_mesh_inside(lang *L, value v, srcloc at) {
  mesh_parse *m = L->mesh;
  if (!m) return;
  if (m->mesh2) m->phase = PHASE_INSIDE;
  m->b->inside = expr_get_vec3(L, &v, at, "inside_vector");
}

static bool zero_normal(vec3 n) {
  return fabs(n.x) < MESH_EPSILON && fabs(n.y) < MESH_EPSILON &&
         fabs(n.z) < MESH_EPSILON;
}

/* A normal as given, normalised; a zero one made <1, 0, 0> (its other
 * components are all but zero), as POV-Ray does. */
static vec3 normal_value(vec3 n) {
  if (zero_normal(n)) n.x = 1;
  return v3_norm(n);
}

/* A mesh normal as POV-Ray takes it: the zero vector becomes <1, 0, 0>
 * (with a warning, once per mesh), then it is made of unit length. */
static vec3 mesh_normal(mesh_parse *m, vec3 n, srcloc at) {
  if (zero_normal(n)) {
    if (!m->zero_normal_warned)
      diag_warning(at,
                   "a normal vector in a %s cannot be zero: changing it "
                   "to <1, 0, 0>, as POV-Ray does",
                   m->mesh2 ? "mesh2" : "mesh");
    m->zero_normal_warned = true;
  }
  return normal_value(n);
}

/* ---- mesh { triangle {...} smooth_triangle {...} } -------------------- */

void eval_mesh_triangle_begin(lang *L) {
  mesh_parse *m = L->mesh;
  if (!m) return;
  m->tri_mark = arena_save(&L->ast_mem);
  m->tri_uv = false;
  m->tri_n_tex = 0;
}

void eval_mesh_triangle_uv(lang *L, const value *uv, const srcloc *at) {
  mesh_parse *m = L->mesh;
  if (!m) return;
  for (int k = 0; k < 3; k++) {
    if (!value_is_numeric(&uv[k])) {
      diag_error(at[k], "a uv vector must be a vector, not a %s",
                 value_kind_name((value_kind)uv[k].kind));
      fail(m);
      return;
    }
    value_components(&uv[k], 2, m->uv[k]);
  }
  m->tri_uv = true;
}

void eval_mesh_triangle_texture(lang *L, const value *t, int n, srcloc at) {
  mesh_parse *m = L->mesh;
  (void)at;
  if (!m) return;
  for (int k = 0; k < n; k++) m->tri_tex[k] = t[k].u.tex;
  m->tri_n_tex = n;
}

/* The flat-or-smooth rule of POV-Ray's mesh: smooth only when the unit
 * normals differ. */
static bool normals_differ(const vec3 n[3]) {
  vec3 d1 = v3_sub(n[0], n[1]), d2 = v3_sub(n[0], n[2]);
  return v3_dot(d1, d1) > MESH_EPSILON || v3_dot(d2, d2) > MESH_EPSILON;
}

static void add_triangle(mesh_parse *m, const vec3 p[3], const vec3 *n) {
  mesh_build *b = m->b;
  uint32_t vi[3], ni[3], uvi[3];
  int32_t tex[3] = {-1, -1, -1};
  for (int k = 0; k < 3; k++) vi[k] = mesh_build_vertex(b, p[k]);
  if (n)
    for (int k = 0; k < 3; k++) ni[k] = mesh_build_normal(b, n[k]);
  if (m->tri_uv)
    for (int k = 0; k < 3; k++)
      uvi[k] = mesh_build_uv(b, m->uv[k][0], m->uv[k][1]);
  for (int k = 0; k < m->tri_n_tex; k++)
    tex[k] = (int32_t)mesh_build_texture(b, m->tri_tex[k]);
  mesh_build_face(b, vi, n ? ni : NULL, m->tri_uv ? uvi : NULL, tex);
}

void eval_mesh_triangle(lang *L, const value *v, const srcloc *at, bool smooth,
                        srcloc where) {
  mesh_parse *m = L->mesh;
  (void)where;
  if (!m) return;
  vec3 p[3], n[3];
  for (int k = 0; k < 3; k++) {
    int i = smooth ? 2 * k : k;
    p[k] = expr_get_vec3(L, &v[i], at[i], "a triangle's corner");
    if (smooth)
      n[k] = mesh_normal(
          m, expr_get_vec3(L, &v[i + 1], at[i + 1], "a triangle's normal"),
          at[i + 1]);
  }
  /* POV-Ray drops a zero-area triangle of a mesh without a word */
  if (!tri_degenerate(p[0], p[1], p[2]))
    add_triangle(m, p, smooth && normals_differ(n) ? n : NULL);
  arena_release(&L->ast_mem, m->tri_mark);
}

/* ---- mesh2 sections --------------------------------------------------- */

static const char *section_name(int kw) {
  return lex_keyword_name(kw);
}

static int phase_of(int kw) {
  switch (kw) {
  case K_VERTEX_VECTORS:
  case K_NORMAL_VECTORS:
  case K_UV_VECTORS: return PHASE_VECTORS;
  case K_TEXTURE_LIST: return PHASE_TEXTURES;
  default: return PHASE_FACES;
  }
}

/* Where a section may come, as POV-Ray reads them; false (reported)
 * when it is out of place. */
static bool section_in_order(mesh_parse *m, int kw, srcloc at) {
  int phase = phase_of(kw);
  bool index_list = kw == K_NORMAL_INDICES || kw == K_UV_INDICES;
  bool ok = index_list             ? m->seen_faces && m->phase == PHASE_FACES
            : kw == K_FACE_INDICES ? !m->seen_faces && m->phase <= phase
                                   : m->phase <= phase;
  if (ok) {
    m->phase = phase;
    return true;
  }
  if (index_list && !m->seen_faces)
    diag_error(at, "%s comes after face_indices in a mesh2", section_name(kw));
  else if (kw == K_FACE_INDICES && m->seen_faces)
    diag_error(at, "a mesh2 has only one face_indices");
  else
    diag_error(at, "%s comes before %s in a mesh2", section_name(kw),
               m->phase == PHASE_INSIDE  ? "inside_vector"
               : m->phase == PHASE_FACES ? "face_indices"
                                         : "texture_list");
  fail(m);
  return false;
}

/* Repeated vector lists: POV-Ray warns and keeps the last. */
static void repeated(bool *seen, int kw, srcloc at) {
  if (*seen)
    diag_warning(at,
                 "duplicate %s block; ignoring the previous one (as "
                 "POV-Ray does)",
                 section_name(kw));
  *seen = true;
}

/* A per-face index array, all "none" until given. */
static uint32_t (*face_array(uint32_t n))[3] {
  uint32_t(*a)[3] = xmalloc((size_t)(n ? n : 1) * sizeof *a);
  for (uint32_t i = 0; i < n; i++) a[i][0] = a[i][1] = a[i][2] = MESH_NONE;
  return a;
}

/* normal_indices or uv_indices after its count n (face_indices is
 * complete); false (reported) when wrong, with POV-Ray's reasons. */
static bool open_index_list(mesh_parse *m, int kw, uint32_t n, srcloc at) {
  mesh_build *b = m->b;
  switch (kw) {
  case K_NORMAL_INDICES:
    if (!m->seen_normals) {
      diag_error(at, "normal_indices needs normal_vectors before face_indices "
                     "in a mesh2");
      return false;
    }
    if (m->seen_normal_indices) {
      diag_error(at, "only one normal_indices section is allowed in a mesh2");
      return false;
    }
    if (n > m->n_faces) {
      diag_error(at,
                 "normal_indices lists %u faces, more than the %u of "
                 "face_indices",
                 n, m->n_faces);
      return false;
    }
    m->seen_normal_indices = true;
    b->fn = face_array(m->n_faces);
    return true;
  case K_UV_INDICES:
    if (m->seen_uv_indices) {
      diag_error(at, "only one uv_indices section is allowed in a mesh2");
      return false;
    }
    if (n != m->n_faces) {
      diag_error(at, "uv_indices must list every face (%u), not %u", m->n_faces,
                 n);
      return false;
    }
    m->seen_uv_indices = true;
    b->fuv = face_array(m->n_faces);
    return true;
  }
  return false;
}

/* Opens the list after its count n; false (reported) when the count is
 * wrong for it, with POV-Ray's reasons. */
static bool open_section(mesh_parse *m, int kw, uint32_t n, srcloc at) {
  mesh_build *b = m->b;
  switch (kw) {
  case K_VERTEX_VECTORS:
    if (n == 0) {
      diag_error(at, "a mesh2 needs at least one vertex");
      return false;
    }
    repeated(&m->seen_vertices, kw, at);
    b->n_v = 0;
    mesh_build_reserve(b, n, 0, 0, 0);
    return true;
  case K_NORMAL_VECTORS:
    repeated(&m->seen_normals, kw, at);
    b->n_n = 0;
    mesh_build_reserve(b, 0, n, 0, 0);
    return true;
  case K_UV_VECTORS:
    repeated(&m->seen_uvs, kw, at);
    b->n_uv = 0;
    mesh_build_reserve(b, 0, 0, n, 0);
    return true;
  case K_TEXTURE_LIST: return true;
  case K_FACE_INDICES:
    if (!m->seen_vertices) {
      diag_error(at, "face_indices needs vertex_vectors before it in a mesh2");
      return false;
    }
    if (n == 0) {
      diag_error(at, "a mesh2 needs at least one face");
      return false;
    }
    m->seen_faces = true;
    m->n_faces = n;
    mesh_build_reserve(b, 0, 0, 0, n);
    return true;
  case K_NORMAL_INDICES:
  case K_UV_INDICES:
    /* the faces given, not a count that may be wrong: a huge count must
       not ask for memory (the error was reported at face_indices) */
    if (m->failed) return false;
    m->n_faces = b->n_f;
    return open_index_list(m, kw, n, at);
  }
  return false;
}

void eval_mesh2_section(lang *L, int kw, value count, srcloc at) {
  mesh_parse *m = L->mesh;
  if (!m) return;
  m->section = 0;
  long n = value_to_long(
      expr_get_float(L, &count, at, "the number of items of a mesh2 list"));
  if (n < 0 || n > (long)(UINT32_MAX / 2)) {
    diag_error(at, "a mesh2 list cannot have %ld items", n);
    fail(m);
    return;
  }
  if (!section_in_order(m, kw, at)) return;
  if (!open_section(m, kw, (uint32_t)n, at)) {
    fail(m);
    return;
  }
  m->section = kw;
  m->want = (uint32_t)n;
  m->got = 0;
  m->too_many = false;
  m->tex_after = -1;
}

/* What a face, normal or uv index refers to, for messages. */
typedef struct index_kind {
  const char *one, *many; /* "vertex", "vertices" */
} index_kind;

static const index_kind VERTEX_INDEX = {"vertex", "vertices"},
                        NORMAL_INDEX = {"normal", "normals"},
                        UV_INDEX = {"uv vector", "uv vectors"};

/* An index of a face, normal or uv list, truncated as POV-Ray does;
 * reported when not in [0, limit). */
/* An index as given, truncated as POV-Ray does (in *i); whether it is
 * in [0, limit). */
static bool index_in(double c, uint32_t limit, long *i) {
  *i = value_to_long(c);
  return *i >= 0 && (unsigned long)*i < limit;
}

static uint32_t list_index(mesh_parse *m, double c, uint32_t limit,
                           const index_kind *what, srcloc at) {
  long i;
  if (index_in(c, limit, &i)) return (uint32_t)i;
  if (!m->failed)
    diag_error(at,
               "%s index %ld is out of range: this mesh2 has %u %s (0 "
               "to %ld)",
               what->one, i, limit, limit == 1 ? what->one : what->many,
               (long)limit - 1);
  fail(m);
  return 0;
}

static void index_triple(mesh_parse *m, const double c[3], uint32_t limit,
                         const index_kind *what, srcloc at, uint32_t out[3]) {
  for (int k = 0; k < 3; k++) out[k] = list_index(m, c[k], limit, what, at);
}

/* A face's texture indices: one, or one per corner. */
static void check_face_textures(mesh_parse *m) {
  if (m->tex_after != 2) return;
  diag_error(m->face_at, "a face of a mesh2 takes one texture index or "
                         "three (one per corner), not two");
  fail(m);
}

/* Texture indices for every face read so far, -1 (none) until given;
 * grown with the faces, never to a count that may be wrong. */
static void texture_room(mesh_parse *m) {
  mesh_build *b = m->b;
  if (b->n_f <= m->cap_ft) return;
  uint32_t cap = b->cap_f > b->n_f ? b->cap_f : b->n_f;
  b->ft = xrealloc(b->ft, (size_t)cap * sizeof *b->ft);
  memset(b->ft + m->cap_ft, 0xff, (size_t)(cap - m->cap_ft) * sizeof *b->ft);
  m->cap_ft = cap;
}

/* A float after a face is one of its texture indices (up to three), as
 * POV-Ray reads it; true when v was one. */
static bool face_texture(mesh_parse *m, const value *v, srcloc at) {
  if (v->kind != VAL_FLOAT || m->tex_after < 0 || m->tex_after >= 3)
    return false;
  mesh_build *b = m->b;
  texture_room(m);
  long t = value_to_long(v->u.v[0]);
  if (t < 0 || (unsigned long)t >= b->n_tex) {
    if (!m->failed)
      diag_error(at,
                 "texture index %ld is out of range: this mesh2's "
                 "texture_list has %u texture%s",
                 t, b->n_tex, plural(b->n_tex));
    fail(m);
    t = 0;
  }
  b->ft[b->n_f - 1][m->tex_after++] = (int32_t)t;
  return true;
}

/* More items than the count: said once, at the first extra one. */
static bool room_for_item(mesh_parse *m, srcloc at) {
  if (m->got < m->want) return true;
  if (!m->too_many)
    diag_error(at, "%s has more items than its count, %u",
               section_name(m->section), m->want);
  m->too_many = true;
  fail(m);
  return false;
}

/* An item, its components padded to three. */
static void vector_item(mesh_parse *m, const double c[3], srcloc at) {
  mesh_build *b = m->b;
  vec3 p = v3(c[0], c[1], c[2]);
  switch (m->section) {
  case K_VERTEX_VECTORS: mesh_build_push_vertex(b, p); break;
  case K_NORMAL_VECTORS:
    mesh_build_push_normal(b, mesh_normal(m, p, at));
    break;
  case K_UV_VECTORS: mesh_build_push_uv(b, c[0], c[1]); break;
  case K_FACE_INDICES: {
    check_face_textures(m);
    uint32_t f[3];
    index_triple(m, c, b->n_v, &VERTEX_INDEX, at, f);
    mesh_build_push_face(b, f);
    m->tex_after = 0;
    m->face_at = at;
    break;
  }
  case K_NORMAL_INDICES:
    index_triple(m, c, b->n_n, &NORMAL_INDEX, at, b->fn[m->got]);
    break;
  case K_UV_INDICES:
    /* POV-Ray gives a mesh without uv vectors one, <0, 0> */
    index_triple(m, c, b->n_uv ? b->n_uv : 1, &UV_INDEX, at, b->fuv[m->got]);
    break;
  }
  m->got++;
}

void eval_mesh2_item(lang *L, const value *v, srcloc at) {
  mesh_parse *m = L->mesh;
  if (!m || !m->section) return;
  if (m->section == K_FACE_INDICES && face_texture(m, v, at)) return;
  if (!value_is_numeric(v)) {
    diag_error(at, "an item of %s must be a vector, not a %s",
               section_name(m->section), value_kind_name((value_kind)v->kind));
    fail(m);
    return;
  }
  if (!room_for_item(m, at)) return;
  double c[3];
  value_components(v, 3, c);
  vector_item(m, c, at);
}

/* ---- mesh2's long lists, on two threads -------------------------------- */

/* A run of literal vectors of the current list (source_vector_run), to be
 * put into their slots: item i into slot base + i of the list's array.
 * What the items are checked against is fixed for the run. */
typedef struct vector_run {
  const srcfile *file;
  uint32_t first; /* token of item 0; item i is token first + 2 i */
  int section;
  uint32_t base;
  mesh_build *b;
  uint32_t limit;     /* index lists: the indices allowed are [0, limit) */
  bool quiet_zero;    /* a zero normal was warned of: replaced silently */
  bool quiet_indices; /* an error was reported: bad indices are silent */
} vector_run;

/* Puts items [from, to) of the run into their slots, as vector_item
 * would without a message; returns the first item that needs one (which
 * vector_item then takes), or `to`.  Writes only the items' slots, so
 * that two threads can take two parts of a run. */
static uint32_t run_items(const vector_run *r, uint32_t from, uint32_t to) {
  mesh_build *b = r->b;
  uint32_t(*idx)[3] = r->section == K_FACE_INDICES     ? b->f
                      : r->section == K_NORMAL_INDICES ? b->fn
                                                       : b->fuv;
  for (uint32_t i = from; i < to; i++) {
    double c[5];
    if (source_vector_at(r->file, r->first + 2 * i, c) == 2) c[2] = 0;
    uint32_t slot = r->base + i;
    switch (r->section) {
    case K_VERTEX_VECTORS:
      for (int k = 0; k < 3; k++) b->v[slot][k] = (float)c[k];
      break;
    case K_NORMAL_VECTORS: {
      vec3 n = v3(c[0], c[1], c[2]);
      if (zero_normal(n) && !r->quiet_zero) return i;
      n = normal_value(n);
      b->n[slot][0] = (float)n.x, b->n[slot][1] = (float)n.y;
      b->n[slot][2] = (float)n.z;
      break;
    }
    case K_UV_VECTORS:
      b->uv[slot][0] = (float)c[0], b->uv[slot][1] = (float)c[1];
      break;
    default:
      for (int k = 0; k < 3; k++) {
        long v;
        bool in = index_in(c[k], r->limit, &v);
        if (!in && !r->quiet_indices) return i; /* list_index reports it */
        idx[slot][k] = in ? (uint32_t)v : 0;
      }
    }
  }
  return to;
}

typedef struct run_part {
  const vector_run *r;
  uint32_t from, to, stop;
} run_part;

static void *run_part_thread(void *arg) {
  run_part *p = arg;
  p->stop = run_items(p->r, p->from, p->to);
  return NULL;
}

/* Runs at least this long are taken on two threads. */
#define RUN_PARALLEL_MIN 32768

/* Items [0, n) of the run, on two threads when there are many; returns
 * how many of the first are taken (up to the first that needs a
 * message). */
static uint32_t run_take(const vector_run *r, uint32_t n) {
  if (n < RUN_PARALLEL_MIN) return run_items(r, 0, n);
  run_part second = {r, n / 2, n, n};
  pthread_t thread;
  bool threaded = pthread_create(&thread, NULL, run_part_thread, &second) == 0;
  uint32_t stop = run_items(r, 0, n / 2);
  if (threaded)
    pthread_join(thread, NULL);
  else if (stop == n / 2)
    second.stop = run_items(r, n / 2, n);
  return stop < n / 2 ? stop : second.stop;
}

/* Takes the literal vectors that follow, as many as the list has room
 * for, up to the first that needs a message. */
static void take_run(lang *L, mesh_parse *m) {
  if (m->got >= m->want) return;
  if (m->section == K_FACE_INDICES && m->tex_after == 2) return;
  vector_run r = {.section = m->section, .b = m->b};
  uint32_t n = source_vector_run(L, m->want - m->got, &r.file, &r.first);
  if (n == 0) return;
  mesh_build *b = m->b;
  r.quiet_zero = m->zero_normal_warned;
  r.quiet_indices = m->failed;
  switch (m->section) {
  case K_VERTEX_VECTORS:
    mesh_build_room(b, n, 0, 0, 0);
    r.base = b->n_v;
    break;
  case K_NORMAL_VECTORS:
    mesh_build_room(b, 0, n, 0, 0);
    r.base = b->n_n;
    break;
  case K_UV_VECTORS:
    mesh_build_room(b, 0, 0, n, 0);
    r.base = b->n_uv;
    break;
  case K_FACE_INDICES:
    mesh_build_room(b, 0, 0, 0, n);
    r.base = b->n_f;
    r.limit = b->n_v;
    break;
  case K_NORMAL_INDICES:
    r.base = m->got;
    r.limit = b->n_n;
    break;
  case K_UV_INDICES:
    r.base = m->got;
    r.limit = b->n_uv ? b->n_uv : 1; /* as index_triple's caller */
    break;
  default: return;
  }
  uint32_t took = run_take(&r, n);
  switch (m->section) {
  case K_VERTEX_VECTORS: b->n_v += took; break;
  case K_NORMAL_VECTORS: b->n_n += took; break;
  case K_UV_VECTORS: b->n_uv += took; break;
  case K_FACE_INDICES:
    b->n_f += took;
    if (took) {
      m->tex_after = 0;
      m->face_at = (srcloc){r.file->id, r.file->pos[r.first + 2 * (took - 1)]};
    }
    break;
  }
  m->got += took;
  source_skip_vectors(L, took);
}

void eval_mesh2_bulk(lang *L) {
  mesh_parse *m = L->mesh;
  if (!m || !m->section || m->section == K_TEXTURE_LIST) return;
  double c[5];
  srcloc at;
  int n;
  /* a run of items that need no message, then one item (which may need
     one, or ends the list) as eval_mesh2_item takes a vector (never a
     texture index) */
  for (;;) {
    take_run(L, m);
    if ((n = source_take_vector(L, c, &at)) <= 0) break;
    if (!room_for_item(m, at)) continue;
    if (n == 2) c[2] = 0;
    vector_item(m, c, at);
  }
}

void eval_mesh2_texture_begin(lang *L) {
  mesh_parse *m = L->mesh;
  if (m) m->tex_mark = arena_save(&L->ast_mem);
}

void eval_mesh2_texture(lang *L, ast *node) {
  mesh_parse *m = L->mesh;
  if (!m || m->section != K_TEXTURE_LIST) return;
  if (room_for_item(m, node->loc)) {
    value t = eval_texture_value(L, node);
    mesh_build_push_texture(m->b, t.u.tex);
    m->got++;
  }
  arena_release(&L->ast_mem, m->tex_mark);
}

void eval_mesh2_section_end(lang *L, srcloc at) {
  mesh_parse *m = L->mesh;
  if (!m || !m->section) return;
  if (m->section == K_FACE_INDICES) {
    check_face_textures(m);
    if (m->b->ft) texture_room(m); /* faces after the last textured one */
  }
  if (m->got < m->want) {
    diag_error(at, "%s gives %u item%s, fewer than its count, %u",
               section_name(m->section), m->got, plural(m->got), m->want);
    fail(m);
  }
  m->section = 0;
}

/* ---- The end of a mesh ------------------------------------------------ */

/* mesh2's rules for what may be left out (POV-Ray's): normals and uv
 * vectors as many as the vertices are indexed like them. */
static bool complete_mesh2(mesh_parse *m, srcloc at) {
  mesh_build *b = m->b;
  if (!m->seen_vertices) {
    diag_error(at, "this mesh2 has no vertex_vectors");
    return false;
  }
  if (!m->seen_faces) {
    diag_error(at, "this mesh2 has no face_indices");
    return false;
  }
  if (!m->seen_uv_indices && b->n_uv > 1) {
    if (b->n_uv != b->n_v) {
      diag_error(at,
                 "this mesh2 has %u uv_vectors for %u vertices, so it "
                 "needs uv_indices",
                 b->n_uv, b->n_v);
      return false;
    }
    b->fuv = b->f;
    b->fuv_is_f = true;
  }
  if (!m->seen_normal_indices && b->n_n > 0) {
    if (b->n_n != b->n_v) {
      diag_error(at,
                 "this mesh2 has %u normal_vectors for %u vertices, so "
                 "it needs normal_indices",
                 b->n_n, b->n_v);
      return false;
    }
    b->fn = b->f;
    b->fn_is_f = true;
  }
  return true;
}

value eval_mesh_end(lang *L, srcloc at) {
  value v = {.kind = VAL_NONE};
  mesh_parse *m = L->mesh;
  if (!m) return v;
  bool ok = !m->failed;
  if (ok && m->mesh2) ok = complete_mesh2(m, at);
  if (ok && !m->mesh2 && m->b->n_f == 0) {
    diag_error(m->at, "this mesh has no triangles (or only degenerate ones, "
                      "which POV-Ray drops)");
    ok = false;
  }
  if (ok) {
    uint32_t degenerate;
    v.kind = VAL_OBJECT;
    v.u.obj = mesh_finish(L->mem, m->b, &degenerate);
  }
  pop(L);
  return v;
}
