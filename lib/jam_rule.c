/* jam_rule.c -- the built-in rules (the paper's three schemes), rule lookup and the damage step. */
/* SPDX-License-Identifier: MIT */
#include <string.h>

#include "jam_rule.h"
#include "jam_status.h"
#include "jam_update.h"

const jam_rule jam_rule_parallel = {
    .name = "parallel",
    .description = "parallel update: all speeds from one configuration, then all cars move",
    .flags = 0,
    .step = jam_update_parallel,
    .speeds = jam_update_parallel_speeds,
    .damage = JAM_RULE_DAMAGE_BEFORE_MOVE,
    .damage_dv = 1,
    .damage_vmin = 1,
};

const jam_rule jam_rule_right = {
    .name = "right",
    .description = "right circular update: cars 0, 1, ..., N-1, each moving after its update",
    .flags = JAM_RULE_PINNED,
    .step = jam_update_right,
    .speeds = NULL,
    .damage = JAM_RULE_DAMAGE_BEFORE_MOVE,
    .damage_dv = 1,
    .damage_vmin = 1,
    .step_disturbed = jam_update_right_disturbed,
};

const jam_rule jam_rule_left = {
    .name = "left",
    .description = "left circular update: cars 0, N-1, ..., 1, each seeing the moved car ahead",
    .flags = JAM_RULE_PINNED,
    .step = jam_update_left,
    .speeds = NULL,
    .damage = JAM_RULE_DAMAGE_AFTER_MOVE,
    .damage_dv = 2,
    .damage_vmin = 2,
};

const jam_rule *const jam_rule_builtin[] = {&jam_rule_parallel, &jam_rule_right, &jam_rule_left,
                                            NULL};

const jam_rule *jam_rule_find(const char *name) {
  for (int k = 0; jam_rule_builtin[k]; k++)
    if (strcmp(name, jam_rule_builtin[k]->name) == 0)
      return jam_rule_builtin[k];
  return NULL;
}

jam_status jam_rule_check(const jam_rule *rule) {
  if (!rule || !rule->name || !rule->name[0] || !rule->step)
    return JAM_EINVAL;
  switch (rule->damage) {
  case JAM_RULE_DAMAGE_NONE: return JAM_OK;
  case JAM_RULE_DAMAGE_BEFORE_MOVE:
    if (!rule->speeds && !rule->step_disturbed)
      return JAM_EINVAL;
    /* fall through */
  case JAM_RULE_DAMAGE_AFTER_MOVE:
    return rule->damage_dv >= 1 && rule->damage_dv <= rule->damage_vmin ? JAM_OK : JAM_EINVAL;
  }
  return JAM_EINVAL;
}

int jam_rule_is_deterministic(const jam_rule *rule) {
  return !(rule->flags & JAM_RULE_STOCHASTIC);
}

int jam_rule_is_pinned(const jam_rule *rule) {
  return (rule->flags & JAM_RULE_PINNED) != 0;
}

jam_status jam_rule_step_disturbed(const jam_rule *rule, jam_ring *r, jam_rng *rng, int32_t *car) {
  if (rule->step_disturbed)
    return rule->step_disturbed(r, rng, car);
  switch (rule->damage) {
  case JAM_RULE_DAMAGE_BEFORE_MOVE:
    if (!rule->speeds)
      return JAM_ERULE;
    rule->speeds(r, rng);
    {
      int status = jam_ring_disturb(r, rng, rule->damage_dv, rule->damage_vmin, car);
      jam_update_move(r);
      return status;
    }
  case JAM_RULE_DAMAGE_AFTER_MOVE:
    rule->step(r, rng);
    return jam_ring_disturb(r, rng, rule->damage_dv, rule->damage_vmin, car);
  case JAM_RULE_DAMAGE_NONE: break;
  }
  return JAM_ERULE;
}
