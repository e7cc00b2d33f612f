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

#endif
