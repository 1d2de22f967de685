# LiveMail: photo to talking 3D face, messages to phones.
AC_PREREQ([2.69])
AC_INIT([livemail], [0.1.0], [livemail@localhost], [livemail])
AC_CONFIG_SRCDIR([core/base/log.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([1.16 foreign subdir-objects -Wall -Werror parallel-tests color-tests])
AM_SILENT_RULES([yes])

AC_PROG_CC
AC_USE_SYSTEM_EXTENSIONS
AM_PROG_AR
AC_PROG_RANLIB
PKG_PROG_PKG_CONFIG

PKG_CHECK_MODULES([EVENT], [libevent >= 2.1 libevent_pthreads])
PKG_CHECK_MODULES([SQLITE], [sqlite3 >= 3.31])
PKG_CHECK_MODULES([XML], [libxml-2.0 >= 2.9])
PKG_CHECK_MODULES([XSLT], [libxslt >= 1.1 libexslt])
PKG_CHECK_MODULES([ESPEAK], [espeak-ng >= 1.49])
PKG_CHECK_MODULES([AV], [libavcodec libavformat libavutil libswscale libswresample])
PKG_CHECK_MODULES([GIF], [libgif])
PKG_CHECK_MODULES([AMRNB], [opencore-amrnb])
PKG_CHECK_MODULES([SODIUM], [libsodium >= 1.0.16])
AC_SEARCH_LIBS([sqrt], [m])
# PostgreSQL's client for the shared store (database "postgresql://...");
# without it the store is SQLite only.
PKG_CHECK_MODULES([LIBPQ], [libpq], [AC_DEFINE([HAVE_LIBPQ], [1],
  [Define to 1 with PostgreSQL's libpq.])], [LIBPQ_CFLAGS=; LIBPQ_LIBS=])

# Warnings are errors where the builder asks for it (CI always does).
AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors])],
  [], [enable_werror=no])
WARN_CFLAGS="-Wall -Wextra -Wshadow -Wpointer-arith -Wstrict-prototypes -Wmissing-prototypes -Wformat=2 -Wno-unused-parameter"
AS_IF([test "x$enable_werror" = xyes], [WARN_CFLAGS="$WARN_CFLAGS -Werror"])
AC_SUBST([WARN_CFLAGS])

AC_ARG_ENABLE([asan],
  [AS_HELP_STRING([--enable-asan], [build with AddressSanitizer and UndefinedBehaviorSanitizer])],
  [], [enable_asan=no])
SAN_CFLAGS=""
AS_IF([test "x$enable_asan" = xyes],
  [SAN_CFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"])

AC_ARG_ENABLE([fuzzing],
  [AS_HELP_STRING([--enable-fuzzing], [build libFuzzer targets (needs clang)])],
  [], [enable_fuzzing=no])
FUZZ_LDFLAGS=""
AS_IF([test "x$enable_fuzzing" = xyes], [
  AS_CASE([$CC], [*clang*], [], [AC_MSG_ERROR([--enable-fuzzing needs CC=clang])])
  SAN_CFLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
  FUZZ_LDFLAGS="-fsanitize=fuzzer"
])
AM_CONDITIONAL([FUZZING], [test "x$enable_fuzzing" = xyes])
AC_SUBST([SAN_CFLAGS])
AC_SUBST([FUZZ_LDFLAGS])

AC_PATH_PROG([MANDOC], [mandoc], [])
AM_CONDITIONAL([HAVE_MANDOC], [test -n "$MANDOC"])

# dlib's 68-point landmarks for the test suite's judge (issue 13): a C++
# compiler and pkg-config dlib-1, both optional; without them the tests
# that need the judge skip (and fail under CI=true).
AC_PROG_CXX
have_dlib=no
PKG_CHECK_MODULES([DLIB], [dlib-1], [have_dlib=yes], [have_dlib=no])
AS_IF([test "x$have_dlib" = xyes], [
  AC_LANG_PUSH([C++])
  save_CPPFLAGS=$CPPFLAGS
  CPPFLAGS="$CPPFLAGS $DLIB_CFLAGS"
  AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[#include <dlib/image_processing.h>]],
    [[dlib::shape_predictor sp;]])], [], [have_dlib=no])
  CPPFLAGS=$save_CPPFLAGS
  AC_LANG_POP([C++])
])
AC_MSG_CHECKING([for dlib's landmarks (the automatic mask, the test suite)])
AC_MSG_RESULT([$have_dlib])
# Issue 17: the product's automatic mask uses them too (core/face/
# mask_landmark.c); without dlib it falls back to the skin colour.
AS_IF([test "x$have_dlib" = xyes],
  [AC_DEFINE([HAVE_DLIB], [1], [dlib's face landmarks are available])])
AM_CONDITIONAL([HAVE_DLIB], [test "x$have_dlib" = xyes])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
