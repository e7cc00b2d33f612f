/* jam_stats.h -- mergeable moments, least-squares lines and power laws, log-binned histograms. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_STATS_H
#define JAM_STATS_H

#include <stdint.h>
#include "jam_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Count, mean and sum of squared deviations (Welford), mergeable with Chan
   et al.'s pairwise formula; start from JAM_STATS_MOMENTS_ZERO. */
typedef struct jam_stats_moments {
  int64_t n;
  double mean;
  double m2;
} jam_stats_moments;

#ifdef __cplusplus /* a compound literal is C only */
#define JAM_STATS_MOMENTS_ZERO (jam_stats_moments{0, 0.0, 0.0})
#else
#define JAM_STATS_MOMENTS_ZERO ((jam_stats_moments){0, 0.0, 0.0})
#endif

/* jam_stats_moments_add: include the value x. */
void jam_stats_moments_add(jam_stats_moments *m, double x);

/* jam_stats_moments_merge: a <- the moments of the union of a's and b's values. */
void jam_stats_moments_merge(jam_stats_moments *a, const jam_stats_moments *b);

/* jam_stats_moments_mean: the mean, NaN when n = 0. */
double jam_stats_moments_mean(const jam_stats_moments *m);

/* jam_stats_moments_sd: the sample standard deviation (n-1), NaN when n < 2. */
double jam_stats_moments_sd(const jam_stats_moments *m);

/* jam_stats_moments_sem: the standard error of the mean sd/sqrt(n), NaN when n < 2. */
double jam_stats_moments_sem(const jam_stats_moments *m);

/* A straight line y = intercept + slope x fitted by least squares, each
   point weighing w[i] (a weight is 1/sigma^2 for an error sigma of y). */
typedef struct jam_stats_linfit_result {
  int64_t n;        /* points fitted */
  double intercept; /* a */
  double slope;     /* b */
  double slope_err; /* standard error of b: 1/sqrt(Sxx) with weights; without,
                       the residual scatter sqrt(chi2/(n-2)) / sqrt(Sxx), NaN
                       when n <= 2 */
  double chi2;      /* sum of w (y - a - b x)^2 */
} jam_stats_linfit_result;

/* jam_stats_linfit: fit the n points (x[i], y[i]) with weights w (NULL:
   every weight 1), in two passes about the weighted means of x and y (so
   large x, such as step numbers, lose no digits to cancelling sums). Every
   value must be finite and every weight positive; the caller chooses the
   points (x, y, w are read only and stay the caller's). Returns JAM_OK, or
   JAM_EINVAL when n < 2 or the x values do not differ (then *fit holds
   n = 0 and NaNs). */
jam_status jam_stats_linfit(const double *x, const double *y, const double *w, int64_t n,
                     jam_stats_linfit_result *fit);

/* A fit y = prefactor * x^exponent by weighted least squares of ln y on
   ln x (jam_stats_linfit); each point weighs 1/s^2 with s = yerr/y, the
   error of ln y, taken as at least 1e-12 (all weights 1 when no errors are
   given). */
typedef struct jam_stats_powerfit_result {
  int n;              /* points used (x > 0, y > 0, finite) */
  double exponent;    /* slope b */
  double exponent_err;/* its standard error; from the scatter when no errors */
  double prefactor;   /* A */
  double chi2_dof;    /* weighted residual sum / (n - 2); NaN when n <= 2 */
} jam_stats_powerfit_result;

/* jam_stats_powerfit: fit the n points (x[i], y[i]) with optional errors
   yerr (NULL: unweighted). Points with x <= 0, y <= 0, a non-finite value
   or a negative or non-finite error are skipped. Returns JAM_OK;
   JAM_EINVAL when fewer than 2 points remain or their x values do not
   differ, JAM_ENOMEM (working arrays of n points): *fit then holds n = 0
   and NaNs. */
jam_status jam_stats_powerfit(const double *x, const double *y, const double *yerr, int n,
                       jam_stats_powerfit_result *fit);

/* jam_stats_hurwitz_zeta: zeta(s, q) = sum over k >= 0 of (q + k)^-s for
   s > 1, q > 0 (direct sum plus an Euler-Maclaurin tail, relative error
   below 1e-12 for s >= 1.05). */
double jam_stats_hurwitz_zeta(double s, double q);

/* The discrete power law p(x) = x^-alpha / zeta(alpha, xmin), x >= xmin,
   fitted by maximum likelihood (Clauset, Shalizi and Newman 2009). */
typedef struct jam_stats_plfit_result {
  int64_t xmin;     /* chosen by the smallest Kolmogorov-Smirnov distance */
  int64_t ntail;    /* data points >= xmin */
  double alpha;     /* the maximum-likelihood exponent */
  double alpha_err; /* bootstrap standard deviation (xmin held fixed) */
  double ks;        /* KS distance of the tail from the fitted law */
  double p_value;   /* fraction of synthetic tails (fitted law, same size,
                       xmin held fixed) with a KS distance >= ks */
} jam_stats_plfit_result;

/* jam_stats_plfit_alpha: the MLE of alpha for the n sorted values x[] >=
   xmin (alpha searched in (1, 8)), and their KS distance from that law in
   *ks (may be NULL). */
double jam_stats_plfit_alpha(const int64_t *x, int64_t n, int64_t xmin, double *ks);

struct jam_rng;
/* jam_stats_plfit: fit x[0..n-1] (sorted ascending, values >= 1): for each
   candidate xmin (the distinct values with at least min_tail points at or
   above them, up to xmin_max) the MLE alpha and its KS distance; keep the
   smallest distance. Then `boot` bootstrap resamples (with xmin fixed) for
   alpha_err and `boot` synthetic tails for p_value, drawing from rng. x is
   not modified (it stays the caller's). Returns JAM_OK; JAM_EINVAL if no
   candidate has enough points (*fit: xmin = ntail = 0, NaNs); JAM_ENOMEM
   (the bootstrap's m values) with the fit found but alpha_err and p_value
   NaN. */
jam_status jam_stats_plfit(const int64_t *x, int64_t n, int64_t min_tail, int64_t xmin_max, int boot,
                    struct jam_rng *rng, jam_stats_plfit_result *fit);

/* Logarithmic bins over the integers 1..: bin k holds the integers in
   [ceil(10^(k/per_decade)), ceil(10^((k+1)/per_decade)) - 1], empty-width
   bins skipped. */
typedef struct jam_stats_loghist {
  int nbins;
  int64_t *lo, *hi; /* integer bounds, inclusive, owned */
  int64_t *count;   /* owned */
  int64_t total;
} jam_stats_loghist;

/* jam_stats_loghist_make: bins with per_decade >= 1 bins per decade
   covering 1..max, filled with the n values x[] (values < 1 and above the
   last bin are ignored; total counts the others). The arrays are owned by
   *h: free them with jam_stats_loghist_free, also after a failure (h then
   holds none). Returns JAM_OK, JAM_EINVAL (per_decade < 1) or JAM_ENOMEM. */
jam_status jam_stats_loghist_make(jam_stats_loghist *h, const int64_t *x, int64_t n, int64_t max, int per_decade);

/* jam_stats_loghist_free: release the arrays of h and zero it (a zeroed or
   freed h may be freed again). */
void jam_stats_loghist_free(jam_stats_loghist *h);

#ifdef __cplusplus
}
#endif

#endif
