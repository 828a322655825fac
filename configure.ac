AC_PREREQ([2.69])
AC_INIT([scry], [0.1.0], [], [scry])
AC_CONFIG_SRCDIR([src/main.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror -Wno-portability parallel-tests color-tests])
AM_SILENT_RULES([yes])
AC_REQUIRE_AUX_FILE([tap-driver.sh])

AC_PROG_CC
AC_USE_SYSTEM_EXTENSIONS
AM_PROG_AR
AC_PROG_RANLIB

# The grammar is turned into C at build time; generated files are never
# committed, so both generators are required.
AC_PATH_PROG([FLEX], [flex])
AS_IF([test -z "$FLEX"], [AC_MSG_ERROR([flex is required (apt-get install flex)])])
AC_PATH_PROG([BISON], [bison])
AS_IF([test -z "$BISON"], [AC_MSG_ERROR([bison is required (apt-get install bison)])])

PKG_PROG_PKG_CONFIG
PKG_CHECK_MODULES([PNG], [libpng])
PKG_CHECK_MODULES([CMOCKA], [cmocka])
AC_SEARCH_LIBS([pthread_create], [pthread], [],
  [AC_MSG_ERROR([pthreads are required])])
AC_SEARCH_LIBS([cos], [m])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers],
    [build with AddressSanitizer and UndefinedBehaviorSanitizer])],
  [], [enable_sanitizers=no])
AS_IF([test "x$enable_sanitizers" = xyes],
  [SAN_CFLAGS="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer"],
  [SAN_CFLAGS=""])
AC_SUBST([SAN_CFLAGS])

AC_ARG_ENABLE([coverage],
  [AS_HELP_STRING([--enable-coverage], [build with gcov instrumentation])],
  [], [enable_coverage=no])
AS_IF([test "x$enable_coverage" = xyes],
  [COV_CFLAGS="--coverage -O0"], [COV_CFLAGS=""])
AC_SUBST([COV_CFLAGS])

AC_CONFIG_HEADERS([config.h])
AC_CONFIG_FILES([Makefile])
AC_OUTPUT
