/* jam_lanes_impl.h -- transient runs of JAM_LANES samples in the lanes (internal). */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_LANES_IMPL_H
#define JAM_LANES_IMPL_H

#include "jam_lanes.h"
#include "jam_measure.h"

/* jam_lanes_measure: what jam_measure_samples gives, for a spec that
   jam_measure_check accepts, a rule jam_lanes supports, N >= 2 and
   1 <= n <= JAM_LANES: the samples' transient runs side by side in the
   lanes, each lane with its own exact test at the checks of
   jam_transient_run's schedule, the rest of each sample (flow, damage run)
   one by one. A lane whose configuration Brent's search sees repeat (a
   cycle, or a steady state of a rarer translation) is run again alone by
   jam_measure_sample. */
__attribute__((visibility("hidden"))) jam_status
jam_lanes_measure(const jam_measure_spec *spec, const int64_t *samples, int n,
                  jam_measure_result *out);

#endif
