/* jam_version.h -- the version of the library a program runs with. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_VERSION_H
#define JAM_VERSION_H

#ifdef __cplusplus
extern "C" {
#endif

/* jam_version_string: the package version of the libjamlab that is loaded
   ("0.1.0"), a static string owned by the library. Compare it with
   `pkg-config --modversion jamlab` of the headers a program was built with. */
const char *jam_version_string(void);

#ifdef __cplusplus
}
#endif

#endif
