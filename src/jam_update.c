/* jam_update.c -- parallel, right circular and left circular updates (paper, sec. 2). */
#include <string.h>

#include "jam_kernel.h"
#include "jam_status.h"
#include "jam_update.h"

int jam_update_parse(const char *name, enum jam_update_scheme *out) {
  static const char *const names[] = {"parallel", "right", "left"};
  for (int s = 0; s < 3; s++)
    if (strcmp(name, names[s]) == 0) {
      *out = (enum jam_update_scheme)s;
      return JAM_OK;
    }
  return JAM_EINVAL;
}

const char *jam_update_name(enum jam_update_scheme s) {
  switch (s) {
  case JAM_UPDATE_PARALLEL: return "parallel";
  case JAM_UPDATE_RIGHT: return "right";
  case JAM_UPDATE_LEFT: return "left";
  }
  return "?";
}

int jam_update_pinned(enum jam_update_scheme s) {
  return s != JAM_UPDATE_PARALLEL;
}

static inline int32_t min3(int32_t a, int32_t b, int32_t c) {
  int32_t m = a < b ? a : b;
  return m < c ? m : c;
}

/* The rule v <- min(v+1, gap, vcap) for cars 0..n-1 of x, with the car
   ahead of car i at x[i+1] (not yet moved). Branch-free so it vectorizes. */
JAM_KERNEL
static void speeds_from_cells(int32_t n, int32_t L, int32_t cap,
                              const int32_t *restrict x, int32_t *restrict v) {
  for (int32_t i = 0; i < n; i++) {
    int32_t g = x[i + 1] - x[i] - 1;
    g += (g >> 31) & L; /* + L where the road wraps */
    v[i] = min3(v[i] + 1, g, cap);
  }
}

/* Propagation: every car moves v cells, wrapping at L (v <= L-1). */
JAM_KERNEL
static void move_all(int32_t n, int32_t L, int32_t *restrict x,
                     const int32_t *restrict v) {
  for (int32_t i = 0; i < n; i++) {
    int32_t y = x[i] + v[i];
    x[i] = y >= L ? y - L : y;
  }
}

/* Speed of car i from its gap to a car ahead at cell `ahead`. */
static inline int32_t speed_to(const jam_ring *r, int32_t i, int32_t ahead,
                               int32_t cap) {
  int32_t g = ahead - r->x[i] - 1;
  if (g < 0)
    g += r->L;
  return min3(r->v[i] + 1, g, cap);
}

static inline void move_one(jam_ring *r, int32_t i) {
  int32_t y = r->x[i] + r->v[i];
  r->x[i] = y >= r->L ? y - r->L : y;
}

/* The speed phase of the parallel and right circular schemes: the speeds
   with which the cars will move, before any car moves. Right circular
   differs only for car N-1, which sees car 0 already moved. */
static void speed_phase(jam_ring *r, enum jam_update_scheme s, int32_t cap) {
  const int32_t N = r->N;
  if (N == 1) { /* a single car sees itself L-1 cells ahead */
    r->v[0] = min3(r->v[0] + 1, r->L - 1, cap);
    return;
  }
  speeds_from_cells(N - 1, r->L, cap, r->x, r->v); /* cars 0..N-2 */
  int32_t ahead = r->x[0];
  if (s == JAM_UPDATE_RIGHT) {
    ahead += r->v[0];
    if (ahead >= r->L)
      ahead -= r->L;
  }
  r->v[N - 1] = speed_to(r, N - 1, ahead, cap);
}

/* Left circular: car 0 sees car 1 unmoved; then cars N-1, ..., 1 each see
   the car ahead at its new cell. */
static void left_sweep(jam_ring *r, int32_t cap) {
  const int32_t N = r->N;
  r->v[0] = speed_to(r, 0, N > 1 ? r->x[1] : r->x[0], cap);
  move_one(r, 0);
  for (int32_t i = N - 1; i >= 1; i--) {
    r->v[i] = speed_to(r, i, r->x[i + 1 < N ? i + 1 : 0], cap);
    move_one(r, i);
  }
}

void jam_update_step(jam_ring *r, enum jam_update_scheme s) {
  const int32_t cap = jam_ring_vcap(r);
  if (s == JAM_UPDATE_LEFT) {
    left_sweep(r, cap);
    return;
  }
  speed_phase(r, s, cap);
  move_all(r->N, r->L, r->x, r->v);
}

int jam_update_step_disturbed(jam_ring *r, enum jam_update_scheme s,
                              jam_rng *rng, int32_t *car) {
  const int32_t cap = jam_ring_vcap(r);
  int status;
  if (s == JAM_UPDATE_LEFT) {
    left_sweep(r, cap);
    return jam_ring_disturb(r, rng, 2, 2, car);
  }
  speed_phase(r, s, cap);
  status = jam_ring_disturb(r, rng, 1, 1, car);
  if (status == JAM_OK && s == JAM_UPDATE_RIGHT && *car == 0 && r->N > 1) {
    /* car N-1 chose its speed seeing car 0 at x0+v0; car 0 now stops one
       cell short, so car N-1 must too if it was right behind */
    int32_t ahead = r->x[0] + r->v[0];
    if (ahead >= r->L)
      ahead -= r->L;
    int32_t g = ahead - r->x[r->N - 1] - 1;
    if (g < 0)
      g += r->L;
    if (r->v[r->N - 1] > g)
      r->v[r->N - 1] = g;
  }
  move_all(r->N, r->L, r->x, r->v);
  return status;
}
