/* jam_gpscript.c -- standalone gnuplot scripts built from the embedded plots/ scripts. */
#include <config.h>

#include <stdio.h>
#include <string.h>

#include "jam_dat.h"
#include "jam_gpscript.h"
#include "jam_status.h"
#include "plots_gp.h"

/* A gnuplot single-quoted string: ' doubles. */
static void quoted(jam_dat *g, const char *s) {
  jam_dat_printf(g, "'");
  for (; *s; s++)
    jam_dat_printf(g, *s == '\'' ? "''" : "%c", *s);
  jam_dat_printf(g, "'");
}

const char *jam_gpscript_find(const char *name) {
  for (size_t i = 0; i < sizeof plot_scripts / sizeof plot_scripts[0]; i++)
    if (strcmp(name, plot_scripts[i].name) == 0)
      return plot_scripts[i].text;
  return NULL;
}

/* The embedded script a line loads ('load ... "NAME.gp"'), or NULL. */
static const char *loaded(const char *line, size_t len, char *name, size_t size) {
  if (len < 5 || strncmp(line, "load ", 5) != 0)
    return NULL;
  const char *end = line + len, *q = end;
  while (q > line && (q[-1] == ' ' || q[-1] == '\r'))
    q--;
  if (q - line < 2 || q[-1] != '"')
    return NULL;
  const char *open = q - 2;
  while (open > line && open[0] != '"')
    open--;
  size_t n = (size_t)(q - 1 - (open + 1));
  if (open[0] != '"' || n == 0 || n >= size)
    return NULL;
  memcpy(name, open + 1, n);
  name[n] = '\0';
  return jam_gpscript_find(name);
}

/* Write text with every load of an embedded script replaced by its text. */
static void inline_loads(jam_dat *g, const char *text, int depth) {
  while (*text) {
    size_t len = strcspn(text, "\n");
    char name[64];
    const char *sub = depth < 4 ? loaded(text, len, name, sizeof name) : NULL;
    if (sub) {
      jam_dat_printf(g, "# ---- %s (inlined) ----\n", name);
      inline_loads(g, sub, depth + 1);
      jam_dat_printf(g, "# ---- end of %s ----\n", name);
    } else {
      jam_dat_printf(g, "%.*s\n", (int)len, text);
    }
    text += len + (text[len] == '\n');
  }
}

int jam_gpscript_figure(const char *path, const char *name, const char *scale,
                        const char *header) {
  char script[64];
  snprintf(script, sizeof script, "%s.gp", name);
  const char *text = jam_gpscript_find(script);
  if (!text)
    return JAM_EINVAL;
  jam_dat *g;
  int st = jam_dat_open(&g, path);
  if (st != 0)
    return st;
  jam_dat_printf(g, "# %s -- standalone gnuplot script for %s, written by %s\n", script, name,
                 PACKAGE_STRING);
  for (const char *h = header; *h;) {
    size_t len = strcspn(h, "\n");
    jam_dat_printf(g, "# %.*s\n", (int)len, h);
    h += len + (h[len] == '\n');
  }
  jam_dat_printf(g, "# Run it where its .dat files are: gnuplot %s (writes %s.png and %s.pdf);\n"
                    "# gnuplot -e \"datadir='DIR/'; outbase='OUT'\" %s reads and writes "
                    "elsewhere.\n",
                 script, name, name, script);
  jam_dat_printf(g, "if (!exists(\"datadir\")) datadir = \"\"\nif (!exists(\"outbase\")) "
                    "outbase = \"%s\"\nscale = ",
                 name);
  quoted(g, scale);
  jam_dat_printf(g, "\n");
  inline_loads(g, text, 0);
  return jam_dat_close(g);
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
  jam_dat_printf(g, "\n%s", jam_gpscript_find("spacetime.gp"));
  return jam_dat_close(g);
}
