/* jam_chaos.c -- float against double, L against L + dL: distances and growth rates. */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "jam_chaos.h"
#include "jam_stats.h"
#include "jam_status.h"

jam_status jam_chaos_distance(const jam_cont *a, const jam_cont *b, double *work, double *d) {
  int32_t N = jam_cont_n(a);
  if (jam_cont_n(b) != N)
    return JAM_EINVAL;
  double *xa = work, *xb = work + N;
  jam_cont_get(a, xa, NULL);
  jam_cont_get(b, xb, NULL);
  double s = 0, La = jam_cont_length(a), Lb = jam_cont_length(b);
  for (int32_t i = 0; i < N; i++) {
    double da = xa[N - 1] - xa[i], db = xb[N - 1] - xb[i];
    da += da < 0 ? La : 0;
    db += db < 0 ? Lb : 0;
    s += (da - db) * (da - db);
  }
  *d = sqrt(s / N);
  return JAM_OK;
}

jam_status jam_chaos_growth(const double *d, int64_t rows, int64_t every, double *rate) {
  double *t = malloc((size_t)(rows > 0 ? rows : 1) * sizeof *t);
  double *y = malloc((size_t)(rows > 0 ? rows : 1) * sizeof *y);
  int64_t n = 0;
  *rate = NAN;
  if (!t || !y) {
    free(t);
    free(y);
    return JAM_ENOMEM;
  }
  for (int64_t r = 0; r < rows; r++)
    if (d[r] > 1e-9 && d[r] < 1e-1) {
      t[n] = (double)(r * every);
      y[n++] = log(d[r]);
    }
  jam_stats_linfit_result f;
  if (n >= 3 && jam_stats_linfit(t, y, NULL, n, &f) == JAM_OK)
    *rate = f.slope;
  free(t);
  free(y);
  return JAM_OK;
}

/* The first row step at which d exceeds level, or -1. */
static int64_t first_above(const double *d, int64_t rows, int64_t every, double level) {
  for (int64_t r = 0; r < rows; r++)
    if (d[r] > level)
      return r * every;
  return -1;
}

jam_status jam_chaos_run(const jam_chaos_spec *s, const volatile sig_atomic_t *stop,
                  jam_chaos_result *out) {
  *out = (jam_chaos_result){.every = s->every,
                            .growth_precision = NAN,
                            .growth_length = NAN,
                            .onset_precision = -1,
                            .onset_length = -1,
                            .macro_precision = -1,
                            .macro_length = -1};
  if (s->every < 1 || s->steps < 0)
    return JAM_EINVAL;
  jam_cont *dbl = NULL, *flt = NULL, *lng = NULL;
  int st = jam_cont_alloc(&dbl, s->N, s->L, JAM_CONT_DOUBLE, &s->p);
  if (st == JAM_OK)
    st = jam_cont_alloc(&flt, s->N, s->L, JAM_CONT_FLOAT, &s->p);
  if (st == JAM_OK)
    st = jam_cont_alloc(&lng, s->N, s->L + s->dL, JAM_CONT_DOUBLE, &s->p);
  int64_t rows = s->steps / s->every + 1, k = 0;
  double *work = NULL;
  if (st == JAM_OK) {
    work = malloc(2 * (size_t)s->N * sizeof *work);
    out->d_precision = malloc((size_t)rows * sizeof *out->d_precision);
    out->d_length = malloc((size_t)rows * sizeof *out->d_length);
    if (!work || !out->d_precision || !out->d_length)
      st = JAM_ENOMEM;
  }
  int ok1 = 1, ok2 = 1, ok3 = 1;
  for (int64_t t = 0; t <= s->steps && ok1 && ok2 && ok3 && st == JAM_OK; t++) {
    if ((t & 1023) == 0 && stop && *stop) {
      st = JAM_ECANCELED;
      break;
    }
    if (t > 0) {
      jam_cont_step(dbl, &ok1);
      jam_cont_step(flt, &ok2);
      jam_cont_step(lng, &ok3);
    }
    if (t % s->every)
      continue;
    jam_chaos_distance(dbl, flt, work, &out->d_precision[k]);
    jam_chaos_distance(dbl, lng, work, &out->d_length[k]);
    k++;
  }
  if (st == JAM_OK && !(ok1 && ok2 && ok3))
    st = JAM_EINVAL; /* a platoon wrapped onto itself */
  if (st == JAM_OK) {
    out->rows = k;
    st = jam_chaos_growth(out->d_precision, k, s->every, &out->growth_precision);
  }
  if (st == JAM_OK)
    st = jam_chaos_growth(out->d_length, k, s->every, &out->growth_length);
  if (st == JAM_OK) {
    out->onset_precision = first_above(out->d_precision, k, s->every, 0);
    out->onset_length = first_above(out->d_length, k, s->every, 0);
    out->macro_precision = first_above(out->d_precision, k, s->every, 0.1);
    out->macro_length = first_above(out->d_length, k, s->every, 0.1);
  }
  jam_cont_free(dbl);
  jam_cont_free(flt);
  jam_cont_free(lng);
  free(work);
  return st;
}

void jam_chaos_result_free(jam_chaos_result *r) {
  free(r->d_precision);
  free(r->d_length);
  memset(r, 0, sizeof *r);
}
