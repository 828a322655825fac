## scry: one non-recursive Makefile for the whole tree.

ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -include $(top_builddir)/config.h \
	-I$(top_srcdir)/src -I$(top_builddir)/grammar \
	-DSCRY_INSTALL_INCLUDE_DIR='"$(pkgdatadir)/include"' \
	-DSCRY_SOURCE_INCLUDE_DIR='"$(abs_top_srcdir)/include-scenes"'
AM_CFLAGS = -std=c11 -Wall -Wextra $(SAN_CFLAGS) $(COV_CFLAGS) $(PNG_CFLAGS)
AM_LDFLAGS = $(SAN_CFLAGS) $(COV_CFLAGS)

## ---- The grammar, turned into C at build time (never committed) ------

GRAMMAR_C = grammar/parser.c grammar/parser.h grammar/lexer.c
BUILT_SOURCES = $(GRAMMAR_C)
CLEANFILES = $(GRAMMAR_C) grammar/parser.output
EXTRA_DIST = grammar/parser.y grammar/lexer.l

grammar/parser.c: $(srcdir)/grammar/parser.y
	$(AM_V_GEN)$(MKDIR_P) grammar && \
	$(BISON) -Wall -Werror -o grammar/parser.c --header=grammar/parser.h \
	  $(srcdir)/grammar/parser.y
grammar/parser.h: grammar/parser.c
	@test -f $@ || { rm -f grammar/parser.c; \
	  $(MAKE) $(AM_MAKEFLAGS) grammar/parser.c; }
grammar/lexer.c: $(srcdir)/grammar/lexer.l grammar/parser.h
	$(AM_V_GEN)$(MKDIR_P) grammar && $(FLEX) -o $@ $(srcdir)/grammar/lexer.l

## ---- The library and the program -------------------------------------

ARFLAGS = cr
noinst_LIBRARIES = libgrammar.a libscry.a

# Generated code, compiled without the warnings it was not written for.
nodist_libgrammar_a_SOURCES = $(GRAMMAR_C)
libgrammar_a_CFLAGS = -std=c11 -Wall -Wno-unused-function \
	-Wno-sign-compare $(SAN_CFLAGS) $(COV_CFLAGS)

libscry_a_SOURCES = \
	src/util/arena.c src/util/arena.h src/util/pair.c src/util/pair.h \
	src/math/vec.h src/math/xform.c src/math/xform.h \
	src/math/bbox.c src/math/bbox.h src/math/roots.c src/math/roots.h src/math/povrand.h \
	src/lang/diag.c src/lang/diag.h src/lang/srcfile.c src/lang/srcfile.h \
	src/lang/lex.c src/lang/lex.h src/lang/symtab.c src/lang/symtab.h \
	src/lang/value.c src/lang/value.h src/lang/ast.c src/lang/ast.h \
	src/lang/expr.c src/lang/expr.h src/lang/source.c src/lang/source.h \
	src/lang/xcache.c src/lang/xcache.h src/lang/stcache.c src/lang/stcache.h \
	src/lang/vspline.c src/lang/vspline.h \
	src/lang/eval.c src/lang/eval.h src/lang/lang.c src/lang/lang.h \
	src/lang/eval_mesh.c src/lang/eval_mesh.h \
	src/lang/fn.c src/lang/fn.h src/lang/fnparse.c src/lang/fnparse.h \
	src/lang/fileio.c src/lang/fileio.h \
	src/lang/evaltex.c src/lang/evaltex.h \
	src/scene/colour.h src/scene/scene.c src/scene/scene.h \
	src/shapes/shape.h src/shapes/object.c src/shapes/sphere.c \
	src/shapes/plane.c src/shapes/box.c src/shapes/csg.c \
	src/shapes/cone.c src/shapes/disc.c src/shapes/quadric.c \
	src/shapes/solve.c src/shapes/solve.h src/shapes/torus.c \
	src/shapes/poly.c src/shapes/superellipsoid.c src/shapes/ovus.c \
	src/shapes/triangle.c src/shapes/triangle.h src/shapes/polygon.c \
	src/shapes/polygon.h src/shapes/mesh.c src/shapes/mesh.h src/shapes/prism.c \
	src/shapes/spline.c src/shapes/spline.h src/shapes/lathe.c src/shapes/sor.c \
	src/shapes/ttf.c src/shapes/ttf.h src/shapes/text.c \
	src/accel/bvh.c src/accel/bvh.h src/accel/bound.c src/accel/bound.h \
	src/accel/grid.c src/accel/grid.h \
	src/accel/hitbuf.c src/accel/hitbuf.h \
	src/render/stats.c src/render/stats.h src/render/world.c \
	src/render/world.h src/render/camera.c src/render/camera.h \
	src/render/trace.c src/render/trace.h src/render/lighting.c src/render/lighting.h src/render/atmosphere.c src/render/atmosphere.h src/render/plan.c src/render/plan.h src/render/spectral.c src/render/spectral.h src/render/shading.c src/render/shading.h src/render/render.c \
	src/render/render.h \
	src/image/image.c src/image/image.h src/image/png.c src/image/png.h \
	src/image/compare.c src/image/compare.h \
	src/cli/options.c src/cli/options.h \
	src/texture/noise.c src/texture/noise.h src/texture/noise_table.c src/texture/pattern.c \
	src/texture/pattern.h src/texture/warp.c src/texture/warp.h \
	src/texture/map.c src/texture/material.h src/texture/pigment.c \
	src/texture/pigment.h src/texture/normal.c src/texture/normal.h \
	src/texture/image_map.c src/texture/image_map.h \
	src/texture/surface.c src/texture/surface.h

SCRY_LIBS = libscry.a libgrammar.a libscry.a $(PNG_LIBS) $(LIBS)

bin_PROGRAMS = src/scry
src_scry_SOURCES = src/main.c
src_scry_LDADD = $(SCRY_LIBS)

dist_man_MANS = man/scry.1

## ---- The include library and example scenes ---------------------------

scryincludedir = $(pkgdatadir)/include
# scry's own include library (tests/library.tap checks it against
# POV-Ray's files of the same names) and the example scenes.
dist_scryinclude_DATA = include-scenes/showcase.scn \
	include-scenes/textures-marble.scn include-scenes/textures-patterns.scn \
	include-scenes/arrays.inc include-scenes/colors.inc \
	include-scenes/consts.inc include-scenes/debug.inc \
	include-scenes/finish.inc include-scenes/functions.inc \
	include-scenes/glass.inc include-scenes/glass_old.inc \
	include-scenes/golds.inc include-scenes/ior.inc \
	include-scenes/math.inc include-scenes/metals.inc \
	include-scenes/rad_def.inc include-scenes/rand.inc \
	include-scenes/screen.inc include-scenes/shapes.inc \
	include-scenes/shapes2.inc include-scenes/shapes_old.inc \
	include-scenes/shapesq.inc include-scenes/skies.inc \
	include-scenes/stars.inc include-scenes/stdinc.inc \
	include-scenes/stoneold.inc include-scenes/stones.inc \
	include-scenes/stones1.inc include-scenes/stones2.inc \
	include-scenes/strings.inc include-scenes/sunpos.inc \
	include-scenes/textures.inc include-scenes/transforms.inc \
	include-scenes/woodmaps.inc include-scenes/woods.inc

## ---- Tests ------------------------------------------------------------

# The comparison program used by the scene tests (and by hand).
check_PROGRAMS = tests/tools/scry-compare
tests_tools_scry_compare_SOURCES = tests/tools/scry-compare.c
tests_tools_scry_compare_LDADD = $(SCRY_LIBS)
# The speckle counter of the hard scenes (tests/speckle.tap).
check_PROGRAMS += tests/tools/speckle
tests_tools_speckle_SOURCES = tests/tools/speckle.c
tests_tools_speckle_LDADD = $(SCRY_LIBS)

UNIT_TESTS = \
	tests/unit/test_math tests/unit/test_shapes tests/unit/test_lexer \
	tests/unit/test_parser tests/unit/test_image tests/unit/test_roots \
	tests/unit/test_lighting tests/unit/test_aa tests/unit/test_camera \
	tests/unit/test_implicit \
	tests/unit/test_triangles tests/unit/test_csg tests/unit/test_textures \
	tests/unit/test_bounds tests/unit/test_text
check_PROGRAMS += $(UNIT_TESTS)
UNIT_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
UNIT_LDADD = $(SCRY_LIBS) $(CMOCKA_LIBS)
tests_unit_test_math_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_math_LDADD = $(UNIT_LDADD)
tests_unit_test_shapes_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_shapes_LDADD = $(UNIT_LDADD)
tests_unit_test_lexer_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_lexer_LDADD = $(UNIT_LDADD)
tests_unit_test_parser_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_parser_LDADD = $(UNIT_LDADD)
tests_unit_test_image_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_image_LDADD = $(UNIT_LDADD)
tests_unit_test_roots_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_roots_LDADD = $(UNIT_LDADD)
tests_unit_test_implicit_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_implicit_LDADD = $(UNIT_LDADD)
tests_unit_test_lighting_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_lighting_LDADD = $(UNIT_LDADD)
tests_unit_test_aa_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_aa_LDADD = $(UNIT_LDADD)
tests_unit_test_camera_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_camera_LDADD = $(UNIT_LDADD)
tests_unit_test_triangles_SOURCES = tests/unit/test_triangles.c \
	tests/unit/meshgen.h
tests_unit_test_triangles_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_triangles_LDADD = $(UNIT_LDADD)
tests_unit_test_csg_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_csg_LDADD = $(UNIT_LDADD)
tests_unit_test_textures_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_textures_LDADD = $(UNIT_LDADD)
tests_unit_test_bounds_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_bounds_LDADD = $(UNIT_LDADD)
tests_unit_test_text_CFLAGS = $(UNIT_CFLAGS)
tests_unit_test_text_LDADD = $(UNIT_LDADD)

# The language cases (tests/lang/*.scn, each with its exact expected
# output) and the regression scenes (tests/scenes/*.pov, each compared with
# POV-Ray's render in tests/ref/) are run by one TAP script per folder,
# which reports every case on its own line; a new case is a new file.
TESTS = $(UNIT_TESTS) tests/lang.tap tests/scenes.tap tests/cli.tap tests/includes.tap \
	tests/speckle.tap tests/library.tap tests/templates.tap
TEST_EXTENSIONS = .tap
TAP_LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
TAP_LOG_COMPILER = $(SHELL)
AM_TESTS_ENVIRONMENT = \
	SCRY=$(abs_top_builddir)/src/scry \
	SCRY_COMPARE=$(abs_top_builddir)/tests/tools/scry-compare \
	SCRY_SPECKLE=$(abs_top_builddir)/tests/tools/speckle \
	SCRY_TEST_OUT=$(abs_top_builddir)/tests/out \
	SCRY_SRCDIR=$(abs_top_srcdir) \
	SCRY_INCLUDE_DIR=$(abs_top_srcdir)/include-scenes; export SCRY SCRY_COMPARE SCRY_SPECKLE \
	SCRY_TEST_OUT SCRY_SRCDIR SCRY_INCLUDE_DIR;

EXTRA_DIST += tests/lang.tap tests/scenes.tap tests/templates.tap tests/cli.tap tests/regen-refs tests/tools/noise-table.sh tests/lang-vs-povray \
	tests/includes.tap tests/includes.expected tests/speckle.tap \
	tests/library.tap tests/library.missing tests/library-names.awk \
	tests/library-values.pov tests/library-textures.pov \
	tests/library-shapes.pov tests/library-stats tests/library-sample.awk \
	tests/library-stats-compare.awk tests/library-gen.py \
	tests/library-calibrate tests/library-palette.txt tests/library.noise \
	tests/library.unlike \
	tests/lang tests/scenes tests/ref bench README.md .clang-format

# an in-tree build leaves test logs beside the cases
dist-hook:
	rm -f $(distdir)/tests/*/*.log $(distdir)/tests/*/*.trs $(distdir)/tests/lang/tmp-*
	rm -rf $(distdir)/bench/results

clean-local:
	rm -rf tests/out

## ---- Fuzzing ------------------------------------------------------------

# make fuzz [FUZZ_SECONDS=600]: builds the libFuzzer target with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer, seeds it with every
# language case and regression scene, and runs it; crashes land in
# fuzz/out/.  Needs clang (apt-get install clang).
FUZZ_SECONDS = 60
CLANG = clang
FUZZ_FLAGS = -g -O1 -std=c11 -fsanitize=fuzzer,address,undefined \
	-fno-sanitize-recover=undefined -I$(top_builddir) -include config.h \
	-I$(srcdir)/src -Igrammar
EXTRA_DIST += tests/fuzz/fuzz_parse.c

tests/fuzz/fuzz_parse: $(srcdir)/tests/fuzz/fuzz_parse.c $(libscry_a_SOURCES) $(GRAMMAR_C)
	$(AM_V_GEN)$(MKDIR_P) tests/fuzz && $(CLANG) $(FUZZ_FLAGS) \
	  -DSCRY_INSTALL_INCLUDE_DIR='"/nonexistent"' -DSCRY_SOURCE_INCLUDE_DIR='"/nonexistent"' \
	  -o $@ $(srcdir)/tests/fuzz/fuzz_parse.c \
	  $(filter %.c,$(addprefix $(srcdir)/,$(libscry_a_SOURCES))) grammar/parser.c grammar/lexer.c \
	  $(PNG_LIBS) -lm -lpthread

.PHONY: fuzz
fuzz: tests/fuzz/fuzz_parse
	$(MKDIR_P) fuzz/corpus fuzz/out
	cp $(srcdir)/tests/lang/*.scn $(srcdir)/tests/scenes/*.pov fuzz/corpus/
	tests/fuzz/fuzz_parse -max_total_time=$(FUZZ_SECONDS) -max_len=4096 \
	  -timeout=10 -rss_limit_mb=4096 -artifact_prefix=fuzz/out/ fuzz/corpus

## ---- Sanitizer unit tests, for .ci/run ---------------------------------

.PHONY: unit-check
unit-check: $(UNIT_TESTS)
	$(MAKE) $(AM_MAKEFLAGS) check TESTS="$(UNIT_TESTS)"
