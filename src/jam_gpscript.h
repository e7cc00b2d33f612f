/* jam_gpscript.h -- standalone gnuplot scripts built from the embedded plots/ scripts. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_GPSCRIPT_H
#define JAM_GPSCRIPT_H

#include <stdint.h>

#include "jam_dat.h"

/* jam_gpscript_spacetime_write: write to g, an output already open (its
   name is path; jam_out opens it), a gnuplot script that draws the
   space-time file `dat` (columns t car x v) of a road of L cells as an
   image: `gnuplot path` writes dat's name with .png and .pdf. title is the
   plot's title, cmdline the command recorded in the header. Errors are left
   in g for its close. */
void jam_gpscript_spacetime_write(jam_dat *g, const char *path, const char *dat,
                                  const char *cmdline, int64_t L, const char *title);

/* jam_gpscript_find: the text of the embedded plots/<name> (e.g.
   "fig03.gp"), or NULL if there is none. The program carries every script
   of plots/, so that it needs no installed file to draw a figure. */
const char *jam_gpscript_find(const char *name);

/* jam_gpscript_figure: write to `path` (atomically) the standalone script
   of figure `name`: <name>.gp with every script it loads inlined, reading
   its .dat files from datadir (default: the current directory) and writing
   outbase.png and outbase.pdf (default: name). The scripts come from the
   directory dir (e.g. the installed copies, or edited ones), or the
   embedded plots/ when dir is NULL. scale is shown on the images; header
   (lines separated by newlines) goes, as comments, at the top. Returns
   JAM_OK; JAM_EINVAL (no embedded script for name) or JAM_EIO (none in
   dir; errno set); or a write failure JAM_EIO/JAM_ENOMEM (errno set). */
int jam_gpscript_figure(const char *path, const char *name, const char *scale,
                        const char *header, const char *dir);

/* jam_gpscript_readable: JAM_OK if jam_gpscript_figure would find the
   script of figure name (in dir, or embedded when dir is NULL); else as
   jam_gpscript_figure's errors, with errno set. */
int jam_gpscript_readable(const char *dir, const char *name);

#endif
