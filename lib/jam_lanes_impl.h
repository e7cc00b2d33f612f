/* jam_lanes_impl.h -- transient runs of JAM_LANES samples in the lanes (internal). */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_LANES_IMPL_H
#define JAM_LANES_IMPL_H

#include "jam_lanes.h"
#include "jam_measure.h"

/* jam_lanes_measure: what jam_measure_samples gives, for a spec that
   jam_measure_check accepts, a rule jam_lanes supports, N >= 2 and n >= 1:
   groups of JAM_LANES samples (the last one shorter; a short one runs one
   by one) whose transient and damage runs go side by side in the lanes,
   each lane with its own exact test at the checks of jam_transient_run's
   schedule, the few runs still going at the end of a group one by one
   from where the lanes left them (the same schedule), the rest of each
   sample (flow, disturbance) one by one. Once a group has left more than
   a third of its lane-steps idle (runs of very different lengths), the
   rest of the call runs one by one. A sample whose configuration
   Brent's search sees repeat (a cycle, or a steady state of a rarer
   translation) is run again alone by jam_measure_sample. */
__attribute__((visibility("hidden"))) jam_status
jam_lanes_measure(const jam_measure_spec *spec, const int64_t *samples, int64_t n,
                  jam_measure_result *out);

#endif
