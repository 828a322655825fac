/* Unit tests: the lexer's tokens, their positions, and its errors. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "lang/diag.h"
#include "lang/lex.h"
#include "lang/srcfile.h"
#include "lang/symtab.h"
#include "parser.h"

/* Messages go to a memory stream so that tests can read them. */
static char *msgs;
static size_t msgs_len;
static FILE *msg_stream;

static int setup(void **state) {
  (void)state;
  diag_reset();
  msg_stream = open_memstream(&msgs, &msgs_len);
  diag_set_stream(msg_stream);
  return 0;
}

static int teardown(void **state) {
  (void)state;
  diag_set_stream(NULL);
  fclose(msg_stream);
  free(msgs);
  msgs = NULL;
  return 0;
}

static const char *messages(void) {
  fflush(msg_stream);
  return msgs ? msgs : "";
}

static void expect_kinds(srcfile *f, const int *kinds, int n) {
  assert_int_equal(f->n_tok, n + 1);
  for (int i = 0; i < n; i++)
    if (tok_kind(f->kind[i]) != kinds[i])
      fail_msg("token %d: kind %d (%s), expected %d (%s)", i,
               tok_kind(f->kind[i]), lex_token_name(tok_kind(f->kind[i])),
               kinds[i], lex_token_name(kinds[i]));
  assert_int_equal(tok_kind(f->kind[n]), 0);
}

/* The value packed with a NUMBER token, as the source reads it back. */
static double packed_number(const srcfile *f, uint32_t i) {
  uint32_t a = tok_aux(f->kind[i]);
  assert_int_not_equal(a, 0);
  return a & TOK_INT ? (double)(a & ~(uint32_t)TOK_INT) : f->nums[a - 1];
}

static void numbers_and_names_decoded_once(void **state) {
  (void)state;
  srcfile *f = srcfile_from_string(
      "t.pov", "0 7 2097150 2097151 1e300 .25 3.0 4294967296 Foo_1 Foo_1 bar");
  const double want[] = {0, 7, 2097150, 2097151, 1e300, .25, 3.0, 4294967296.0};
  for (uint32_t i = 0; i < 8; i++) {
    assert_int_equal(tok_kind(f->kind[i]), NUMBER);
    assert_true(packed_number(f, i) == want[i]);
    assert_true(packed_number(f, i) == lex_number(f->text + f->pos[i], NULL));
  }
  /* integers below 2^21 - 1 are packed inline, the rest kept aside */
  assert_true(tok_aux(f->kind[2]) & TOK_INT);
  assert_false(tok_aux(f->kind[3]) & TOK_INT);
  assert_false(tok_aux(f->kind[5]) & TOK_INT);
  assert_int_equal(tok_kind(f->kind[8]), IDENT);
  assert_int_equal(tok_aux(f->kind[8]), sym_intern("Foo_1", 5) + 1);
  assert_int_equal(tok_aux(f->kind[9]), tok_aux(f->kind[8]));
  assert_int_equal(tok_aux(f->kind[10]), sym_intern("bar", 3) + 1);
}

static void keywords_and_punctuation(void **state) {
  (void)state;
  srcfile *f =
      srcfile_from_string("t.pov", "sphere { <0, 1.5e2 * 2>, .5 } // done\n");
  const int want[] = {K_SPHERE, '{',    '<', NUMBER, ',',    NUMBER,
                      '*',      NUMBER, '>', ',',    NUMBER, '}'};
  expect_kinds(f, want, 12);
  assert_true(f->lexed_ok);
  assert_int_equal(f->pos[3], 10); /* "0" */
  assert_true(lex_number(f->text + f->pos[5], NULL) == 150);
  assert_true(lex_number(f->text + f->pos[10], NULL) == 0.5);
}

/* A vector of literal numbers is one token wherever '<' cannot be a
 * comparison: after a comma, a keyword, '=', '(' or '{'; after an
 * operand ('A', '2', ')', 'x') the '<' compares. */
static void literal_vectors(void **state) {
  (void)state;
  srcfile *f = srcfile_from_string(
      "t.pov", "translate <1, -2, 3> = <1, 2> (<1,2,3,4,5>) {<0, 0>} , <1, 2>"
               " A <1, 2> 2 <3, 4> ) <1, 2> x <1, 2>");
  const int want[] = {
      K_TRANSLATE, VECTOR_LIT, '=',        VECTOR_LIT, '(',    VECTOR_LIT,
      ')',         '{',        VECTOR_LIT, '}',        ',',    VECTOR_LIT,
      IDENT,       '<',        NUMBER,     ',',        NUMBER, '>',
      NUMBER,      '<',        NUMBER,     ',',        NUMBER, '>',
      ')',         '<',        NUMBER,     ',',        NUMBER, '>',
      K_X,         '<',        NUMBER,     ',',        NUMBER, '>'};
  expect_kinds(f, want, (int)(sizeof want / sizeof *want));
  assert_true(f->lexed_ok);
}

static void british_spelling_and_identifiers(void **state) {
  (void)state;
  srcfile *f =
      srcfile_from_string("t.pov", "colour color Colour fade_colour My_Thing2");
  const int want[] = {K_COLOR, K_COLOR, IDENT, K_FADE_COLOR, IDENT};
  expect_kinds(f, want, 5);
}

static void directives_and_operators(void **state) {
  (void)state;
  srcfile *f =
      srcfile_from_string("t.pov", "#declare A=1; # if (A<=2 & A!=3) #end");
  const int want[] = {D_DECLARE, IDENT,  '=', NUMBER, ';', D_IF,   '(', IDENT,
                      LE,        NUMBER, '&', IDENT,  NE,  NUMBER, ')', D_END};
  expect_kinds(f, want, 16);
}

/* POV-Ray's block comments nest. */
static void nested_comments(void **state) {
  (void)state;
  srcfile *f =
      srcfile_from_string("t.pov", "a /* x /* y */ still comment */ b");
  const int want[] = {IDENT, IDENT};
  expect_kinds(f, want, 2);
  assert_int_equal(f->pos[1], 32);
}

static void numbers_decode_exactly(void **state) {
  (void)state;
  const char *cases[] = {"0.1",    "3.14159265358979323846",
                         "1e-300", "12345678901234567890",
                         "7.",     ".25e1",
                         "1e400"};
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
    size_t len;
    char text[64] = {0}; /* with the room lex_number reads after it */
    strcpy(text, cases[i]);
    double v = lex_number(text, &len);
    assert_true(v == strtod(cases[i], NULL));
    assert_int_equal(len, strlen(cases[i]));
  }
}

/* Digits are read 8 bytes at a time: numbers of every length up to 24
 * digits, with a point anywhere, an exponent or not, and each byte that
 * may follow them, decode as strtod reads them, and end where it stops. */
static void numbers_of_every_length(void **state) {
  (void)state;
  const char after[] = {'\0', ' ', ',', '>',    '/',
                        ':',  'e', 'x', '\x80', '\xff'};
  uint32_t seed = 777;
  for (int digits = 1; digits <= 24; digits++)
    for (int point = -1; point <= digits; point++)
      for (int e = 0; e < 3; e++)
        for (size_t a = 0; a < sizeof after; a++) {
          char text[64] = {0};
          int n = 0;
          for (int d = 0; d < digits; d++) {
            if (d == point) text[n++] = '.';
            seed = seed * 1103515245u + 12345u;
            text[n++] = (char)('0' + (seed >> 16) % 10);
          }
          if (point == digits) text[n++] = '.';
          if (e == 1) n += sprintf(text + n, "e-%u", (seed >> 8) % 40);
          if (e == 2) n += sprintf(text + n, "E+%u", (seed >> 8) % 40);
          text[n] = after[a];
          size_t len;
          double v = lex_number(text, &len);
          char *end;
          double want = strtod(text, &end);
          if (v != want || len != (size_t)(end - text))
            fail_msg("'%s': %.17g (%zu bytes), strtod %.17g (%zu)", text, v,
                     len, want, (size_t)(end - text));
        }
}

static void strings_decode(void **state) {
  (void)state;
  char out[64];
  size_t lit, bad;
  long n = lex_string("\"a\\tb\\\"c\\\\\"", out, &lit, &bad);
  assert_int_equal(n, 6);
  assert_string_equal(out, "a\tb\"c\\");
  assert_int_equal(lit, 11);
  assert_int_equal(lex_string("\"x\\qy\"", out, &lit, &bad), -1);
  assert_int_equal(bad, 2);
}

static void lexical_errors(void **state) {
  (void)state;
  srcfile *f = srcfile_from_string("bad.pov", "sphere {\n  /* never closed\n");
  assert_false(f->lexed_ok);
  assert_string_equal(messages(),
                      "bad.pov:2:3: error: unterminated /* comment\n"
                      "   /* never closed\n"
                      "   ^\n");
}

static void stray_characters(void **state) {
  (void)state;
  /* a string may span lines: the unclosed one runs to the end of the file */
  srcfile *f =
      srcfile_from_string("bad.pov", "box { 0, 1 } @\n#frobnicate \"open\nx");
  assert_false(f->lexed_ok);
  assert_string_equal(messages(),
                      "bad.pov:1:14: error: stray character '@'\n"
                      " box { 0, 1 } @\n"
                      "              ^\n"
                      "bad.pov:2:1: error: unknown directive '#frobnicate'\n"
                      " #frobnicate \"open\n"
                      " ^\n"
                      "bad.pov:2:13: error: this string is not closed (the "
                      "file ends first)\n"
                      " #frobnicate \"open\n"
                      "             ^\n");
}

/* A file lexed in two halves on two threads has exactly the tokens,
 * numbers and messages of one scan, wherever the split point falls: in
 * plain lines, in a vector literal over several lines, a block comment, a
 * string, a line comment, a directive with space after its '#', a number
 * cut before its exponent.  The split is at the first newline after the
 * middle, so padding the front moves it through every place of the
 * repeated text. */
static void two_halves_as_one(void **state) {
  (void)state;
  static const char *const body[] = {
      "#declare A = 1.5 + b * <1, 2, 3>;\nsphere { <0, 1.25, 2>, 0.5e-1 }\n",
      "mesh2 { vertex_vectors { 2, <1,\n 2,\n -3.5>,\n <4, 5,\n 6> } }\n",
      "x /* a comment\n over lines /* nested\n */ still */ y 7\n",
      "s = \"a string\n over lines\"; t = 2\n",
      "// a line comment 8 9\nz 10 // another\n",
      "#\n  declare Q = 3;\n# \nwhile (Q < 5) #end\n",
      "1e\n5 2.5e+\n7 <3\n> q<\n4, 5> rgb <1,\n 2\n",
      "a\nb\nc\nd 1\n2\n3 <\n1\n,\n2\n>\n",
  };
  uint32_t keep = lex_split_min;
  unsigned joined = lex_splits_joined, cases = 0;
  for (size_t b = 0; b < sizeof body / sizeof *body; b++) {
    size_t blen = strlen(body[b]);
    for (size_t pad = 0; pad <= blen; pad++) {
      size_t len = pad + 40 * blen;
      char *text = malloc(len + 1);
      memset(text, ' ', pad);
      for (int r = 0; r < 40; r++) memcpy(text + pad + r * blen, body[b], blen);
      text[len] = '\0';
      lex_split_min = UINT32_MAX;
      srcfile *one = srcfile_from_string("one.pov", text);
      size_t n_msgs = strlen(messages());
      lex_split_min = 1;
      srcfile *two = srcfile_from_string("one.pov", text);
      const char *all = messages();
      lex_split_min = keep;
      if (one->n_tok != two->n_tok)
        fail_msg("body %zu pad %zu: %u tokens in one scan, %u in two", b, pad,
                 one->n_tok, two->n_tok);
      for (uint32_t i = 0; i < one->n_tok; i++)
        if (one->kind[i] != two->kind[i] || one->pos[i] != two->pos[i])
          fail_msg("body %zu pad %zu: token %u differs (kind %u at %u, %u at "
                   "%u)",
                   b, pad, i, one->kind[i], one->pos[i], two->kind[i],
                   two->pos[i]);
      assert_int_equal(one->n_nums, two->n_nums);
      for (uint32_t i = 0; i < one->n_nums; i++)
        assert_true(one->nums[i] == two->nums[i]);
      assert_int_equal(one->lexed_ok, two->lexed_ok);
      /* the same messages again, after the first scan's */
      assert_int_equal(strlen(all), 2 * n_msgs);
      assert_memory_equal(all, all + n_msgs, n_msgs);
      free(text);
      cases++;
    }
  }
  /* nearly all splits met the second half: one that falls inside a string
     of a file of strings over lines starts the second half reading the
     text between strings as strings, and the rescan goes to the end */
  assert_true(lex_splits_joined - joined >= cases - 1);
}

/* The same for random texts (a fixed sequence of them) of fragments that
 * make lexing depend on what comes before and after: vectors, numbers
 * with exponents, comments, strings and directives over lines, and
 * lexical errors in either half. */
static void two_halves_as_one_random(void **state) {
  (void)state;
  static const char *const part[] = {
      "<",        ">",          ",",  "1",  ".5",        "e",      "+",
      "-",        " ",          "\n", "\n", "/* c\n */", "// c\n", "\"s\n t\"",
      "#declare", "# \n while", "a",  "_b", "2.5e",      "(",      ")",
      "{",        "}",          ";",  "  ", "\t",        "rgb",    "x"};
  const int n_parts = sizeof part / sizeof *part;
  uint32_t keep = lex_split_min, seed = 12345;
  char text[512];
  unsigned joined = lex_splits_joined;
  for (int c = 0; c < 3000; c++) {
    size_t len = 0;
    while (len < 400) {
      seed = seed * 1103515245u + 12345u;
      const char *q = part[(seed >> 16) % (uint32_t)n_parts];
      size_t n = strlen(q);
      memcpy(text + len, q, n);
      len += n;
    }
    text[len] = '\0';
    size_t before = strlen(messages());
    lex_split_min = UINT32_MAX;
    srcfile *one = srcfile_from_string("r.pov", text);
    size_t n_msgs = strlen(messages()) - before;
    lex_split_min = 1;
    srcfile *two = srcfile_from_string("r.pov", text);
    lex_split_min = keep;
    /* the same messages again, after the one scan's */
    const char *all = messages() + before;
    assert_int_equal(strlen(all), 2 * n_msgs);
    assert_memory_equal(all, all + n_msgs, n_msgs);
    if (one->n_tok != two->n_tok)
      fail_msg("case %d: %u tokens in one scan, %u in two:\n%s", c, one->n_tok,
               two->n_tok, text);
    for (uint32_t i = 0; i < one->n_tok; i++)
      if (one->kind[i] != two->kind[i] || one->pos[i] != two->pos[i])
        fail_msg("case %d: token %u differs:\n%s", c, i, text);
    assert_int_equal(one->n_nums, two->n_nums);
    assert_int_equal(one->lexed_ok, two->lexed_ok);
  }
  /* most of them met the second half (a scan that fills its list of
     messages falls back to one) */
  assert_true(lex_splits_joined - joined > 2000);
}

/* A scene file of exactly len bytes (len >= 2): lines of a mesh2's
 * vectors, padded with spaces, ending in a newline. */
static char *big_text(size_t len) {
  char *t = malloc(len + 1);
  size_t n = 0;
  for (unsigned i = 0; n + 40 < len; i++)
    n += (size_t)sprintf(t + n, "<%u.5, -%u, %ue-3>,\n", i, i % 97, i % 13);
  memset(t + n, ' ', len - n - 1);
  t[len - 1] = '\n';
  t[len] = '\0';
  return t;
}

static char *write_temp(const char *text, size_t len) {
  char *path = strdup("/tmp/scry-test-lexer-XXXXXX");
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  assert_int_equal(write(fd, text, len), (ssize_t)len);
  close(fd);
  return path;
}

/* A big file is mapped: its tokens are those of the same text in memory,
 * and the two NULs after it are there when its length is a whole number
 * of pages, or one byte short of it. */
static void mapped_files_lex_as_read(void **state) {
  (void)state;
  size_t page = (size_t)sysconf(_SC_PAGESIZE);
  size_t sizes[] = {SRCFILE_MAP_MIN + 5 * page, SRCFILE_MAP_MIN + 5 * page - 1,
                    SRCFILE_MAP_MIN + 777};
  for (int k = 0; k < 3; k++) {
    char *text = big_text(sizes[k]);
    char *path = write_temp(text, sizes[k]);
    srcfile *m = srcfile_load(path, "big.pov");
    srcfile *r = srcfile_from_string("big.pov", text);
    assert_non_null(m);
    assert_true(m->mapped > 0);
    assert_int_equal(r->mapped, 0);
    assert_int_equal(m->len, sizes[k]);
    assert_true(m->text[m->len] == '\0' && m->text[m->len + 1] == '\0');
    assert_memory_equal(m->text, text, sizes[k]);
    assert_int_equal(m->n_tok, r->n_tok);
    assert_memory_equal(m->kind, r->kind, m->n_tok * sizeof *m->kind);
    assert_memory_equal(m->pos, r->pos, m->n_tok * sizeof *m->pos);
    assert_true(m->lexed_ok);
    unlink(path);
    free(path);
    free(text);
  }
  assert_string_equal(messages(), "");
}

/* A big text in two halves: the second half's tokens are taken on two
 * threads, with identifiers (interned in file order) and numbers on both
 * sides of the middle. */
static void big_halves_as_one(void **state) {
  (void)state;
  size_t cap = 4u << 20, n = 0;
  char *text = malloc(cap);
  for (unsigned i = 0; n + 200 < cap; i++)
    n += (size_t)sprintf(text + n,
                         "#declare A%u = <%u.5, -%u, %ue-3>; sphere { A%u, "
                         "0.%u } // %u\n<%u,%u,%u>, 2.%u,\n",
                         i % 5000, i, i % 97, i % 13, i % 7000, i, i, i, i + 1,
                         i + 2, i);
  uint32_t keep = lex_split_min;
  lex_split_min = UINT32_MAX;
  srcfile *one = srcfile_from_string("big.pov", text);
  lex_split_min = 1;
  unsigned joined = lex_splits_joined;
  srcfile *two = srcfile_from_string("big.pov", text);
  lex_split_min = keep;
  assert_int_equal(lex_splits_joined, joined + 1);
  assert_true(one->n_tok > 4 * 65536);
  assert_int_equal(one->n_tok, two->n_tok);
  assert_memory_equal(one->kind, two->kind, one->n_tok * sizeof *one->kind);
  assert_memory_equal(one->pos, two->pos, one->n_tok * sizeof *one->pos);
  assert_int_equal(one->n_nums, two->n_nums);
  assert_memory_equal(one->nums, two->nums, one->n_nums * sizeof *one->nums);
  assert_string_equal(messages(), "");
  free(text);
}

/* A mapped file cut short after it was loaded: reading past its new end
 * ends the run with a message and status 1 (in a child process). */
static void mapped_file_cut_short(void **state) {
  (void)state;
  size_t len = 2 * SRCFILE_MAP_MIN;
  char *text = big_text(len);
  char *path = write_temp(text, len);
  int pipefd[2];
  assert_int_equal(pipe(pipefd), 0);
  pid_t pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    dup2(pipefd[1], STDERR_FILENO);
    srcfile *f = srcfile_load(path, "big.pov");
    if (!f || truncate(path, 0) != 0) _exit(3);
    size_t n;
    const char *line = srcfile_line(f, f->len - 2, &n);
    _exit(line && n > 0 ? 4 : 5); /* the read above does not return */
  }
  close(pipefd[1]);
  char said[512] = {0};
  size_t got = 0;
  ssize_t r;
  while (got + 1 < sizeof said &&
         (r = read(pipefd[0], said + got, sizeof said - 1 - got)) > 0)
    got += (size_t)r;
  close(pipefd[0]);
  int status;
  assert_int_equal(waitpid(pid, &status, 0), pid);
  assert_true(WIFEXITED(status));
  assert_int_equal(WEXITSTATUS(status), 1);
  char want[256];
  snprintf(want, sizeof want,
           "scry: error: %s was changed (cut short) while it was being read\n",
           path);
  assert_string_equal(said, want);
  unlink(path);
  free(path);
  free(text);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(keywords_and_punctuation, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(literal_vectors, setup, teardown),
      cmocka_unit_test_setup_teardown(british_spelling_and_identifiers, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(directives_and_operators, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(nested_comments, setup, teardown),
      cmocka_unit_test_setup_teardown(numbers_decode_exactly, setup, teardown),
      cmocka_unit_test_setup_teardown(numbers_of_every_length, setup, teardown),
      cmocka_unit_test_setup_teardown(strings_decode, setup, teardown),
      cmocka_unit_test_setup_teardown(numbers_and_names_decoded_once, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(lexical_errors, setup, teardown),
      cmocka_unit_test_setup_teardown(stray_characters, setup, teardown),
      cmocka_unit_test_setup_teardown(two_halves_as_one, setup, teardown),
      cmocka_unit_test_setup_teardown(mapped_files_lex_as_read, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(mapped_file_cut_short, setup, teardown),
      cmocka_unit_test_setup_teardown(big_halves_as_one, setup, teardown),
      cmocka_unit_test_setup_teardown(two_halves_as_one_random, setup,
                                      teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
