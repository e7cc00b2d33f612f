/* jam_stats.h -- mergeable moments and weighted power-law fits. */
#ifndef JAM_STATS_H
#define JAM_STATS_H

#include <stdint.h>

/* Count, mean and sum of squared deviations (Welford), mergeable with Chan
   et al.'s pairwise formula; start from JAM_MOMENTS_ZERO. */
typedef struct jam_moments {
  int64_t n;
  double mean;
  double m2;
} jam_moments;

#define JAM_MOMENTS_ZERO ((jam_moments){0, 0.0, 0.0})

/* jam_moments_add: include the value x. */
void jam_moments_add(jam_moments *m, double x);

/* jam_moments_merge: a <- the moments of the union of a's and b's values. */
void jam_moments_merge(jam_moments *a, const jam_moments *b);

/* jam_moments_mean: the mean, NaN when n = 0. */
double jam_moments_mean(const jam_moments *m);

/* jam_moments_sd: the sample standard deviation (n-1), NaN when n < 2. */
double jam_moments_sd(const jam_moments *m);

/* jam_moments_sem: the standard error of the mean sd/sqrt(n), NaN when n < 2. */
double jam_moments_sem(const jam_moments *m);

/* A fit y = prefactor * x^exponent by weighted least squares of ln y on
   ln x; each point weighs 1/s^2 with s = yerr/y, the error of ln y, taken
   as at least 1e-12 (all weights 1 when no errors are given). */
typedef struct jam_powerfit {
  int n;              /* points used (x > 0, y > 0, finite) */
  double exponent;    /* slope b */
  double exponent_err;/* its standard error; from the scatter when no errors */
  double prefactor;   /* A */
  double chi2_dof;    /* weighted residual sum / (n - 2); NaN when n <= 2 */
} jam_powerfit;

/* jam_stats_powerfit: fit the n points (x[i], y[i]) with optional errors
   yerr (NULL: unweighted). Points with x <= 0, y <= 0, a non-finite value
   or a negative or non-finite error are skipped. Returns 0, or -1 when fewer than 2 points remain or
   the x values do not differ (fit then holds NaNs). */
int jam_stats_powerfit(const double *x, const double *y, const double *yerr, int n,
                       jam_powerfit *fit);

#endif
