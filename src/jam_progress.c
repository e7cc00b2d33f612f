/* jam_progress.c -- samples done, rate and time left of an ensemble run, five times a second. */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <config.h>

#include <stdio.h>
#include <time.h>
#include <unistd.h>

#include "jam_progress.h"

static double now_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

jam_ensemble_progress jam_progress_start(jam_progress *p, const char *cmd, const char *unit,
                                         int64_t total) {
  *p = (jam_progress){cmd, unit, now_seconds(), 0, 0, total, 0};
  return isatty(STDERR_FILENO) ? jam_progress_show : NULL;
}

void jam_progress_show(void *arg, int64_t done, int64_t total) {
  jam_progress *p = arg;
  done += p->base;
  total = p->total > 0 ? p->total : total;
  double t = now_seconds();
  if (t - p->last < 0.2 && done < total)
    return;
  p->last = t;
  double rate = done / (t - p->start + 1e-9);
  fprintf(stderr, "\rjamlab %s: %lld/%lld %s, %.3g/s, %.0f s left   ", p->cmd, (long long)done,
          (long long)total, p->unit, rate, (double)(total - done) / rate);
  p->shown = done < total;
  if (done == total)
    fputc('\n', stderr);
}

void jam_progress_finish(jam_progress *p) {
  if (p->shown)
    fputc('\n', stderr);
  p->shown = 0;
}
