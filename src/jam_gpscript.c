/* jam_gpscript.c -- gnuplot scripts around the embedded plots/spacetime.gp. */
#include <config.h>

#include <string.h>

#include "jam_dat.h"
#include "jam_gpscript.h"
#include "spacetime_gp.h"

/* A gnuplot single-quoted string: ' doubles. */
static void quoted(jam_dat *g, const char *s) {
  jam_dat_printf(g, "'");
  for (; *s; s++)
    jam_dat_printf(g, *s == '\'' ? "''" : "%c", *s);
  jam_dat_printf(g, "'");
}

int jam_gpscript_spacetime(const char *path, const char *dat, const char *cmdline, int64_t L,
                           const char *title) {
  jam_dat *g;
  int st = jam_dat_open(&g, path);
  if (st != 0)
    return st;
  size_t n = strlen(dat);
  int strip = n > 4 && strcmp(dat + n - 4, ".dat") == 0;
  jam_dat_printf(g, "# gnuplot script written by %s: draws %s as a space-time image.\n"
                    "# command: %s\n# run: gnuplot %s  (writes the .png and .pdf)\n",
                 PACKAGE_STRING, dat, cmdline, path);
  jam_dat_printf(g, "datafile = ");
  quoted(g, dat);
  jam_dat_printf(g, "\noutbase = datafile[1:strlen(datafile)%s]\nL = %lld\nplottitle = ",
                 strip ? " - 4" : "", (long long)L);
  quoted(g, title);
  jam_dat_printf(g, "\n%s", jam_spacetime_gp);
  return jam_dat_close(g);
}
