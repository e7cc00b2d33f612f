#!/bin/sh
# SPDX-License-Identifier: MIT
# gallery.sh -- write the gallery index.html: every figure with its caption, the paper's figure, its scale and the commands behind it.
# Usage: sh gallery.sh JAMLAB DATADIR FIGDIR > FIGDIR/index.html, after the figures are drawn
# (DATADIR and FIGDIR side by side, as make figures leaves them).
set -eu
jamlab=$1 d=$2 f=$3
esc() { sed 's/&/\&amp;/g; s/</\&lt;/g; s/>/\&gt;/g; s/"/\&quot;/g'; }
version=$("$jamlab" --version | head -n 1 | esc)
cat <<HEAD
<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>jamlab figures</title>
<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}
figure{margin:2em 0;border-top:1px solid #ccc;padding-top:1em}img{max-width:100%}
code,pre{font-size:85%;background:#f4f4f4;padding:0 .2em}pre{white-space:pre-wrap}</style></head><body>
<h1>jamlab figures</h1>
<p>Made by <code>make figures</code> ($version) from the program's figure table; every figure
can be made alone with <code>jamlab figure NAME</code>. The numbers behind them, claim by claim:
<a href="REPORT.html">the reproduction report</a> (also as Markdown, <a href="REPORT.md">REPORT.md</a>). The data and the gnuplot scripts are in
<code>../data/</code>.</p>
<p id="status">(image check runs when the page has loaded)</p>
HEAD
tab=$(printf '\t')
"$jamlab" figure --list | while IFS=$tab read -r name paper caption; do
  [ -f "$f/$name.png" ] || continue
  gp=$d/$name.gp
  scale=$(sed -n 's/^# scale: //p' "$gp" | head -n 1 | esc)
  runs=$(sed -n '/^# the runs that wrote its data:$/,/^# Run it/s/^#   //p' "$gp" | esc)
  printf '<figure id="%s"><img src="%s.png" alt="%s"><figcaption><b>%s.</b> %s (%s scale)<br>\n' \
    "$name" "$name" "$(printf %s "$paper" | esc)" "$(printf %s "$paper" | esc)" \
    "$(printf %s "$caption" | esc)" "$scale"
  printf 'Made by <code>jamlab figure %s --scale %s</code>, which runs:<pre>%s</pre>' \
    "$name" "$scale" "$runs"
  printf '<a href="%s.pdf">PDF</a> · <a href="../data/%s.gp">gnuplot script</a></figcaption></figure>\n' \
    "$name" "$name"
done
cat <<'TAIL'
<script>
window.addEventListener("load", function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; i++)
    if (imgs[i].complete && imgs[i].naturalWidth > 0) ok++;
  document.getElementById("status").textContent = ok + " of " + imgs.length + " images loaded.";
  document.body.setAttribute("data-images", ok + "/" + imgs.length);
});
</script>
</body></html>
TAIL
