# jam_mpi.m4 -- --with-mpi: build jamlab with an MPI C compiler (jamlab's own macros).
# SPDX-License-Identifier: MIT
#
# JAM_MPI_CC (before AC_PROG_CC): the option --with-mpi[=COMPILER] and the
# precious variable MPICC. Without --with-mpi (the default) it does nothing.
# With it, the MPI C compiler wrapper becomes CC for the whole build: MPICC
# if given, else COMPILER (--with-mpi=mpicc.mpich), else the first of the
# usual wrapper names on PATH; configure stops if none is found.
#
# JAM_MPI_CHECK (after AC_PROG_CC): with --with-mpi, checks that mpi.h
# compiles and that MPI_Init_thread links, names the implementation, and
# defines HAVE_MPI; configure stops with a message if not. Substitutes
# JAM_MPI (yes or no) and MPIEXEC (the launcher that belongs to the
# compiler, for the tests; a precious variable, so MPIEXEC=... overrides).

AC_DEFUN([JAM_MPI_CC], [
AC_BEFORE([$0], [AC_PROG_CC])dnl
AC_ARG_WITH([mpi],
  [AS_HELP_STRING([--with-mpi@<:@=COMPILER@:>@],
     [build the MPI engine (mpiexec -n R jamlab ...) with the MPI C compiler
      COMPILER, MPICC or one found on PATH @<:@default=no@:>@])],
  [], [with_mpi=no])
AC_ARG_VAR([MPICC], [the MPI C compiler wrapper used as CC with --with-mpi])
AS_CASE([$with_mpi],
  [no], [],
  [yes], [],
  [dnl --with-mpi=COMPILER names the wrapper (MPICC still wins)
   AS_IF([test -z "$MPICC"], [MPICC=$with_mpi])
   with_mpi=yes])
AS_IF([test "x$with_mpi" = xyes], [
  dnl The Debian names come after the generic one: mpicc follows the
  dnl alternatives system, mpicc.openmpi and mpicc.mpich name one MPI each.
  AS_IF([test -z "$MPICC"],
    [AC_CHECK_PROGS([MPICC], [mpicc mpicc.openmpi mpicc.mpich mpiicx mpiicc mpcc_r])
     AS_IF([test -z "$MPICC"],
       [AC_MSG_ERROR([--with-mpi: no MPI C compiler found (tried mpicc, mpicc.openmpi, mpicc.mpich, mpiicx, mpiicc, mpcc_r); install one (Debian: libopenmpi-dev or libmpich-dev) or give MPICC=/path/to/mpicc])])],
    [dnl a given MPICC must exist, or AC_PROG_CC's message would not say why
     AC_MSG_CHECKING([for the MPI C compiler $MPICC])
     set dummy $MPICC
     AS_IF([command -v "$[2]" >/dev/null 2>&1], [AC_MSG_RESULT([yes])],
       [AC_MSG_RESULT([no])
        AC_MSG_ERROR([--with-mpi: the MPI C compiler '$MPICC' is not found])])])
  CC=$MPICC
])
])

AC_DEFUN([JAM_MPI_CHECK], [
AC_REQUIRE([AC_PROG_CC])dnl
JAM_MPI=no
AS_IF([test "x$with_mpi" = xyes], [
  AC_CACHE_CHECK([whether $CC compiles and links an MPI program], [jam_cv_mpi_link],
    [AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <mpi.h>]],
       [[int provided;
         if (MPI_Init_thread(0, 0, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
           return 1;
         return MPI_Finalize();]])],
     [jam_cv_mpi_link=yes], [jam_cv_mpi_link=no])])
  AS_IF([test "x$jam_cv_mpi_link" != xyes],
    [AC_MSG_FAILURE([--with-mpi: $CC does not compile and link a program that includes mpi.h and calls MPI_Init_thread; give a working MPI C compiler as MPICC=... (see config.log)])])
  dnl Which MPI, from its own macros: the launcher must be this MPI's one.
  AC_CACHE_CHECK([which MPI $CC uses], [jam_cv_mpi_impl],
    [AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[#include <mpi.h>
#ifndef OPEN_MPI
#error not Open MPI
#endif]], [])], [jam_cv_mpi_impl="Open MPI"],
     [AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[#include <mpi.h>
#ifndef MPICH
#error not MPICH
#endif]], [])], [jam_cv_mpi_impl=MPICH], [jam_cv_mpi_impl=other])])])
  AC_ARG_VAR([MPIEXEC], [the MPI launcher for the tests of an MPI build])
  AS_IF([test -z "$MPIEXEC"], [
    AS_CASE([$jam_cv_mpi_impl],
      ["Open MPI"], [AC_PATH_PROGS([MPIEXEC], [mpiexec.openmpi mpiexec mpirun])],
      [MPICH], [AC_PATH_PROGS([MPIEXEC], [mpiexec.mpich mpiexec.hydra mpiexec mpirun])],
      [AC_PATH_PROGS([MPIEXEC], [mpiexec mpirun])])])
  AC_DEFINE([HAVE_MPI], [1], [Define to 1 to build the MPI engine (--with-mpi).])
  JAM_MPI=yes
])
AC_SUBST([JAM_MPI])
AC_SUBST([MPIEXEC])
])
