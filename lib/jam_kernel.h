/* jam_kernel.h -- JAM_KERNEL marks hot loops for AVX-512/AVX2/baseline clones. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_KERNEL_H
#define JAM_KERNEL_H

#include <config.h>

/* With gcc's function multiversioning the default build carries an
   x86-64-v4 (AVX-512), an x86-64-v3 (AVX2) and a baseline copy of each hot
   kernel, picked at load time: fast on this CPU, and it still runs anywhere. */
#if defined(JAM_HAVE_TARGET_CLONES) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__)
#define JAM_KERNEL \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define JAM_KERNEL
#endif

#include <stdint.h>

#include "jam_ring.h"

/* Library-internal kernels (this header is not installed). */

/* jam_kernel_step_probe: one step C(t) -> C(t+1) of jam_update_parallel
   (right = 0) or jam_update_right (right = 1) of r (N >= 2), in place, the
   same result bit for bit, with the exact tests of jam_transient's checks
   in the same pass. Returns JAM_KERNEL_FIXED when every speed of C(t) and
   of C(t+1) is one value (C(t+1) is C(t) rotated by 0 cars) and
   JAM_KERNEL_SHIFT1 when v_i(t+1) = v_{i+1}(t) and gap_i(t) - v_{i+1}(t)
   (mod L) is the same for all i (rotated by 1 car; jam_transient.c derives
   both), or'ed. r must hold the ring's invariants (cells in ring order,
   speeds >= 0): the tests rely on them. */
#define JAM_KERNEL_FIXED 1
#define JAM_KERNEL_SHIFT1 2
__attribute__((visibility("hidden"))) int jam_kernel_step_probe(jam_ring *r, int right);

/* jam_kernel_step_to: the same step, untested, from r (N >= 2, unchanged:
   the transient detector's checkpoint) into nx[0..N-1], nv[0..N-1]
   (arrays apart from r's). */
__attribute__((visibility("hidden"))) void jam_kernel_step_to(const jam_ring *r, int right,
                                                            int32_t *restrict nx,
                                                            int32_t *restrict nv);

#endif
