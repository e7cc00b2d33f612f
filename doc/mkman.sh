#!/bin/sh
# SPDX-License-Identifier: MIT
# mkman.sh -- write the jamlab(1) man page from the program's own --help texts.
# Usage: sh mkman.sh JAMLAB PKGDATADIR > jamlab.1 (so the page and the program never disagree).
set -eu
j=$1
datadir=$2
ver=$("$j" --version | head -n 1 | sed 's/^jamlab //')
# roff-escape a help text: backslashes, leading dots and quotes, hyphens of options
esc() { sed -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\&'/" -e 's/-/\\-/g'; }
cat <<EOF2
.TH JAMLAB 1 "" "jamlab $ver" "User Commands"
.SH NAME
jamlab \- deterministic traffic-jam models (Nagel and Herrmann, 1993)
.SH SYNOPSIS
.B jamlab
.I COMMAND
[\fIOPTION\fR]...
.SH DESCRIPTION
jamlab reproduces and extends K. Nagel and H. J. Herrmann, "Deterministic
models for traffic jams" (1993): the integer road on a ring and on an open
road, and the continuous model behind a slow leader. Every table it writes is
a whitespace-separated .dat file whose header records the program, the full
command line, the seed and every parameter. The same command and seed print
the same bytes for any number of threads.
.PP
Exit status: 0 on success, 1 on a run-time failure (such as an output file
that cannot be written; no partial file is left), 2 on bad usage (with a
one-line reason), 130 or 143 when stopped by SIGINT or SIGTERM.
.SH COMMANDS
.nf
EOF2
"$j" --help | sed -n '/^Commands:/,/^$/p' | sed 1d | esc
echo ".fi"
for c in $("$j" --help | sed -n '/^Commands:/,/^$/p' | awk '/^  [a-z]/ { print $1 }'); do
  echo ".SH \"JAMLAB $(echo "$c" | tr a-z A-Z)\""
  echo ".nf"
  "$j" "$c" --help | esc
  echo ".fi"
done
cat <<EOF2
.SH FILES
The gnuplot scripts of the figures, and the generator of the gallery, are
installed in the package data directory,
.IR $datadir .
The program carries the same scripts: \fBjamlab figure\fR writes a
standalone script beside each figure's data and needs no installed file.
.SH EXAMPLES
Fig. 1: a space-time diagram from a random start, with the disturbance:
.PP
.nf
  jamlab spacetime \-\-length 70 \-\-density 0.27 \-\-disturb \-\-seed 1 \-\-text fig01.txt
.fi
.PP
Transient and damage times at rho_c = 1/6 on three ring sizes, on 2 threads:
.PP
.nf
  jamlab transient \-\-vmax 5 \-\-length 240,480,960 \-\-density 1/6 \-j 2 \-o fss.dat
.fi
.PP
The exponent of tau_t against L, with chi^2/dof and the scaled error:
.PP
.nf
  jamlab fit \-\-x L \-\-y tau_t \-\-yerr tau_t_err fss.dat
.fi
.PP
Every figure of the paper, its tables and scripts, and the report:
.PP
.nf
  jamlab figure all \-\-outdir data && jamlab report data \-o REPORT.md
.fi
.SH AUTHORS
Written by the jamlab developers (see the AUTHORS file; the commits record
who wrote what). The models are those of K. Nagel and H. J. Herrmann,
"Deterministic models for traffic jams" (1993).
.SH "REPORTING BUGS"
See the address at the end of \fBjamlab \-\-help\fR.
.SH COPYRIGHT
Copyright (C) 2026 the jamlab authors. License MIT:
<https://opensource.org/license/mit>. This is free software: you are free to
change and redistribute it. There is NO WARRANTY, to the extent permitted by
law.
.SH "SEE ALSO"
The README and the reproduction report (figures/REPORT.md, made by
\fBmake figures\fR with \fBjamlab report\fR in the build tree).
EOF2
