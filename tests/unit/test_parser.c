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

#include "lang/diag.h"
#include "lang/lang.h"
#include "scene/scene.h"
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
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
