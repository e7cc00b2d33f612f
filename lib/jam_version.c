/* jam_version.c -- the library's version string. */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include "jam_version.h"

const char *jam_version_string(void) { return PACKAGE_VERSION; }
