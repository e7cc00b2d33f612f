/* jam_steady.c -- translation fingerprints, Brent cycle detection, exact checks. */
#include <stdlib.h>
#include <string.h>

#include "jam_kernel.h"
#include "jam_status.h"
#include "jam_steady.h"

struct jam_steady {
  int32_t N;
  int pinned;
  uint64_t *cur, *prev, *snap; /* (gap, v) keys of C(t), C(t-1), snapshot */
  uint64_t fp_prev, fp_snap;   /* their fingerprints */
  int32_t *fail;               /* KMP failure table */
  int64_t since_snap, power, period;
  int32_t *x0, *v0;            /* C(0), for the onset replay */
  int32_t *xc, *vc;            /* checkpoint of jam_steady_run */
};

/* jam_steady_run compares configurations only every STRIDE steps (a pair
   C(t-1), C(t) and the Brent snapshot) and replays from its checkpoint to
   find the exact step: detection then costs about 2/STRIDE of a fingerprint
   per step instead of one. */
#define STRIDE 16

/* The splitmix64 finalizer mixes the fingerprint terms; inlined here so the
   fingerprint loops vectorize. */
static inline uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/* One key per car: its gap in the high word, its speed in the low word. */
JAM_KERNEL
static void keys_of(const jam_ring *r, uint64_t *restrict key) {
  const int32_t N = r->N, L = r->L;
  const int32_t *restrict x = r->x, *restrict v = r->v;
  for (int32_t i = 0; i + 1 < N; i++) {
    int32_t g = x[i + 1] - x[i] - 1;
    g += (g >> 31) & L;
    key[i] = (uint64_t)(uint32_t)g << 32 | (uint32_t)v[i];
  }
  int32_t g = x[0] - x[N - 1] - 1;
  g += (g >> 31) & L;
  key[N - 1] = (uint64_t)(uint32_t)g << 32 | (uint32_t)v[N - 1];
}

/* Fingerprint of a key sequence. Pinned: a sum over cars of a hash of
   (label, key). Free: a sum over cyclically adjacent key pairs, which is
   invariant under rotation. Equal configurations give equal fingerprints;
   the converse is checked exactly. */
JAM_KERNEL
static uint64_t fingerprint(const uint64_t *restrict key, int32_t N, int pinned) {
  uint64_t h = 0;
  if (pinned) {
    for (int32_t i = 0; i < N; i++)
      h += mix64(key[i] ^ ((uint64_t)i * 0x9e3779b97f4a7c15ULL));
  } else {
    for (int32_t i = 0; i + 1 < N; i++)
      h += mix64(key[i] * 0x9e3779b97f4a7c15ULL + key[i + 1]);
    h += mix64(key[N - 1] * 0x9e3779b97f4a7c15ULL + key[0]);
  }
  return h;
}

/* Is b a rotation of a? Knuth-Morris-Pratt search for a in b+b, O(N). */
static int is_rotation(const uint64_t *a, const uint64_t *b, int32_t N,
                       int32_t *fail) {
  fail[0] = 0;
  for (int32_t i = 1, k = 0; i < N; i++) {
    while (k > 0 && a[i] != a[k])
      k = fail[k - 1];
    if (a[i] == a[k])
      k++;
    fail[i] = k;
  }
  for (int32_t j = 0, k = 0; j < 2 * N - 1; j++) {
    uint64_t c = b[j < N ? j : j - N];
    while (k > 0 && c != a[k])
      k = fail[k - 1];
    if (c == a[k] && ++k == N)
      return 1;
  }
  return 0;
}

static int keys_equal(const uint64_t *a, const uint64_t *b, int32_t N,
                      int pinned, int32_t *fail) {
  if (pinned)
    return memcmp(a, b, (size_t)N * sizeof *a) == 0;
  return is_rotation(a, b, N, fail);
}

int jam_steady_alloc(jam_steady **out, int32_t N, int pinned) {
  *out = NULL;
  if (N < 1)
    return JAM_EINVAL;
  jam_steady *s = calloc(1, sizeof *s);
  if (!s)
    return JAM_ENOMEM;
  s->N = N;
  s->pinned = pinned != 0;
  s->cur = malloc((size_t)N * sizeof *s->cur);
  s->prev = malloc((size_t)N * sizeof *s->prev);
  s->snap = malloc((size_t)N * sizeof *s->snap);
  s->fail = malloc((size_t)N * sizeof *s->fail);
  s->x0 = malloc((size_t)N * sizeof *s->x0);
  s->v0 = malloc((size_t)N * sizeof *s->v0);
  s->xc = malloc((size_t)N * sizeof *s->xc);
  s->vc = malloc((size_t)N * sizeof *s->vc);
  if (!s->cur || !s->prev || !s->snap || !s->fail || !s->x0 || !s->v0 || !s->xc ||
      !s->vc) {
    jam_steady_free(s);
    return JAM_ENOMEM;
  }
  *out = s;
  return JAM_OK;
}

void jam_steady_free(jam_steady *s) {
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
  free(s);
}

void jam_steady_start(jam_steady *s, const jam_ring *r) {
  keys_of(r, s->prev);
  s->fp_prev = fingerprint(s->prev, s->N, s->pinned);
  memcpy(s->snap, s->prev, (size_t)s->N * sizeof *s->snap);
  s->fp_snap = s->fp_prev;
  s->since_snap = 0;
  s->power = 1;
  s->period = 0;
  memcpy(s->x0, r->x, (size_t)s->N * sizeof *s->x0);
  memcpy(s->v0, r->v, (size_t)s->N * sizeof *s->v0);
}

enum jam_steady_event jam_steady_observe(jam_steady *s, const jam_ring *r) {
  enum jam_steady_event ev = JAM_STEADY_NONE;
  keys_of(r, s->cur);
  uint64_t fp = fingerprint(s->cur, s->N, s->pinned);
  if (fp == s->fp_prev && keys_equal(s->prev, s->cur, s->N, s->pinned, s->fail)) {
    ev = JAM_STEADY_FIXED;
    s->period = 1;
  } else {
    s->since_snap++;
    if (fp == s->fp_snap &&
        keys_equal(s->snap, s->cur, s->N, s->pinned, s->fail)) {
      ev = JAM_STEADY_CYCLE;
      s->period = s->since_snap;
    } else if (s->since_snap == s->power) { /* Brent: move the snapshot */
      memcpy(s->snap, s->cur, (size_t)s->N * sizeof *s->snap);
      s->fp_snap = fp;
      s->power *= 2;
      s->since_snap = 0;
    }
  }
  uint64_t *t = s->prev;
  s->prev = s->cur;
  s->cur = t;
  s->fp_prev = fp;
  return ev;
}

int64_t jam_steady_period(const jam_steady *s) { return s->period; }

int jam_steady_equivalent(const jam_ring *a, const jam_ring *b, int pinned) {
  if (a->N != b->N || a->L != b->L)
    return 0;
  const int32_t N = a->N;
  uint64_t *ka = malloc((size_t)N * sizeof *ka);
  uint64_t *kb = malloc((size_t)N * sizeof *kb);
  int32_t *fail = malloc((size_t)N * sizeof *fail);
  int eq = -1;
  if (ka && kb && fail) {
    keys_of(a, ka);
    keys_of(b, kb);
    eq = keys_equal(ka, kb, N, pinned, fail);
  }
  free(ka);
  free(kb);
  free(fail);
  return eq;
}

int jam_steady_onset(jam_steady *s, const jam_ring *shape,
                     enum jam_update_scheme sch, int64_t p, int64_t *onset) {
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
    jam_update_step(b, sch);
  uint64_t *ka = s->cur, *kb = s->snap; /* scratch: the detector is done */
  int64_t t = 0;
  for (;;) {
    keys_of(a, ka);
    keys_of(b, kb);
    if (keys_equal(ka, kb, s->N, s->pinned, s->fail))
      break;
    jam_update_step(a, sch);
    jam_update_step(b, sch);
    t++;
  }
  *onset = t;
  jam_ring_free(a);
  jam_ring_free(b);
  return JAM_OK;
}

/* Keys and fingerprint of r into key / *fp. */
static void observe_keys(const jam_steady *s, const jam_ring *r, uint64_t *key,
                         uint64_t *fp) {
  keys_of(r, key);
  *fp = fingerprint(key, s->N, s->pinned);
}

/* The steady state lies between the checkpoint C(t_cp) and the check that
   found it: replay from the checkpoint step by step; r ends at C(tau+1). */
static int64_t replay_steady(jam_steady *s, jam_ring *r, enum jam_update_scheme sch,
                             int64_t t_cp) {
  const size_t bytes = (size_t)s->N * sizeof *r->x;
  memcpy(r->x, s->xc, bytes);
  memcpy(r->v, s->vc, bytes);
  uint64_t fp_prev, fp;
  observe_keys(s, r, s->prev, &fp_prev);
  for (int64_t k = 1;; k++) {
    jam_update_step(r, sch);
    observe_keys(s, r, s->cur, &fp);
    if (fp == fp_prev && keys_equal(s->prev, s->cur, s->N, s->pinned, s->fail))
      return t_cp + k - 1;
    uint64_t *t = s->prev;
    s->prev = s->cur;
    s->cur = t;
    fp_prev = fp;
  }
}

/* r is on a cycle whose period divides q * STRIDE and is a multiple of q
   (q = the period of the configurations seen every STRIDE steps): the least
   d = q*g, g a divisor of STRIDE, with C(t+d) ~ C(t). */
static int exact_period(jam_steady *s, const jam_ring *r, enum jam_update_scheme sch,
                        int64_t q, int64_t *period) {
  jam_ring *a;
  int status = jam_ring_alloc(&a, r->L, r->N, r->vmax);
  if (status != JAM_OK)
    return status;
  jam_ring_copy(a, r);
  uint64_t fp0, fp;
  observe_keys(s, r, s->snap, &fp0);
  int64_t done = 0;
  *period = q * STRIDE;
  for (int64_t g = 1; g < STRIDE; g *= 2) {
    for (; done < q * g; done++)
      jam_update_step(a, sch);
    observe_keys(s, a, s->cur, &fp);
    if (fp == fp0 && keys_equal(s->snap, s->cur, s->N, s->pinned, s->fail)) {
      *period = q * g;
      break;
    }
  }
  jam_ring_free(a);
  return JAM_OK;
}

int jam_steady_run(jam_ring *r, enum jam_update_scheme sch, int64_t max_steps,
                   jam_steady *s, jam_steady_result *res) {
  if (s->N != r->N)
    return JAM_EINVAL;
  const size_t bytes = (size_t)s->N * sizeof *r->x;
  jam_steady_start(s, r); /* C(0) and the first Brent snapshot */
  int64_t t = 0, t_cp = 0;
  memcpy(s->xc, r->x, bytes);
  memcpy(s->vc, r->v, bytes);
  while (t < max_steps) {
    int64_t tc = t + STRIDE < max_steps ? t + STRIDE : max_steps;
    for (; t < tc - 1; t++)
      jam_update_step(r, sch);
    uint64_t fp_prev, fp;
    observe_keys(s, r, s->prev, &fp_prev); /* C(tc-1) */
    jam_update_step(r, sch);
    t++;
    observe_keys(s, r, s->cur, &fp); /* C(tc) */
    if (fp == fp_prev && keys_equal(s->prev, s->cur, s->N, s->pinned, s->fail)) {
      int64_t tau = replay_steady(s, r, sch, t_cp);
      *res = (jam_steady_result){JAM_SETTLED, tau, 1, t};
      return JAM_OK;
    }
    s->since_snap++;
    if (fp == s->fp_snap && keys_equal(s->snap, s->cur, s->N, s->pinned, s->fail)) {
      int64_t p = 0, onset = 0;
      int status = exact_period(s, r, sch, s->since_snap, &p);
      if (status == JAM_OK)
        status = jam_steady_onset(s, r, sch, p, &onset);
      if (status != JAM_OK)
        return status;
      *res = (jam_steady_result){JAM_CYCLE, onset, p, t};
      return JAM_OK;
    }
    if (s->since_snap == s->power) { /* Brent, on every STRIDE-th configuration */
      memcpy(s->snap, s->cur, (size_t)s->N * sizeof *s->snap);
      s->fp_snap = fp;
      s->power *= 2;
      s->since_snap = 0;
    }
    memcpy(s->xc, r->x, bytes);
    memcpy(s->vc, r->v, bytes);
    t_cp = t;
  }
  *res = (jam_steady_result){JAM_CENSORED, -1, 0, max_steps};
  return JAM_OK;
}
