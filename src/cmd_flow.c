/* cmd_flow.c -- `jamlab flow`: steady-state throughput against density (the throughput diagram). */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>

#include "jam_cli.h"
#include "jam_cmd.h"
#include "jam_gridcli.h"

#define CMD "flow"

static void usage(void) {
  printf("Usage: jamlab flow [OPTION]...\n"
         "Measure the steady-state throughput j = rho <v> (cars per cell and step,\n"
         "averaged over one period for cycles) against density, beside the paper's\n"
         "parallel-update law j = min(vmax rho, 1 - rho) (1 - rho for vmax = inf).\n"
         "Columns: L cars density samples flow flow_err speed speed_err flow_paper\n"
         "censored cycles; speed = flow / density.\n\n");
}

static void rows(jam_dat *d, const struct jam_gridcli_opts *o, const jam_measure_summary *sum,
                 int n) {
  jam_dat_columns(d, "L cars density samples flow flow_err speed speed_err flow_paper censored"
                     " cycles");
  for (int k = 0; k < n; k++) {
    const jam_measure_summary *s = &sum[k];
    double rho = (double)s->N / s->L;
    double free_flow = o->base.vmax == JAM_RING_VMAX_INF ? 1.0 : o->base.vmax * rho;
    double paper = free_flow < 1 - rho ? free_flow : 1 - rho;
    jam_dat_printf(d, "%d %d %.10g %lld", s->L, s->N, rho, (long long)s->samples);
    jam_gridcli_num(d, jam_stats_moments_mean(&s->flow));
    jam_gridcli_num(d, jam_stats_moments_sem(&s->flow));
    jam_gridcli_num(d, jam_stats_moments_mean(&s->flow) / rho);
    jam_gridcli_num(d, jam_stats_moments_sem(&s->flow) / rho);
    jam_gridcli_num(d, paper);
    jam_dat_printf(d, " %lld %lld\n", (long long)s->censored, (long long)s->cycles);
  }
}

static int exec_flow(int argc, char **argv) {
  return jam_gridcli_exec(CMD, argc, argv, "1000", "0.02:0.98:0.02", 20, usage, 0, rows);
}

const struct jam_cmd jam_cmd_flow = {
    "flow", "steady-state throughput against density (the throughput diagram)", exec_flow};
