/* jam_progress.h -- the progress line of a long ensemble run, on stderr when it is a terminal. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_PROGRESS_H
#define JAM_PROGRESS_H

#include <stdint.h>
#include <stdio.h>

#include "jam_ensemble.h"

/* The state of one command's display: "\rjamlab <cmd>: D/T <unit>, R/s,
   S s left", redrawn at most five times a second over the previous line
   (what it does not cover is blanked); R is the rate over the last
   JAM_PROGRESS_WINDOW redraws (a moving window, about 6 s), so the time
   left follows a rate that changes. A command made of several runs
   (platoon --scan, figure) counts them as one: before run k it sets `base`
   to the items of the runs before and `total` to the items of all runs. */
#define JAM_PROGRESS_WINDOW 32
typedef struct jam_progress {
  const char *cmd;  /* the command's name */
  const char *unit; /* what is counted: "samples", "replicas" */
  double start, last;
  int64_t base;  /* items finished before the current run */
  int64_t total; /* items of all the runs; 0: the current run's total */
  int shown;     /* a line is on the terminal without its newline */
  int width;     /* the length of that line */
  double win_t[JAM_PROGRESS_WINDOW]; /* the moving window: times ... */
  int64_t win_done[JAM_PROGRESS_WINDOW]; /* ... and items done then */
  int nwin, next;
} jam_progress;

/* jam_progress_start: start the clock of *p for command cmd counting
   `unit` (static strings the caller keeps), base 0, the given total (0:
   each run's own). Returns the callback to give the library with p as
   its argument: jam_progress_show when stderr is a terminal, else NULL
   (no display when stderr is a file). */
jam_ensemble_progress jam_progress_start(jam_progress *p, const char *cmd, const char *unit,
                                         int64_t total);

/* jam_progress_rate: add the point (t seconds, done items) to p's moving
   window and return the rate from the oldest point kept to it (items per
   second; 0 before time has passed). */
double jam_progress_rate(jam_progress *p, double t, int64_t done);

/* jam_progress_draw: the display at time t (seconds, on p's clock) with
   done of total items, to out: at most every 0.2 s (always when done >=
   total), "\r" + the line, blanks over the rest of a longer previous line,
   and a newline when done >= total. jam_progress_show calls it on stderr. */
void jam_progress_draw(jam_progress *p, FILE *out, double t, int64_t done, int64_t total);

/* jam_progress_show: the jam_ensemble_progress callback: `done` of
   `total` items of the current run are finished (arg is the
   jam_progress). Ends the line when everything is done. */
void jam_progress_show(void *arg, int64_t done, int64_t total);

/* jam_progress_finish: end a line left open (the thread that reports
   may not run the last item; a stopped or failed run ends early), so the
   next message starts on a line of its own. */
void jam_progress_finish(jam_progress *p);

#endif
