/* jam_gpscript.h -- standalone gnuplot scripts that draw space-time .dat files. */
#ifndef JAM_GPSCRIPT_H
#define JAM_GPSCRIPT_H

#include <stdint.h>

/* jam_gpscript_spacetime: write to `path` (atomically) a gnuplot script
   that draws the space-time file `dat` (columns t car x v) of a road of L
   cells as an image: `gnuplot path` writes dat's name with .png and .pdf.
   title is the plot's title, cmdline the command recorded in the header.
   Returns JAM_OK or JAM_EIO/JAM_ENOMEM (errno set). */
int jam_gpscript_spacetime(const char *path, const char *dat, const char *cmdline, int64_t L,
                           const char *title);

#endif
