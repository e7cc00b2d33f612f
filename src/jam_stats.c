/* jam_stats.c -- Welford moments with a pairwise merge; log-log least squares. */
#include <math.h>

#include "jam_stats.h"

void jam_moments_add(jam_moments *m, double x) {
  m->n++;
  double d = x - m->mean;
  m->mean += d / (double)m->n;
  m->m2 += d * (x - m->mean);
}

void jam_moments_merge(jam_moments *a, const jam_moments *b) {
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

double jam_moments_mean(const jam_moments *m) {
  return m->n > 0 ? m->mean : NAN;
}

double jam_moments_sd(const jam_moments *m) {
  return m->n > 1 ? sqrt(m->m2 / (double)(m->n - 1)) : NAN;
}

double jam_moments_sem(const jam_moments *m) {
  return m->n > 1 ? jam_moments_sd(m) / sqrt((double)m->n) : NAN;
}

/* Point i of a fit: 1 with its logs and weight, 0 if it must be skipped. */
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

int jam_stats_powerfit(const double *x, const double *y, const double *yerr, int n,
                       jam_powerfit *fit) {
  double sw = 0, mx = 0, my = 0, sxx = 0, sxy = 0, chi2 = 0, lx, ly, w;
  int used = 0;
  *fit = (jam_powerfit){0, NAN, NAN, NAN, NAN};
  for (int i = 0; i < n; i++)
    if (fit_point(x, y, yerr, i, &lx, &ly, &w)) {
      sw += w;
      mx += w * lx;
      my += w * ly;
      used++;
    }
  if (used < 2)
    return -1;
  mx /= sw;
  my /= sw;
  for (int i = 0; i < n; i++)
    if (fit_point(x, y, yerr, i, &lx, &ly, &w)) {
      sxx += w * (lx - mx) * (lx - mx);
      sxy += w * (lx - mx) * (ly - my);
    }
  if (!(sxx > 0))
    return -1;
  double b = sxy / sxx, a = my - b * mx;
  for (int i = 0; i < n; i++)
    if (fit_point(x, y, yerr, i, &lx, &ly, &w))
      chi2 += w * (ly - a - b * lx) * (ly - a - b * lx);
  fit->n = used;
  fit->exponent = b;
  fit->prefactor = exp(a);
  fit->chi2_dof = used > 2 ? chi2 / (used - 2) : NAN;
  /* with errors: 1/sqrt(Sxx); without: scaled by the residual scatter */
  double scale = yerr ? 1.0 : (used > 2 ? sqrt(chi2 / (used - 2)) : NAN);
  fit->exponent_err = scale / sqrt(sxx);
  return 0;
}
