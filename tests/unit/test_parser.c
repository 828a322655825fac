/* Unit tests: parsing and evaluation of small scenes, and the exact text
 * and position of the parser's error messages. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <math.h>

#include "lang/diag.h"
#include "lang/lang.h"
#include "scene/scene.h"
#include "shapes/mesh.h"
#include "shapes/shape.h"

static char *msgs;
static size_t msgs_len;
static FILE *msg_stream;
static scene sc;
static lang_options opt;

static int setup(void **state) {
  (void)state;
  diag_reset();
  msg_stream = open_memstream(&msgs, &msgs_len);
  diag_set_stream(msg_stream);
  memset(&opt, 0, sizeof opt);
  opt.debug_out = msg_stream;
  opt.image_width = 320;
  opt.image_height = 240;
  scene_init(&sc);
  return 0;
}

static int teardown(void **state) {
  (void)state;
  diag_set_stream(NULL);
  fclose(msg_stream);
  free(msgs);
  msgs = NULL;
  scene_free(&sc);
  return 0;
}

static bool parse(const char *text) {
  return lang_parse_string(&sc, "t.pov", text, &opt);
}

static const char *messages(void) {
  fflush(msg_stream);
  return msgs ? msgs : "";
}

static void parses_objects_and_camera(void **state) {
  (void)state;
  assert_true(parse("camera { location <0, 1, -5> look_at 0 }\n"
                    "light_source { <10, 10, -10> color rgb 1 }\n"
                    "sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0, 0> } }\n"
                    "plane { y, 0 }\n"));
  assert_string_equal(messages(), "");
  assert_int_equal(sc.n_objects, 3);
  assert_int_equal(sc.n_lights, 1);
  assert_true(sc.cam.location.y == 1);
  assert_true(sc.objects[1]->tex->pigment->colour.r == 1);
}

/* A declaration is evaluated when its `;` is reached, before the next
 * directive reads its condition. */
static void declare_then_if(void **state) {
  (void)state;
  assert_true(parse("#declare A = 1;\n"
                    "#if (A = 1) sphere { 0, 1 } #else box { 0, 1 } #end\n"
                    "#declare A = A + 1;\n"
                    "#if (A = 2) sphere { 0, 2 } #end\n"));
  assert_int_equal(sc.n_objects, 2);
  assert_ptr_equal(sc.objects[0]->ops, &sphere_ops);
  assert_ptr_equal(sc.objects[1]->ops, &sphere_ops);
}

/* An object statement is evaluated at its closing brace, before the
 * #debug after it runs. */
static void statement_before_next_directive(void **state) {
  (void)state;
  assert_true(
      parse("#declare N = 0;\n"
            "#while (N < 3) sphere { <N, 0, 0>, 1 } #declare N = N + 1; #end\n"
            "#debug concat(\"N=\", str(N, 0, 0), \"\\n\")\n"));
  assert_int_equal(sc.n_objects, 3);
  assert_string_equal(messages(), "N=3\n");
}

static void expressions(void **state) {
  (void)state;
  assert_true(
      parse("#declare V = <1, 2, 3> * 2 - 1;\n"
            "#declare F = -2 * 3 + (1 < 2) + max(1, 5, 3);\n"
            "#declare C = rgb 1 + 0.5;\n"
            "#debug concat(vstr(3, V, \",\", 0, 1), \" \", str(F, 0, 1), \" \","
            " vstr(5, C, \",\", 0, 2), \"\\n\")\n"));
  assert_string_equal(messages(), "1.0,3.0,5.0 0.0 1.50,1.50,1.50,0.00,0.00\n");
}

static void syntax_error_position(void **state) {
  (void)state;
  assert_false(parse("camera { location <0,0,-5> look_at 0 }\n"
                     "sphere { 0, 1 translate }\n"));
  assert_string_equal(
      messages(), "t.pov:2:25: error: unexpected '}'; expected an expression\n"
                  " sphere { 0, 1 translate }\n"
                  "                         ^\n");
}

static void unexpected_keyword(void **state) {
  (void)state;
  assert_false(parse("sphere { 0, 1 } camera { location 0 look_at z sphere }"));
  assert_string_equal(
      messages(), "t.pov:1:47: error: unexpected 'sphere'\n"
                  " sphere { 0, 1 } camera { location 0 look_at z sphere }\n"
                  "                                               ^\n");
}

static void undeclared_identifier_suggests(void **state) {
  (void)state;
  assert_false(parse("#declare Radius = 2;\nsphere { 0, Raduis }\n"));
  assert_string_equal(
      messages(), "t.pov:2:13: error: undeclared identifier 'Raduis'; did you "
                  "mean 'Radius'?\n"
                  " sphere { 0, Raduis }\n"
                  "             ^\n");
}

static void error_in_macro_shows_call(void **state) {
  (void)state;
  assert_false(parse("#macro M(A)\n  sphere { A, B }\n#end\nM(<1,2,3>)\n"));
  assert_string_equal(messages(),
                      "t.pov:2:15: error: undeclared identifier 'B'\n"
                      "   sphere { A, B }\n"
                      "               ^\n"
                      " in macro M called at t.pov:4:1\n");
}

static void unclosed_if_names_opening(void **state) {
  (void)state;
  assert_false(parse("sphere { 0, 1 }\n#if (1)\nbox { 0, 1 }\n"));
  assert_string_equal(messages(), "t.pov:2:1: error: #if has no matching #end\n"
                                  " #if (1)\n"
                                  " ^\n");
}

static void type_errors_name_kinds(void **state) {
  (void)state;
  assert_false(parse("sphere { 0, <1, 2, 3> }\n"));
  assert_string_equal(
      messages(), "t.pov:1:13: error: the radius of a sphere must be a float, "
                  "not a vector\n"
                  " sphere { 0, <1, 2, 3> }\n"
                  "             ^\n");
}

/* Macros: arguments bound in a new scope, identifiers by reference. */
static void macros(void **state) {
  (void)state;
  assert_true(
      parse("#macro Inc(V) #declare V = V + 1; #end\n"
            "#macro Twice(X) (2 * X) #end\n"
            "#declare K = 5; Inc(K) Inc(K)\n"
            "#declare T = Twice(K + 1);\n"
            "#debug concat(str(K, 0, 0), \" \", str(T, 0, 0), \"\\n\")\n"));
  assert_string_equal(messages(), "7 16\n");
}

/* ---- mesh2's long lists ----------------------------------------------- */

/* A mesh2 whose lists are long enough to be read on two threads: nv
 * vertices on a grid MESH_W wide, their normals, uv vectors, the faces
 * <k, k + 1, k + MESH_W> and normal and uv indices that turn each face's
 * corners (<k + MESH_W, k, k + 1>).  Item k of the vertex, normal and
 * face lists is on line *_line + k; a face index and a normal can be made
 * wrong (-1: none). */
#define MESH_W 200
typedef struct long_mesh {
  uint32_t nv, nf;
  long bad_face, zero_normal, zero_normal2;
  int vertex_line, normal_line, face_line;
} long_mesh;

static void vertex_text(char *buf, size_t n, uint32_t k) {
  snprintf(buf, n, "<%.6f, %u, %.7f>", (k % MESH_W) / 7.0, k / MESH_W,
           (k * 7 % 13) / 3.0);
}

static char *long_mesh_text(long_mesh *m) {
  char *text = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&text, &len);
  int line = 1;
  char v[96];
  m->nf = m->nv - MESH_W;
  fprintf(f, "mesh2 {\nvertex_vectors { %u,\n", m->nv), line += 2;
  m->vertex_line = line;
  for (uint32_t k = 0; k < m->nv; k++, line++) {
    vertex_text(v, sizeof v, k);
    fprintf(f, "%s,\n", v);
  }
  fprintf(f, "}\nnormal_vectors { %u,\n", m->nv), line += 2;
  m->normal_line = line;
  for (uint32_t k = 0; k < m->nv; k++, line++)
    if ((long)k == m->zero_normal || (long)k == m->zero_normal2)
      fprintf(f, "<0, 0, 1e-11>,\n");
    else
      fprintf(f, "<%u, 1, -2.5>,\n", k % 5);
  fprintf(f, "}\nuv_vectors { %u,\n", m->nv), line += 2;
  for (uint32_t k = 0; k < m->nv; k++, line++) fprintf(f, "<%u, 0.5>,\n", k);
  fprintf(f, "}\nface_indices { %u,\n", m->nf), line += 2;
  m->face_line = line;
  for (uint32_t k = 0; k < m->nf; k++, line++)
    fprintf(f, "<%u, %ld, %u>,\n", k,
            (long)k == m->bad_face ? -1L : (long)k + 1, k + MESH_W);
  fprintf(f, "}\nnormal_indices { %u,\n", m->nf);
  for (uint32_t k = 0; k < m->nf; k++)
    fprintf(f, "<%u, %u, %u>,\n", k + MESH_W, k, k + 1);
  fprintf(f, "}\nuv_indices { %u,\n", m->nf);
  for (uint32_t k = 0; k < m->nf; k++)
    fprintf(f, "<%u, %u, %u>,\n", k + MESH_W, k, k + 1);
  fprintf(f, "}\n}\n");
  fclose(f);
  return text;
}

/* Every item lands where one read at a time would put it. */
static void mesh2_long_lists(void **state) {
  (void)state;
  long_mesh lm = {
      .nv = 80000, .bad_face = -1, .zero_normal = -1, .zero_normal2 = -1};
  char *text = long_mesh_text(&lm);
  assert_true(parse(text));
  free(text);
  assert_string_equal(messages(), "");
  assert_int_equal(sc.n_objects, 1);
  const mesh_data *d = mesh_data_of(sc.objects[0]);
  assert_int_equal(d->n_verts, lm.nv);
  assert_int_equal(d->n_normals, lm.nv);
  assert_int_equal(d->n_uv, lm.nv);
  assert_int_equal(d->n_tris, lm.nf);
  for (uint32_t k = 0; k < lm.nv; k++) {
    char v[96];
    vertex_text(v, sizeof v, k);
    char *p = v + 1;
    for (int a = 0; a < 3; a++) {
      float want = (float)strtod(p, &p);
      p++; /* the comma */
      if (d->v[k][a] != want)
        fail_msg("vertex %u[%d] is %.9g, not %.9g", k, a, d->v[k][a], want);
    }
    double x = k % 5, len = sqrt(x * x + 1 + 6.25);
    if (fabs(d->n[k][0] - x / len) > 1e-6 ||
        fabs(d->n[k][2] + 2.5 / len) > 1e-6)
      fail_msg("normal %u is <%g, %g, %g>", k, d->n[k][0], d->n[k][1],
               d->n[k][2]);
    if (d->uv[k][0] != (float)k || d->uv[k][1] != 0.5f)
      fail_msg("uv vector %u is <%g, %g>", k, d->uv[k][0], d->uv[k][1]);
  }
  /* the faces are in the hierarchy's order: each once */
  unsigned char *seen = calloc(lm.nf, 1);
  for (uint32_t i = 0; i < d->n_tris; i++) {
    const uint32_t *t = d->tri[i], *n = d->tri_n[i], *uv = d->tri_uv[i];
    uint32_t k = t[0];
    if (k >= lm.nf || seen[k] || t[1] != k + 1 || t[2] != k + MESH_W)
      fail_msg("triangle %u is <%u, %u, %u>", i, t[0], t[1], t[2]);
    if (n[0] != k + MESH_W || n[1] != k || n[2] != k + 1 ||
        uv[0] != k + MESH_W || uv[1] != k || uv[2] != k + 1)
      fail_msg("triangle %u's normal or uv indices are wrong", i);
    seen[k] = 1;
  }
  free(seen);
}

/* A wrong item late in a long list is reported at its own place, and only
 * the first wrong face; a zero normal is warned of once. */
static void mesh2_long_list_messages(void **state) {
  (void)state;
  long_mesh lm = {.nv = 80000,
                  .bad_face = 70000,
                  .zero_normal = 60001,
                  .zero_normal2 = 70000};
  char *text = long_mesh_text(&lm);
  assert_false(parse(text));
  free(text);
  char want[512];
  snprintf(want, sizeof want,
           "t.pov:%d:1: warning: a normal vector in a mesh2 cannot be zero: "
           "changing it to <1, 0, 0>, as POV-Ray does\n"
           " <0, 0, 1e-11>,\n"
           " ^\n"
           "t.pov:%d:1: error: vertex index -1 is out of range: this mesh2 "
           "has 80000 vertices (0 to 79999)\n"
           " <70000, -1, 70200>,\n"
           " ^\n",
           lm.normal_line + 60001, lm.face_line + 70000);
  assert_string_equal(messages(), want);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(parses_objects_and_camera, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(declare_then_if, setup, teardown),
      cmocka_unit_test_setup_teardown(statement_before_next_directive, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(expressions, setup, teardown),
      cmocka_unit_test_setup_teardown(syntax_error_position, setup, teardown),
      cmocka_unit_test_setup_teardown(unexpected_keyword, setup, teardown),
      cmocka_unit_test_setup_teardown(undeclared_identifier_suggests, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(error_in_macro_shows_call, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(unclosed_if_names_opening, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(type_errors_name_kinds, setup, teardown),
      cmocka_unit_test_setup_teardown(macros, setup, teardown),
      cmocka_unit_test_setup_teardown(mesh2_long_lists, setup, teardown),
      cmocka_unit_test_setup_teardown(mesh2_long_list_messages, setup,
                                      teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
