/* jam_lanes.c -- JAM_LANES equal rings in the SIMD lanes: stepping, and transient runs with a detector per lane. */
/* SPDX-License-Identifier: MIT */
#include <stdlib.h>
#include <string.h>

#include "jam_kernel.h"
#include "jam_lanes.h"
#include "jam_lanes_impl.h"
#include "jam_measure_impl.h"
#include "jam_transient.h"

#define W JAM_LANES

struct jam_lanes {
  const jam_rule *rule;
  int right; /* jam_rule_right (N >= 2): car N-1 sees car 0 at its new cell */
  int32_t L, N, vmax, cap;
  int32_t *x, *v; /* car i of lane l at [i*W + l]; row N is the kernels' scratch */
};

static inline int32_t min3(int32_t a, int32_t b, int32_t c) {
  int32_t m = a < b ? a : b;
  return m < c ? m : c;
}

/* Cars lo..hi-1 of every lane, each seeing the car ahead in the next row
   as it is now (not yet moved: ascending rows). The rule of
   jam_update_parallel, lane by lane; the lanes are the vector. */
static inline void step_rows(int32_t lo, int32_t hi, int32_t L, int32_t cap, int32_t *restrict x,
                             int32_t *restrict v) {
  for (int32_t i = lo; i < hi; i++) {
    int32_t *restrict xi = x + (size_t)i * W, *restrict vi = v + (size_t)i * W;
    const int32_t *restrict xn = xi + W;
    for (int l = 0; l < W; l++) {
      int32_t g = xn[l] - xi[l] - 1;
      g += (g >> 31) & L;
      int32_t w = min3(vi[l] + 1, g, cap);
      int32_t y = xi[l] + w;
      vi[l] = w;
      xi[l] = y >= L ? y - L : y;
    }
  }
}

/* One step of every lane in place (x, v with row N). Parallel: car N-1
   sees car 0's old cell (row N, copied first). Right circular: car 0 moves
   first and car N-1 sees its new cell. */
JAM_KERNEL
static void lanes_step(int32_t N, int32_t L, int32_t cap, int right, int32_t *restrict x,
                       int32_t *restrict v) {
  int32_t *restrict top = x + (size_t)N * W;
  if (right) {
    step_rows(0, 1, L, cap, x, v); /* N >= 2: car 0 sees car 1 unmoved */
    for (int l = 0; l < W; l++)
      top[l] = x[l];
    step_rows(1, N, L, cap, x, v);
    return;
  }
  for (int l = 0; l < W; l++)
    top[l] = x[l];
  step_rows(0, N, L, cap, x, v);
}

/* One step of every lane from x, v (rows 0..N-1; row N is written) into
   nx, nv, out of place, with the exact tests of jam_kernel_step_probe per
   lane: hit[l] has JAM_KERNEL_FIXED and JAM_KERNEL_SHIFT1 as there for
   lane l. N >= 2. */
JAM_KERNEL
static void lanes_probe(int32_t N, int32_t L, int32_t cap, int right, int32_t *restrict x,
                        int32_t *restrict v, int32_t *restrict nx, int32_t *restrict nv,
                        int32_t *restrict hit) {
  int32_t c[W], d0[W], gl[W], a0[W], a1[W], a2[W];
  const size_t last = (size_t)(N - 1) * W;
  for (int l = 0; l < W; l++) {
    x[(size_t)N * W + l] = x[l];
    v[(size_t)N * W + l] = v[l];
    int32_t g = x[l] - x[last + l] - 1; /* car N-1's gap, and its d */
    g += (g >> 31) & L;
    gl[l] = g;
    int32_t d = g - v[l];
    d0[l] = d + ((d >> 31) & L);
    c[l] = v[l];
    a0[l] = a1[l] = a2[l] = 0;
  }
  for (int32_t i = 0; i + 1 < N; i++) {
    const size_t o = (size_t)i * W;
    for (int l = 0; l < W; l++) {
      int32_t g = x[o + W + l] - x[o + l] - 1;
      g += (g >> 31) & L;
      int32_t vo = v[o + l], vn = v[o + W + l];
      int32_t w = min3(vo + 1, g, cap);
      int32_t y = x[o + l] + w;
      nv[o + l] = w;
      nx[o + l] = y >= L ? y - L : y;
      int32_t e = g - vn;
      e += (e >> 31) & L;
      a0[l] |= (vo ^ c[l]) | (w ^ c[l]);
      a1[l] |= w ^ vn;
      a2[l] |= e ^ d0[l];
    }
  }
  for (int l = 0; l < W; l++) { /* car N-1: d is d0 by definition */
    int32_t g = gl[l];
    if (right) {
      g = nx[l] - x[last + l] - 1;
      g += (g >> 31) & L;
    }
    int32_t vo = v[last + l], w = min3(vo + 1, g, cap), y = x[last + l] + w;
    nv[last + l] = w;
    nx[last + l] = y >= L ? y - L : y;
    a0[l] |= (vo ^ c[l]) | (w ^ c[l]);
    a1[l] |= w ^ c[l];
    hit[l] = (a0[l] == 0 ? JAM_KERNEL_FIXED : 0) | ((a1[l] | a2[l]) == 0 ? JAM_KERNEL_SHIFT1 : 0);
  }
}

int jam_lanes_supports(const jam_rule *rule) {
  return rule == &jam_rule_parallel || rule == &jam_rule_right;
}

jam_status jam_lanes_alloc(jam_lanes **out, const jam_rule *rule, int32_t L, int32_t N,
                           int32_t vmax) {
  *out = NULL;
  jam_ring *shape;
  int status = jam_ring_alloc(&shape, L, N, vmax); /* its checks of the shape, and vcap */
  if (status != JAM_OK)
    return status;
  const int32_t cap = jam_ring_vcap(shape);
  jam_ring_free(shape);
  if (!jam_lanes_supports(rule))
    return JAM_ERULE;
  jam_lanes *s = calloc(1, sizeof *s);
  const size_t bytes = (size_t)(N + 1) * W * sizeof(int32_t);
  if (!s || !(s->x = aligned_alloc(64, bytes)) || !(s->v = aligned_alloc(64, bytes))) {
    jam_lanes_free(s);
    return JAM_ENOMEM;
  }
  *s = (struct jam_lanes){rule, rule == &jam_rule_right && N >= 2, L, N, vmax, cap, s->x, s->v};
  for (int32_t i = 0; i <= N; i++)
    for (int l = 0; l < W; l++) {
      s->x[(size_t)i * W + l] = i < N ? i : 0;
      s->v[(size_t)i * W + l] = 0;
    }
  *out = s;
  return JAM_OK;
}

void jam_lanes_free(jam_lanes *s) {
  if (!s)
    return;
  free(s->x);
  free(s->v);
  free(s);
}

static int same_shape(const jam_lanes *s, int lane, const jam_ring *r) {
  return lane >= 0 && lane < W && r->L == s->L && r->N == s->N && r->vmax == s->vmax;
}

/* Lane l of x, v (rows 0..N-1) from or into the ring's arrays. */
static void lane_in(int32_t *x, int32_t *v, int l, int32_t N, const int32_t *rx,
                    const int32_t *rv) {
  for (int32_t i = 0; i < N; i++) {
    x[(size_t)i * W + l] = rx[i];
    v[(size_t)i * W + l] = rv[i];
  }
}

static void lane_out(const int32_t *x, const int32_t *v, int l, int32_t N, int32_t *rx,
                     int32_t *rv) {
  for (int32_t i = 0; i < N; i++) {
    rx[i] = x[(size_t)i * W + l];
    rv[i] = v[(size_t)i * W + l];
  }
}

jam_status jam_lanes_load(jam_lanes *s, int lane, const jam_ring *r) {
  if (!same_shape(s, lane, r))
    return JAM_EINVAL;
  lane_in(s->x, s->v, lane, s->N, r->x, r->v);
  return JAM_OK;
}

jam_status jam_lanes_store(const jam_lanes *s, int lane, jam_ring *r) {
  if (!same_shape(s, lane, r))
    return JAM_EINVAL;
  lane_out(s->x, s->v, lane, s->N, r->x, r->v);
  return JAM_OK;
}

void jam_lanes_step(jam_lanes *s, int64_t steps) {
  for (int64_t t = 0; t < steps; t++)
    lanes_step(s->N, s->L, s->cap, s->right, s->x, s->v);
}

/* ---- transient runs in the lanes (jam_lanes_measure) ---- */

/* jam_transient's schedule (lib/jam_transient.c): a check at the end of
   every stride, the stride growing from 8 steps as t/8 up to 64; Brent's
   cycle search at the end of every full stride of 64. The lanes run the
   same schedule, so every lane's tau, steps and final state are those of
   jam_transient_run; check_lanes compares every field of every result. */
#define STRIDE 64
static int64_t stride_at(int64_t t) {
  return t / 8 < 8 ? 8 : t / 8 > STRIDE ? STRIDE : t / 8;
}

/* The replay of one lane from its checkpoint C(t_cp) (in r) up to C(te):
   the first k in t_cp..te-1 with C(k+1) ~ C(k) (the hit bits of
   jam_kernel_step_probe in mask: fixed only for a pinned rule, as
   jam_transient's fused_hit), r left at C(k+1); b is scratch of r's shape. -1 if none. */
static int64_t lane_replay(jam_ring *r, jam_ring *b, int right, int mask, int64_t t_cp,
                           int64_t te) {
  for (int64_t k = t_cp; k < te; k++) {
    int h = jam_kernel_step_probe(r, right, b->x, b->v) & mask;
    int32_t *tx = r->x, *tv = r->v;
    r->x = b->x;
    r->v = b->v;
    b->x = tx;
    b->v = tv;
    if (h)
      return k;
  }
  return -1;
}

/* Brent's snapshot of every lane: the gap and speed of every car. */
JAM_KERNEL
static void lanes_keys(int32_t N, int32_t L, int32_t *restrict x, const int32_t *restrict v,
                       int32_t *restrict sg, int32_t *restrict sv) {
  for (int l = 0; l < W; l++)
    x[(size_t)N * W + l] = x[l];
  for (size_t k = 0; k < (size_t)N * W; k++) {
    int32_t g = x[k + W] - x[k] - 1;
    sg[k] = g + ((g >> 31) & L);
    sv[k] = v[k];
  }
}

/* Brent's comparison: eq[l] = 1 if lane l's gaps and speeds are the
   snapshot's, car for car (labels pinned: jam_transient's keys_match).
   Blocks of 32 cars, stopping once every lane in `live` differs. */
JAM_KERNEL
static void lanes_match(int32_t N, int32_t L, int32_t *restrict x, const int32_t *restrict v,
                        const int32_t *restrict sg, const int32_t *restrict sv,
                        const int *restrict live, int *restrict eq) {
  int32_t diff[W] = {0};
  for (int l = 0; l < W; l++)
    x[(size_t)N * W + l] = x[l];
  for (int32_t i0 = 0; i0 < N; i0 += 32) {
    const int32_t i1 = i0 + 32 < N ? i0 + 32 : N;
    for (int32_t i = i0; i < i1; i++) {
      const size_t o = (size_t)i * W;
      for (int l = 0; l < W; l++) {
        int32_t g = x[o + W + l] - x[o + l] - 1;
        g += (g >> 31) & L;
        diff[l] |= (g ^ sg[o + l]) | (v[o + l] ^ sv[o + l]);
      }
    }
    int all = 1;
    for (int l = 0; l < W; l++)
      all &= !live[l] || diff[l] != 0;
    if (all)
      break;
  }
  for (int l = 0; l < W; l++)
    eq[l] = diff[l] == 0;
}

/* What became of a lane. */
enum lane_state {
  LANE_RUNNING = 0,
  LANE_DONE = 1,   /* out[] final */
  LANE_SCALAR = 2, /* Brent saw a repeat: a cycle or a rarer translation, left to
                      jam_measure_sample */
  LANE_IDLE = 3    /* no sample */
};

jam_status jam_lanes_measure(const jam_measure_spec *spec, const int64_t *samples, int n,
                             jam_measure_result *out) {
  const int32_t N = spec->N, L = spec->L;
  const int right = spec->rule == &jam_rule_right;
  const int mask = JAM_KERNEL_FIXED | (jam_rule_is_pinned(spec->rule) ? 0 : JAM_KERNEL_SHIFT1);
  jam_ring *r = NULL, *b = NULL;
  jam_transient *det = NULL;
  int32_t *buf = NULL;
  jam_rng rng[W];
  int state[W], lst[W];
  const size_t rows = (size_t)(N + 1) * W;
  int status = jam_ring_alloc(&r, L, N, spec->vmax);
  if (status == JAM_OK)
    status = jam_ring_alloc(&b, L, N, spec->vmax);
  if (status == JAM_OK)
    status = jam_transient_alloc(&det, N, spec->rule);
  if (status == JAM_OK && !(buf = aligned_alloc(64, 8 * rows * sizeof(int32_t))))
    status = JAM_ENOMEM;
  if (status != JAM_OK)
    goto done;
  jam_transient_set_stop(det, spec->stop);
  const int32_t cap = jam_ring_vcap(r);
  /* three buffers (x, v each): the state, the checkpoint, the next state;
     then Brent's snapshot (gaps, speeds) */
  int32_t *bx[3], *bv[3], *sg = buf + 6 * rows, *sv = buf + 7 * rows;
  for (int k = 0; k < 3; k++) {
    bx[k] = buf + (size_t)(2 * k) * rows;
    bv[k] = buf + (size_t)(2 * k + 1) * rows;
  }
  for (int j = 0; j < n; j++)
    out[j] = jam_measure_placeholder;
  for (int l = 0; l < W; l++) { /* each sample's start from its own stream; idle lanes copy lane 0 */
    const int j = l < n ? l : 0;
    jam_rng_init(&rng[l], spec->seed, jam_measure_stream(L, N, samples[j]));
    jam_ring_random(r, &rng[l], spec->vinit);
    lane_in(bx[0], bv[0], l, N, r->x, r->v);
    state[l] = l < n ? LANE_RUNNING : LANE_IDLE;
    lst[l] = JAM_OK;
  }
  memcpy(bx[1], bx[0], rows * sizeof(int32_t)); /* the first checkpoint: C(0) */
  memcpy(bv[1], bv[0], rows * sizeof(int32_t));
  int cur = 0, ck = 1, running = n, brent = 0;
  int64_t t = 0, t_cp = 0, since = 0, power = 1;
  while (running > 0 && t < spec->max_steps) {
    if (spec->stop && *spec->stop) {
      status = JAM_ECANCELED;
      goto done;
    }
    const int64_t t_start = t,
                  tc = t + stride_at(t) < spec->max_steps ? t + stride_at(t) : spec->max_steps;
    for (; t < tc - 1; t++)
      lanes_step(N, L, cap, right, bx[cur], bv[cur]);
    const int f = 3 - cur - ck;
    int32_t hit[W];
    lanes_probe(N, L, cap, right, bx[cur], bv[cur], bx[f], bv[f], hit);
    t = tc;
    for (int l = 0; l < W; l++) {
      if (state[l] != LANE_RUNNING || !(hit[l] & mask))
        continue;
      /* C(tc) ~ C(tc-1): tau is the first k in t_cp..tc-1 with C(k+1) ~ C(k) */
      lane_out(bx[ck], bv[ck], l, N, r->x, r->v);
      const int64_t tau = lane_replay(r, b, right, mask, t_cp, tc);
      state[l] = LANE_DONE;
      running--;
      if (tau < 0) { /* the test is exact: the replay must find it */
        lst[l] = JAM_EINVARIANT;
        continue;
      }
      const jam_steady_result run = {JAM_STEADY_SETTLED, tau, 1, tc};
      lst[l] = jam_measure_sample_rest(spec, r, det, &rng[l], &run, &out[l]);
    }
    ck = cur; /* C(tc-1) is the next checkpoint */
    cur = f;
    t_cp = tc - 1;
    if (tc - t_start < STRIDE || running == 0)
      continue;
    /* Brent's cycle search, as jam_transient's brent_check (its bookkeeping
       is the same for every lane: they all started at t = 0) */
    if (!brent) {
      brent = 1;
      since = -1;
    }
    ++since;
    if (since > 0) {
      int live[W], eq[W];
      for (int l = 0; l < W; l++)
        live[l] = state[l] == LANE_RUNNING;
      lanes_match(N, L, bx[cur], bv[cur], sg, sv, live, eq);
      for (int l = 0; l < W; l++)
        if (live[l] && eq[l]) {
          state[l] = LANE_SCALAR;
          running--;
        }
    }
    if (since == 0 || since == power) {
      if (since > 0)
        power *= 2;
      lanes_keys(N, L, bx[cur], bv[cur], sg, sv);
      since = 0;
    }
  }
  for (int l = 0; l < n; l++) {
    if (state[l] == LANE_RUNNING) { /* censored at the cap, in C(max_steps) */
      lane_out(bx[cur], bv[cur], l, N, r->x, r->v);
      const jam_steady_result run = {JAM_STEADY_CENSORED, -1, 0, spec->max_steps};
      lst[l] = jam_measure_sample_rest(spec, r, det, &rng[l], &run, &out[l]);
    } else if (state[l] == LANE_SCALAR) {
      lst[l] = jam_measure_sample(spec, samples[l], &out[l]);
    }
  }
  for (int l = 0; l < n && status == JAM_OK; l++) /* the lowest-numbered failure */
    status = lst[l];
done:
  free(buf);
  jam_transient_free(det);
  jam_ring_free(r);
  jam_ring_free(b);
  return status;
}
