/* jam_transient.c -- the checkpointed steady-state and cycle detector that ensembles run. */
/* SPDX-License-Identifier: MIT */
#include <stdlib.h>
#include <string.h>

#include "jam_keys_impl.h"
#include "jam_status.h"
#include "jam_transient.h"

struct jam_transient {
  int32_t N;
  int pinned;
  const jam_rule *rule;
  uint64_t *cur, *prev, *snap;       /* (gap, v) keys: scratch of the exact checks */
  int32_t *fail;                     /* KMP failure table */
  int32_t *x0, *v0;                  /* C(0), for the onset replay */
  int32_t *xc, *vc;                  /* the checkpoint */
  int32_t *xp, *vp;                  /* the configuration before, in a replay */
  uint32_t *coef;                    /* the random odd words of quick_fp */
  jam_steady *ref;                   /* the exact per-step detector, made for a rare replay */
  const volatile sig_atomic_t *stop; /* jam_transient_run gives up when set */
};

/* jam_transient_run compares configurations only every `stride` steps (the
   pair C(t-1), C(t), and the Brent snapshot) and replays from its
   checkpoint to find the exact step. The stride grows with t, from
   STRIDE_MIN to STRIDE (t/8), so that the replay stays a small part of
   short and of long transients alike; Brent's cycle search runs on every
   STRIDE-th configuration once the stride has reached STRIDE. */
#define STRIDE_MIN 8
#define STRIDE 64

/* The cheap fingerprints of jam_transient_run, straight from the cells and
   speeds: fp[0] = P_0 and, when `both`, fp[1] = P_-1, where
   P_s = sum over cars j of c[(j + s) mod N] * key_j (mod 2^32), with
   key_j = gap_j * 2^16 + v_j and c a fixed table of random odd words. C(t)
   is C(t-1) rotated by r cars (key_i(t) = key_{i+r}(t-1)) only if
   P_0(C(t)) = P_-r(C(t-1)): comparing P_0 with P_0 tests r = 0 (what the
   pinned circular schemes need), with P_-1 tests r = 1, the shift of the
   parallel scheme's jammed steady states ("each particle assumes the
   velocity of the car in front"). It is a filter: a match is confirmed
   exactly before anything is reported. */
JAM_KERNEL
static void quick_fp_body(int32_t N, int32_t L, const int32_t *restrict x,
                          const int32_t *restrict v, const uint32_t *restrict c, int both,
                          uint32_t *h0, uint32_t *h1) {
  uint32_t a = 0, b = 0;
  if (both) {
    for (int32_t i = 1; i + 1 < N; i++) {
      int32_t g = x[i + 1] - x[i] - 1;
      g += (g >> 31) & L;
      uint32_t key = (uint32_t)g << 16 ^ (uint32_t)v[i];
      a += c[i] * key;
      b += c[i - 1] * key;
    }
  } else {
    for (int32_t i = 1; i + 1 < N; i++) {
      int32_t g = x[i + 1] - x[i] - 1;
      g += (g >> 31) & L;
      a += c[i] * ((uint32_t)g << 16 ^ (uint32_t)v[i]);
    }
  }
  *h0 = a;
  *h1 = b;
}

static void quick_fp(const jam_transient *s, const jam_ring *r, int both, uint32_t fp[2]) {
  const int32_t N = r->N;
  const uint32_t *c = s->coef;
  quick_fp_body(N, r->L, r->x, r->v, c, both, &fp[0], &fp[1]);
  uint32_t k0 = (uint32_t)jam_ring_gap(r, 0) << 16 ^ (uint32_t)r->v[0];
  fp[0] += c[0] * k0;
  fp[1] += c[N - 1] * k0;
  if (N > 1) {
    uint32_t k = (uint32_t)jam_ring_gap(r, N - 1) << 16 ^ (uint32_t)r->v[N - 1];
    fp[0] += c[N - 1] * k;
    fp[1] += c[N - 2] * k;
  }
}

jam_status jam_transient_alloc(jam_transient **out, int32_t N, const jam_rule *rule) {
  *out = NULL;
  if (N < 1 || jam_rule_check(rule) != JAM_OK)
    return JAM_EINVAL;
  if (!jam_rule_is_deterministic(rule))
    return JAM_ERULE;
  jam_transient *s = calloc(1, sizeof *s);
  if (!s)
    return JAM_ENOMEM;
  s->N = N;
  s->rule = rule;
  s->pinned = jam_rule_is_pinned(rule);
  s->cur = malloc((size_t)N * sizeof *s->cur);
  s->prev = malloc((size_t)N * sizeof *s->prev);
  s->snap = malloc((size_t)N * sizeof *s->snap);
  s->fail = malloc((size_t)N * sizeof *s->fail);
  s->x0 = malloc((size_t)N * sizeof *s->x0);
  s->v0 = malloc((size_t)N * sizeof *s->v0);
  s->xc = malloc((size_t)N * sizeof *s->xc);
  s->vc = malloc((size_t)N * sizeof *s->vc);
  s->xp = malloc((size_t)N * sizeof *s->xp);
  s->vp = malloc((size_t)N * sizeof *s->vp);
  s->coef = malloc((size_t)N * sizeof *s->coef);
  if (!s->cur || !s->prev || !s->snap || !s->fail || !s->x0 || !s->v0 || !s->xc || !s->vc ||
      !s->xp || !s->vp || !s->coef) {
    jam_transient_free(s);
    return JAM_ENOMEM;
  }
  uint64_t z = 0x243f6a8885a308d3ULL; /* fixed: the table is part of the method */
  for (int32_t i = 0; i < N; i++)
    s->coef[i] = (uint32_t)mix64(z += 0x9e3779b97f4a7c15ULL) | 1u;
  *out = s;
  return JAM_OK;
}

void jam_transient_set_stop(jam_transient *s, const volatile sig_atomic_t *stop) {
  s->stop = stop;
}

void jam_transient_free(jam_transient *s) {
  if (!s)
    return;
  free(s->cur);
  free(s->prev);
  free(s->snap);
  free(s->fail);
  free(s->x0);
  free(s->v0);
  free(s->xc);
  free(s->vc);
  free(s->xp);
  free(s->vp);
  free(s->coef);
  jam_steady_free(s->ref);
  free(s);
}

/* Replay from the checkpoint C(t_cp) for up to n steps, looking for the
   first t with C(t+1) = C(t) rotated by 0 (or, not pinned, 1) cars. Returns
   that t with r at C(t+1), or -1 with r at C(t_cp + n) (the check was a
   fingerprint collision). */
static int64_t replay_steady(jam_transient *s, jam_ring *r, int64_t t_cp, int64_t n) {
  const size_t bytes = (size_t)s->N * sizeof *r->x;
  const int both = !s->pinned;
  memcpy(r->x, s->xc, bytes);
  memcpy(r->v, s->vc, bytes);
  uint32_t fp_prev[2], fp[2];
  quick_fp(s, r, both, fp_prev);
  for (int64_t k = 1; k <= n; k++) {
    memcpy(s->xp, r->x, bytes);
    memcpy(s->vp, r->v, bytes);
    jam_rule_step(s->rule, r, NULL);
    quick_fp(s, r, both, fp);
    if (fp[0] == fp_prev[0] || (both && fp[0] == fp_prev[1])) {
      keys_from(r->N, r->L, s->xp, s->vp, s->prev);
      keys_of(r, s->cur);
      if (rotated_by(s->prev, s->cur, s->N, 0) || (both && rotated_by(s->prev, s->cur, s->N, 1)))
        return t_cp + k - 1;
    }
    fp_prev[0] = fp[0];
    fp_prev[1] = fp[1];
  }
  return -1;
}

/* The least d among the candidates unit, then (pow2) 2 unit, 4 unit, ... or
   (otherwise) 2 unit, 3 unit, ..., below max, with C(t+d) equal to r = C(t)
   (labels pinned, or up to rotation); max when none is. */
static int least_period(jam_transient *s, const jam_ring *r, int64_t unit, int64_t max, int pow2,
                        int pinned, int64_t *period) {
  jam_ring *a;
  int status = jam_ring_alloc(&a, r->L, r->N, r->vmax);
  if (status != JAM_OK)
    return status;
  jam_ring_copy(a, r);
  keys_of(r, s->snap);
  *period = max;
  for (int64_t d = unit, done = 0; d < max; d = pow2 ? 2 * d : d + unit) {
    for (; done < d; done++)
      jam_rule_step(s->rule, a, NULL);
    keys_of(a, s->cur);
    if (pinned ? rotated_by(s->snap, s->cur, s->N, 0)
               : is_rotation(s->snap, s->cur, s->N, s->fail)) {
      *period = d;
      break;
    }
  }
  jam_ring_free(a);
  return JAM_OK;
}

/* r is on a cycle (labels pinned) whose period divides q * STRIDE and is a
   multiple of q (q = the period of the configurations seen every STRIDE
   steps): the least d = q*g, g a divisor of STRIDE, with C(t+d) = C(t). */
static int exact_period(jam_transient *s, const jam_ring *r, int64_t q, int64_t *period) {
  return least_period(s, r, q, q * STRIDE, 1, 1, period);
}

/* The least d in 1..p with C(t+d) a translation of C(t) in the label-free
   sense, for r = C(t) on a cycle of pinned period p (the parallel scheme:
   its labels may rotate while the configuration repeats sooner). */
static int free_period(jam_transient *s, const jam_ring *r, int64_t p, int64_t *period) {
  return least_period(s, r, 1, p, 0, 0, period);
}

/* The first t with C(t+1) ~ C(t), by the exact per-step detector from C(0)
   (a steady state whose translation the quick checks do not look for),
   known to lie before step `bound`. */
static int replay_from_start(jam_transient *s, jam_ring *r, int64_t bound, int64_t *tau) {
  int status = s->ref ? JAM_OK : jam_steady_alloc(&s->ref, s->N, s->rule);
  if (status != JAM_OK)
    return status;
  memcpy(r->x, s->x0, (size_t)s->N * sizeof *r->x);
  memcpy(r->v, s->v0, (size_t)s->N * sizeof *r->v);
  status = jam_steady_start(s->ref, r);
  if (status != JAM_OK)
    return status;
  for (int64_t t = 1; t <= bound + 1; t++) {
    jam_rule_step(s->rule, r, NULL);
    if (jam_steady_observe(s->ref, r) == JAM_STEADY_EVENT_FIXED) {
      *tau = t - 1;
      return JAM_OK;
    }
  }
  return JAM_EINVARIANT;
}

/* The onset of a cycle of period p found at step `bound`: the first t with
   C(t+p) ~ C(t), replayed from C(0) with the quick fingerprint as a filter
   (pinned) and an exact comparison; it lies at or before bound - p. */
static int cycle_onset(jam_transient *s, const jam_ring *shape, int64_t p, int64_t bound,
                       int64_t *onset) {
  jam_ring *a = NULL, *b = NULL;
  int status = jam_ring_alloc(&a, shape->L, shape->N, shape->vmax);
  if (status == JAM_OK)
    status = jam_ring_alloc(&b, shape->L, shape->N, shape->vmax);
  if (status != JAM_OK) {
    jam_ring_free(a);
    return status;
  }
  memcpy(a->x, s->x0, (size_t)s->N * sizeof *a->x);
  memcpy(a->v, s->v0, (size_t)s->N * sizeof *a->v);
  jam_ring_copy(b, a);
  for (int64_t k = 0; k < p; k++)
    jam_rule_step(s->rule, b, NULL);
  uint64_t *ka = s->cur, *kb = s->snap; /* scratch: the run is done */
  status = JAM_EINVARIANT;
  int64_t t = 0;
  for (; t <= bound; t++) {
    uint32_t fa[2], fb[2];
    quick_fp(s, a, 0, fa);
    quick_fp(s, b, 0, fb);
    /* pinned: equal keys need equal P_0; free: any rotation, so no filter */
    if (!s->pinned || fa[0] == fb[0]) {
      keys_of(a, ka);
      keys_of(b, kb);
      if (keys_equal(ka, kb, s->N, s->pinned, s->fail)) {
        status = JAM_OK;
        break;
      }
    }
    jam_rule_step(s->rule, a, NULL);
    jam_rule_step(s->rule, b, NULL);
  }
  *onset = t;
  jam_ring_free(a);
  jam_ring_free(b);
  return status;
}

/* 1 if the cells are in ring order: every one in 0..L-1, and cyclically
   strictly increasing from car 0 (exactly one cyclic descent, which also
   makes them distinct). One branch-free pass. */
JAM_KERNEL
static int in_ring_order(int32_t N, int32_t L, const int32_t *restrict x) {
  int32_t bad = 0, descents = 0;
  for (int32_t i = 0; i + 1 < N; i++) {
    bad |= (x[i] < 0) | (x[i] >= L);
    descents += x[i + 1] <= x[i];
  }
  bad |= (x[N - 1] < 0) | (x[N - 1] >= L);
  descents += x[0] <= x[N - 1];
  return !bad && descents == 1;
}

/* The end of a run: the cars must still be in ring order (the detectors'
   contract); a rule that let them overtake gets JAM_ERULE, not an answer. */
static int finish(const jam_ring *r, jam_steady_result *res, jam_steady_result val) {
  if (!in_ring_order(r->N, r->L, r->x))
    return JAM_ERULE;
  *res = val;
  return JAM_OK;
}

jam_status jam_transient_run(jam_transient *s, jam_ring *r, int64_t max_steps,
                             jam_steady_result *res) {
  if (s->N != r->N)
    return JAM_EINVAL;
  const size_t bytes = (size_t)s->N * sizeof *r->x;
  const int both = !s->pinned;
  memcpy(s->x0, r->x, bytes); /* C(0), for the onset replay */
  memcpy(s->v0, r->v, bytes);
  memcpy(s->xc, r->x, bytes);
  memcpy(s->vc, r->v, bytes);
  int64_t t = 0, t_cp = 0, since = 0, power = 1;
  int brent = 0; /* Brent's snapshot (labels pinned), on every STRIDE-th step */
  uint32_t fp_prev[2], fp[2], fp_snap = 0;
  while (t < max_steps) {
    int64_t stride = t / 8 < STRIDE_MIN ? STRIDE_MIN : t / 8 > STRIDE ? STRIDE : t / 8;
    int64_t tc = t + stride < max_steps ? t + stride : max_steps;
    if (s->stop && *s->stop)
      return JAM_ECANCELED;
    for (; t < tc - 1; t++)
      jam_rule_step(s->rule, r, NULL);
    quick_fp(s, r, both, fp_prev); /* C(tc-1) */
    jam_rule_step(s->rule, r, NULL);
    t++;
    quick_fp(s, r, 0, fp); /* C(tc) */
    if (fp[0] == fp_prev[0] || (both && fp[0] == fp_prev[1])) {
      int64_t tau = replay_steady(s, r, t_cp, t - t_cp);
      if (tau >= 0) {
        return finish(r, res, (jam_steady_result){JAM_STEADY_SETTLED, tau, 1, t});
      }
    }
    if (tc - t_cp < STRIDE) { /* Brent waits for the full stride */
      memcpy(s->xc, r->x, bytes);
      memcpy(s->vc, r->v, bytes);
      t_cp = t;
      continue;
    }
    if (!brent) { /* its first snapshot */
      brent = 1;
      since = -1;
    }
    since++;
    if (since > 0 && fp[0] == fp_snap) {
      keys_of(r, s->cur);
      if (rotated_by(s->snap, s->cur, s->N, 0)) {
        int64_t p = 0, onset = 0;
        int status = exact_period(s, r, since, &p);
        if (status == JAM_OK && !s->pinned)
          status = free_period(s, r, p, &p);
        if (status == JAM_OK && p == 1) { /* steady, under a rarer translation */
          status = replay_from_start(s, r, t, &onset);
          if (status != JAM_OK)
            return status;
          return finish(r, res, (jam_steady_result){JAM_STEADY_SETTLED, onset, 1, t});
        }
        if (status == JAM_OK)
          status = cycle_onset(s, r, p, t, &onset);
        if (status != JAM_OK)
          return status;
        return finish(r, res, (jam_steady_result){JAM_STEADY_CYCLE, onset, p, t});
      }
    }
    if (since == 0 || since == power) {
      if (since > 0)
        power *= 2;
      keys_of(r, s->snap);
      fp_snap = fp[0];
      since = 0;
    }
    memcpy(s->xc, r->x, bytes);
    memcpy(s->vc, r->v, bytes);
    t_cp = t;
  }
  return finish(r, res, (jam_steady_result){JAM_STEADY_CENSORED, -1, 0, max_steps});
}
