#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-progress.sh -- the progress line on a terminal (a pseudo-terminal from script(1)): it clears what it overwrites, ends with a newline, and a stop message gets a line of its own.
. "${srcdir:-.}/tests/cli-lib.sh"
cd "$tmp" || exit 99
command -v script > /dev/null || { echo "no script(1): skipped"; exit 77; }
script -qc true /dev/null > /dev/null 2>&1 || { echo "script(1) cannot make a terminal: skipped"; exit 77; }

# on_tty LOG CMD: run the shell command CMD on a pseudo-terminal, the
# terminal's output to LOG (the pause after it keeps the terminal open until
# script(1) has read everything); then screen LOG: the lines as the terminal
# shows them (each \r returns to the start, later text overwrites earlier text).
on_tty() { script -qfc "$2; sleep 0.3" /dev/null > "$1" 2>&1 < /dev/null; }
screen() {
  tr -d '\000' < "$1" | awk '{
    sub(/\r$/, "")
    n = split($0, seg, "\r"); s = ""
    for (i = 1; i <= n; i++) s = seg[i] substr(s, length(seg[i]) + 1)
    sub(/ +$/, "", s); print s }'
}
J=$JAMLAB
p='^jamlab [a-z]*: [0-9][0-9]*/[0-9][0-9]* [a-z]*, [0-9.e+-]*/s(, [0-9]+ s left|, time left unknown)?$'

# (a) a long grid: every line on the screen is one whole progress line (no
# rest of a longer earlier one), and the last of them ends with a newline
checks=$((checks + 1))
on_tty log "'$J' transient --length 400,800,1600 --density 0.02:0.9:0.02 --samples 100 -j 2 -o t.dat"
screen log > shown
grep -q 'jamlab transient: ' shown || fail "transient: no progress line on a terminal ($(cat -A log | head -c 300))"
grep 'jamlab transient: ' shown | grep -Evq "$p" && fail "transient: a garbled progress line: $(grep -Ev "$p" shown | head -n 2)"
[ "$(tail -c 1 log | od -An -c | tr -d ' ')" = '\n' ] || fail "transient: the output does not end with a newline"
[ -s t.dat ] || fail "transient on a terminal wrote no table"
# off a terminal: no progress at all
"$J" transient --length 400 --density 0.1 --samples 50 -o t2.dat 2> err
[ -s err ] && fail "transient off a terminal printed: $(cat err)"

# (b) stopped by SIGTERM: the message is a line of its own, after the progress line
checks=$((checks + 1))
on_tty log "'$J' transient --length 1600,6400 --density 0.02:0.9:0.02 --samples 2000 -j 2 -o big.dat & p=\$!; sleep 1; kill -TERM \$p; wait \$p; echo exit=\$?"
screen log > shown
grep -q '^jamlab transient: stopped by SIGTERM; no output written$' shown ||
  fail "the stop message is not on a line of its own: $(cat shown)"
grep -q '^exit=143$' shown || fail "SIGTERM: not exit 143 ($(cat shown))"
[ -e big.dat ] && fail "a stopped run left its output"
ls | grep -q tmp && fail "a stopped run left a temporary file: $(ls)"

# (c) the other long commands show their progress on a terminal
while IFS='|' read -r what pat args; do
  [ -n "$what" ] || continue
  checks=$((checks + 1))
  on_tty log "'$J' $args"
  screen log > shown
  grep -Eq "$pat" shown || fail "$what: no progress on a terminal: $(head -c 400 shown)"
done <<'EOF_CASES'
platoon|^jamlab platoon: [0-9]+/8 replicas|platoon --cars 190 --replicas 8 --transient 10000 --steps 1000000 -o p.dat
open --variants|^jamlab open: [0-9]+/[0-9]+ samples|open --variants --length 400 --steps 80000 --samples 4 -o v.dat
figure|^jamlab figure: run 1/[0-9]+, fig03: transient$|figure fig03 --scale smoke --outdir figs
bench|^jamlab bench: [0-9]+/[0-9]+ rows|bench --reps 1 --seconds 0.03 -o b.dat
EOF_CASES
finish
