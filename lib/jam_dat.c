/* jam_dat.c -- .dat writer: temporary file, checked writes, rename into place. */
/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "jam_dat.h"
#include "jam_status.h"

struct jam_dat {
  FILE *f;
  char *path; /* destination */
  char *tmp;  /* temporary file in the same directory, NULL when direct */
  int err;    /* first errno seen while writing, 0 if none */
  int borrowed; /* f belongs to the caller: flush, do not close */
};

/* The process umask (mkstemp creates 0600 files; outputs get the usual
   0666 & ~umask). Reading the umask means setting it back at once. */
static mode_t umask_value(void) {
  mode_t m = umask(022);
  umask(m);
  return m;
}

jam_status jam_dat_open(jam_dat **out, const char *path) {
  *out = NULL;
  jam_dat *d = calloc(1, sizeof *d);
  if (!d)
    return JAM_ENOMEM;
  d->path = strdup(path);
  if (!d->path) {
    free(d);
    return JAM_ENOMEM;
  }
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
    d->f = fopen(path, "w"); /* a device or FIFO: no rename possible */
  } else {
    size_t n = strlen(path);
    d->tmp = malloc(n + sizeof ".tmpXXXXXX");
    if (!d->tmp) {
      free(d->path);
      free(d);
      return JAM_ENOMEM;
    }
    memcpy(d->tmp, path, n);
    memcpy(d->tmp + n, ".tmpXXXXXX", sizeof ".tmpXXXXXX");
    int fd = mkstemp(d->tmp);
    if (fd >= 0) {
      (void)fchmod(fd, 0666 & ~umask_value());
      d->f = fdopen(fd, "w");
      if (!d->f) {
        int e = errno;
        close(fd);
        unlink(d->tmp);
        errno = e;
      }
    }
  }
  if (!d->f) {
    int e = errno;
    free(d->tmp);
    free(d->path);
    free(d);
    errno = e;
    return JAM_EIO;
  }
  *out = d;
  return JAM_OK;
}

jam_status jam_dat_use_stream(jam_dat **out, FILE *f) {
  *out = NULL;
  jam_dat *d = calloc(1, sizeof *d);
  if (!d)
    return JAM_ENOMEM;
  d->f = f;
  d->borrowed = 1;
  *out = d;
  return JAM_OK;
}

FILE *jam_dat_stream(jam_dat *d) { return d->f; }

static void note_error(jam_dat *d) {
  if (!d->err)
    d->err = errno ? errno : EIO;
}

void jam_dat_printf(jam_dat *d, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  if (vfprintf(d->f, fmt, ap) < 0)
    note_error(d);
  va_end(ap);
}

void jam_dat_provenance(jam_dat *d, const char *package_version,
                        const char *cmdline, uint64_t seed) {
  jam_dat_printf(d, "# %s\n# command: %s\n# seed: %llu\n", package_version,
                 cmdline, (unsigned long long)seed);
}

void jam_dat_provenance_unseeded(jam_dat *d, const char *package_version, const char *cmdline) {
  jam_dat_printf(d, "# %s\n# command: %s\n", package_version, cmdline);
}

void jam_dat_param(jam_dat *d, const char *name, const char *fmt, ...) {
  va_list ap;
  jam_dat_printf(d, "# param %s = ", name);
  va_start(ap, fmt);
  if (vfprintf(d->f, fmt, ap) < 0)
    note_error(d);
  va_end(ap);
  jam_dat_printf(d, "\n");
}

char *jam_dat_num(char *buf, double x) {
  if (!buf) /* (also tells the compiler, which warns under the sanitizers otherwise) */
    return NULL;
  if (isnan(x))
    return strcpy(buf, "nan");
  if (isinf(x))
    return strcpy(buf, x > 0 ? "inf" : "-inf");
  for (int prec = 1; prec <= 17; prec++) {
    snprintf(buf, JAM_DAT_NUM_SIZE, "%.*g", prec, x);
    if (strtod(buf, NULL) == x)
      break;
  }
  if (strchr(buf, 'e') && x == floor(x) && fabs(x) < 1e15) { /* 76000, not 7.6e+04 */
    char whole[JAM_DAT_NUM_SIZE];
    if (snprintf(whole, sizeof whole, "%.0f", x) <= (int)strlen(buf))
      strcpy(buf, whole);
  }
  return buf;
}

void jam_dat_param_num(jam_dat *d, const char *name, double x) {
  char buf[JAM_DAT_NUM_SIZE];
  jam_dat_printf(d, "# param %s = %s\n", name, jam_dat_num(buf, x));
}

void jam_dat_columns(jam_dat *d, const char *names) {
  jam_dat_printf(d, "# columns: %s\n", names);
}

jam_status jam_dat_finish(jam_dat *d) {
  if (!d->f)
    return d->err ? JAM_EIO : JAM_OK;
  if (fflush(d->f) != 0 || ferror(d->f))
    note_error(d);
  if (!d->borrowed && fclose(d->f) != 0)
    note_error(d);
  d->f = NULL;
  errno = d->err;
  return d->err ? JAM_EIO : JAM_OK;
}

jam_status jam_dat_close(jam_dat *d) {
  jam_dat_finish(d);
  if (!d->err && d->tmp && rename(d->tmp, d->path) != 0)
    note_error(d);
  if (d->err && d->tmp)
    unlink(d->tmp);
  int e = d->err;
  free(d->tmp);
  free(d->path);
  free(d);
  errno = e;
  return e ? JAM_EIO : JAM_OK;
}

void jam_dat_discard(jam_dat *d) {
  if (!d)
    return;
  if (!d->borrowed && d->f)
    fclose(d->f);
  if (d->tmp)
    unlink(d->tmp);
  free(d->tmp);
  free(d->path);
  free(d);
}
