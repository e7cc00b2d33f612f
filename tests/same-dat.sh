#!/bin/sh
# same-dat.sh -- compare the .dat files of two figure directories, byte for byte but for the version line.
# SPDX-License-Identifier: MIT
# Usage: sh tests/same-dat.sh OLD_DIR NEW_DIR  (e.g. two `jamlab figure all
# --scale smoke --outdir DIR` runs, one per version). Exit 0 when every .dat
# of OLD_DIR is in NEW_DIR with the same bytes apart from the "# jamlab
# VERSION" line and the directory named in the command lines; 1 otherwise.
set -u
old=$1 new=$2
status=0 n=0
# strip FILE DIR: FILE without its version line, DIR/ (where the figure
# wrote it, named in its command line) replaced by DIR/
strip() { sed -e '1{/^# jamlab [^ ]*$/d;}' -e "s|$2/|DIR/|g" "$1"; }
for f in "$old"/*.dat "$old"/*.txt; do
  b=$(basename "$f")
  n=$((n + 1))
  if ! test -f "$new/$b"; then echo "missing: $b"; status=1; continue; fi
  strip "$new/$b" "$new" > "${TMPDIR:-/tmp}/same-dat.$$"
  if ! strip "$f" "$old" | cmp -s - "${TMPDIR:-/tmp}/same-dat.$$"; then
    echo "differs: $b"; status=1
  fi
done
rm -f "${TMPDIR:-/tmp}/same-dat.$$"
echo "$n .dat and .txt files compared: $(test $status -eq 0 && echo 'all the same' || echo 'some differ')"
exit $status
