/* jam_status.h -- status codes returned by every jamlab library function. */
#ifndef JAM_STATUS_H
#define JAM_STATUS_H

/* Library functions return one of these and never print or exit; the command
   layer turns them into messages and exit statuses. */
enum jam_status {
  JAM_OK = 0,        /* success */
  JAM_ENOMEM = 1,    /* an allocation failed */
  JAM_EINVAL = 2,    /* an argument is out of its documented range */
  JAM_EIO = 3,       /* reading or writing a file failed (errno is kept) */
  JAM_ENONE = 4,     /* nothing to act on (e.g. no car fast enough to disturb) */
  JAM_EINVARIANT = 5, /* a model invariant is broken (a bug, never user input) */
  JAM_ECANCELED = 6   /* stopped on request (a signal) before the end */
};

/* jam_status_string: a short English description of status code s, never NULL;
   the string is static and owned by the library. */
const char *jam_status_string(int s);

#endif
