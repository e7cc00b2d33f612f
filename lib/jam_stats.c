/* jam_stats.c -- Welford moments with a pairwise merge; least squares; power-law fits; log bins. */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "jam_rng.h"
#include "jam_stats.h"
#include "jam_status.h"

void jam_stats_moments_add(jam_stats_moments *m, double x) {
  m->n++;
  double d = x - m->mean;
  m->mean += d / (double)m->n;
  m->m2 += d * (x - m->mean);
}

void jam_stats_moments_merge(jam_stats_moments *a, const jam_stats_moments *b) {
  if (b->n == 0)
    return;
  if (a->n == 0) {
    *a = *b;
    return;
  }
  double n = (double)(a->n + b->n), d = b->mean - a->mean;
  a->mean += d * (double)b->n / n;
  a->m2 += b->m2 + d * d * (double)a->n * (double)b->n / n;
  a->n += b->n;
}

double jam_stats_moments_mean(const jam_stats_moments *m) {
  return m->n > 0 ? m->mean : NAN;
}

double jam_stats_moments_sd(const jam_stats_moments *m) {
  return m->n > 1 ? sqrt(m->m2 / (double)(m->n - 1)) : NAN;
}

double jam_stats_moments_sem(const jam_stats_moments *m) {
  return m->n > 1 ? jam_stats_moments_sd(m) / sqrt((double)m->n) : NAN;
}

jam_status jam_stats_linfit(const double *x, const double *y, const double *w, int64_t n,
                     jam_stats_linfit_result *fit) {
  double sw = 0, mx = 0, my = 0, sxx = 0, sxy = 0, chi2 = 0;
  *fit = (jam_stats_linfit_result){0, NAN, NAN, NAN, NAN};
  if (n < 2)
    return JAM_EINVAL;
  for (int64_t i = 0; i < n; i++) {
    double wi = w ? w[i] : 1.0;
    sw += wi;
    mx += wi * x[i];
    my += wi * y[i];
  }
  mx /= sw;
  my /= sw;
  for (int64_t i = 0; i < n; i++) {
    double wi = w ? w[i] : 1.0;
    sxx += wi * (x[i] - mx) * (x[i] - mx);
    sxy += wi * (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0))
    return JAM_EINVAL;
  double b = sxy / sxx, a = my - b * mx;
  for (int64_t i = 0; i < n; i++) {
    double wi = w ? w[i] : 1.0;
    chi2 += wi * (y[i] - a - b * x[i]) * (y[i] - a - b * x[i]);
  }
  /* with weights: 1/sqrt(Sxx); without: scaled by the residual scatter */
  double scale = w ? 1.0 : (n > 2 ? sqrt(chi2 / (n - 2)) : NAN);
  *fit = (jam_stats_linfit_result){n, a, b, scale / sqrt(sxx), chi2};
  return JAM_OK;
}

/* Point i of a power fit: 1 with its logs and weight, 0 if it must be skipped. */
static int fit_point(const double *x, const double *y, const double *yerr, int i,
                     double *lx, double *ly, double *w) {
  if (!(x[i] > 0 && y[i] > 0 && isfinite(x[i]) && isfinite(y[i])))
    return 0;
  *w = 1;
  if (yerr) {
    double s = yerr[i] / y[i]; /* the error of ln y */
    if (!(s >= 0 && isfinite(s)))
      return 0;
    if (s < 1e-12) /* an exact point (all samples equal): a very heavy weight */
      s = 1e-12;
    *w = 1 / (s * s);
  }
  *lx = log(x[i]);
  *ly = log(y[i]);
  return 1;
}

jam_status jam_stats_powerfit(const double *x, const double *y, const double *yerr, int n,
                       jam_stats_powerfit_result *fit) {
  *fit = (jam_stats_powerfit_result){0, NAN, NAN, NAN, NAN};
  size_t size = (size_t)(n > 0 ? n : 1) * sizeof(double);
  double *lx = malloc(size), *ly = malloc(size), *w = malloc(size);
  int used = 0, st = JAM_ENOMEM;
  if (lx && ly && w) {
    for (int i = 0; i < n; i++)
      used += fit_point(x, y, yerr, i, &lx[used], &ly[used], &w[used]);
    jam_stats_linfit_result line;
    st = jam_stats_linfit(lx, ly, yerr ? w : NULL, used, &line);
    if (st == JAM_OK)
      *fit = (jam_stats_powerfit_result){used, line.slope, line.slope_err, exp(line.intercept),
                                         used > 2 ? line.chi2 / (used - 2) : NAN};
  }
  free(lx);
  free(ly);
  free(w);
  return st;
}

double jam_stats_hurwitz_zeta(double s, double q) {
  const int K = 16;
  double sum = 0;
  for (int k = 0; k < K; k++)
    sum += pow(q + k, -s);
  double a = q + K, a_s = pow(a, -s);
  /* Euler-Maclaurin: integral, half the first term, three Bernoulli terms */
  double a2 = a * a;
  sum += a * a_s / (s - 1) + 0.5 * a_s + s * a_s / (12 * a) -
         s * (s + 1) * (s + 2) * a_s / (720 * a2 * a) +
         s * (s + 1) * (s + 2) * (s + 3) * (s + 4) * a_s / (30240 * a2 * a2 * a);
  return sum;
}

/* Log-likelihood of alpha for the tail: -n ln zeta(alpha, xmin) - alpha S. */
static double pl_loglik(double alpha, int64_t n, double sumlog, int64_t xmin) {
  return -(double)n * log(jam_stats_hurwitz_zeta(alpha, (double)xmin)) - alpha * sumlog;
}

/* KS distance of the sorted tail x[0..n-1] (all >= xmin) from the law. */
static double pl_ks(const int64_t *x, int64_t n, int64_t xmin, double alpha) {
  double z0 = jam_stats_hurwitz_zeta(alpha, (double)xmin), d = 0;
  for (int64_t i = 0; i < n;) {
    int64_t j = i;
    while (j < n && x[j] == x[i])
      j++;
    /* P(X >= x_i): empirical (n - i)/n, model zeta(alpha, x_i)/zeta(alpha, xmin);
       and just above x_i: (n - j)/n against zeta(alpha, x_i + 1)/z0 */
    double m0 = jam_stats_hurwitz_zeta(alpha, (double)x[i]) / z0;
    double m1 = jam_stats_hurwitz_zeta(alpha, (double)x[i] + 1) / z0;
    double e0 = (double)(n - i) / n, e1 = (double)(n - j) / n;
    d = fmax(d, fmax(fabs(e0 - m0), fabs(e1 - m1)));
    i = j;
  }
  return d;
}

double jam_stats_plfit_alpha(const int64_t *x, int64_t n, int64_t xmin, double *ks) {
  double sumlog = 0;
  for (int64_t i = 0; i < n; i++)
    sumlog += log((double)x[i]);
  /* golden-section search for the maximum of the (concave) likelihood */
  double a = 1.0001, b = 8, g = 0.5 * (sqrt(5.0) - 1);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = pl_loglik(c, n, sumlog, xmin), fd = pl_loglik(d, n, sumlog, xmin);
  for (int it = 0; it < 100 && b - a > 1e-9; it++) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = pl_loglik(c, n, sumlog, xmin);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = pl_loglik(d, n, sumlog, xmin);
    }
  }
  double alpha = 0.5 * (a + b);
  if (ks)
    *ks = pl_ks(x, n, xmin, alpha);
  return alpha;
}

static int cmp_i64(const void *a, const void *b) {
  int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
  return (x > y) - (x < y);
}

jam_status jam_stats_plfit(const int64_t *x, int64_t n, int64_t min_tail, int64_t xmin_max, int boot,
                    jam_rng *rng, jam_stats_plfit_result *fit) {
  *fit = (jam_stats_plfit_result){0, 0, NAN, NAN, NAN, NAN};
  double best = HUGE_VAL;
  for (int64_t i = 0; i < n && n - i >= min_tail && x[i] <= xmin_max;) {
    double ks;
    double alpha = jam_stats_plfit_alpha(x + i, n - i, x[i], &ks);
    if (ks < best) {
      best = ks;
      *fit = (jam_stats_plfit_result){x[i], n - i, alpha, NAN, ks, NAN};
    }
    int64_t j = i;
    while (j < n && x[j] == x[i])
      j++;
    i = j;
  }
  if (fit->ntail == 0)
    return JAM_EINVAL;
  if (boot <= 0)
    return JAM_OK;
  const int64_t m = fit->ntail;
  const int64_t *tail = x + (n - m);
  int64_t *y = malloc((size_t)m * sizeof *y);
  if (!y)
    return JAM_ENOMEM;
  jam_stats_moments a = JAM_STATS_MOMENTS_ZERO;
  int64_t worse = 0;
  for (int b = 0; b < boot; b++) {
    /* a bootstrap resample of the tail: the spread of alpha */
    for (int64_t k = 0; k < m; k++)
      y[k] = tail[jam_rng_below(rng, (uint64_t)m)];
    qsort(y, (size_t)m, sizeof *y, cmp_i64);
    jam_stats_moments_add(&a, jam_stats_plfit_alpha(y, m, fit->xmin, NULL));
    /* a synthetic tail from the fitted law (the continuous approximation
       of Clauset et al., rounded): its KS distance after its own fit */
    for (int64_t k = 0; k < m; k++) {
      double u = jam_rng_uniform(rng);
      y[k] = (int64_t)floor(((double)fit->xmin - 0.5) * pow(1 - u, -1 / (fit->alpha - 1)) + 0.5);
      if (y[k] < fit->xmin)
        y[k] = fit->xmin;
    }
    qsort(y, (size_t)m, sizeof *y, cmp_i64);
    double ks;
    jam_stats_plfit_alpha(y, m, fit->xmin, &ks);
    worse += ks >= fit->ks;
  }
  free(y);
  fit->alpha_err = jam_stats_moments_sd(&a);
  fit->p_value = (double)worse / boot;
  return JAM_OK;
}

jam_status jam_stats_loghist_make(jam_stats_loghist *h, const int64_t *x, int64_t n, int64_t max, int per_decade) {
  memset(h, 0, sizeof *h);
  if (per_decade < 1)
    return JAM_EINVAL;
  int cap = (int)(per_decade * (log10((double)(max > 1 ? max : 1)) + 1)) + 2;
  h->lo = malloc((size_t)cap * sizeof *h->lo);
  h->hi = malloc((size_t)cap * sizeof *h->hi);
  h->count = calloc((size_t)cap, sizeof *h->count);
  if (!h->lo || !h->hi || !h->count) {
    jam_stats_loghist_free(h);
    return JAM_ENOMEM;
  }
  int64_t next = 1;
  for (int k = 0; next <= max && h->nbins < cap; k++) {
    int64_t hi = (int64_t)ceil(pow(10, (k + 1.0) / per_decade) - 1e-9) - 1;
    if (hi < next)
      continue;
    h->lo[h->nbins] = next;
    h->hi[h->nbins] = hi;
    h->nbins++;
    next = hi + 1;
  }
  for (int64_t i = 0; i < n; i++) {
    if (x[i] < 1)
      continue;
    int lo = 0, hi = h->nbins - 1;
    if (x[i] > h->hi[hi])
      continue;
    while (lo < hi) { /* the bin holding x[i] */
      int mid = (lo + hi) / 2;
      if (h->hi[mid] < x[i])
        lo = mid + 1;
      else
        hi = mid;
    }
    h->count[lo]++;
    h->total++;
  }
  return JAM_OK;
}

void jam_stats_loghist_free(jam_stats_loghist *h) {
  free(h->lo);
  free(h->hi);
  free(h->count);
  memset(h, 0, sizeof *h);
}
