/* jam_mdhtml.c -- a writer of the report's own Markdown subset as HTML (no dependency). */
/* SPDX-License-Identifier: MIT */
#include <config.h>

#include <string.h>

#include "jam_mdhtml.h"

/* n characters of s, HTML-escaped. */
static void esc(FILE *out, const char *s, size_t n) {
  for (size_t i = 0; i < n; i++) {
    char c = s[i];
    if (c == '<')
      fputs("&lt;", out);
    else if (c == '>')
      fputs("&gt;", out);
    else if (c == '&')
      fputs("&amp;", out);
    else if (c == '"')
      fputs("&quot;", out);
    else
      fputc(c, out);
  }
}

/* Inline text: `code`, **strong**, *em* (an unmatched mark is text). */
static void inline_text(FILE *out, const char *s, size_t n) {
  size_t i = 0;
  while (i < n) {
    const char *rest = s + i;
    size_t left = n - i;
    if (*rest == '`') {
      const char *e = memchr(rest + 1, '`', left - 1);
      if (e) {
        fputs("<code>", out);
        esc(out, rest + 1, (size_t)(e - rest - 1));
        fputs("</code>", out);
        i += (size_t)(e - rest) + 1;
        continue;
      }
    } else if (left > 2 && rest[0] == '*' && rest[1] == '*') {
      const char *e = NULL;
      for (size_t k = 2; k + 1 < left && !e; k++)
        if (rest[k] == '*' && rest[k + 1] == '*')
          e = rest + k;
      if (e) {
        fputs("<strong>", out);
        inline_text(out, rest + 2, (size_t)(e - rest - 2));
        fputs("</strong>", out);
        i += (size_t)(e - rest) + 2;
        continue;
      }
    } else if (*rest == '*' && left > 2 && rest[1] != ' ') {
      const char *e = memchr(rest + 1, '*', left - 1);
      if (e && e[-1] != ' ') {
        fputs("<em>", out);
        inline_text(out, rest + 1, (size_t)(e - rest - 1));
        fputs("</em>", out);
        i += (size_t)(e - rest) + 1;
        continue;
      }
    }
    esc(out, rest, 1);
    i++;
  }
}

/* One table row "| a | b |": its cells as th or td. */
static void table_row(FILE *out, const char *s, size_t n, const char *tag) {
  fputs("<tr>", out);
  const char *p = s + 1, *end = s + n;
  while (p < end) {
    const char *bar = memchr(p, '|', (size_t)(end - p));
    if (!bar)
      break;
    const char *a = p, *b = bar;
    while (a < b && *a == ' ')
      a++;
    while (b > a && b[-1] == ' ')
      b--;
    fprintf(out, "<%s>", tag);
    inline_text(out, a, (size_t)(b - a));
    fprintf(out, "</%s>", tag);
    p = bar + 1;
  }
  fputs("</tr>\n", out);
}

int jam_mdhtml_write(FILE *out, const char *md, const char *title) {
  fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>", out);
  esc(out, title, strlen(title));
  fputs("</title>\n<style>\n"
        "body { font-family: sans-serif; max-width: 80em; margin: 2em auto; padding: 0 1em; "
        "line-height: 1.4; }\n"
        "table { border-collapse: collapse; margin: 1em 0; }\n"
        "th, td { border: 1px solid #bbb; padding: 0.3em 0.5em; vertical-align: top; "
        "text-align: left; }\n"
        "th { background: #eee; }\n"
        "pre { background: #f6f6f6; padding: 0.5em; overflow-x: auto; }\n"
        "code { font-size: 0.95em; }\n"
        "</style>\n</head>\n<body>\n",
        out);
  enum { NONE, PARA, LIST, TABLE, CODE } in = NONE;
  int rows = 0;
  for (const char *p = md; *p;) {
    size_t n = strcspn(p, "\n");
    const char *next = p + n + (p[n] == '\n');
    int blank = strspn(p, " \t") >= n;
    if (in == CODE) {
      if (n >= 3 && strncmp(p, "```", 3) == 0) {
        fputs("</pre>\n", out);
        in = NONE;
      } else {
        esc(out, p, n);
        fputc('\n', out);
      }
      p = next;
      continue;
    }
    int is_table = n > 0 && p[0] == '|', is_item = n > 1 && p[0] == '-' && p[1] == ' ';
    int is_head = n > 1 && p[0] == '#';
    int is_code = n >= 3 && strncmp(p, "```", 3) == 0;
    /* end the block that this line does not continue */
    if (in == PARA && (blank || is_table || is_item || is_head || is_code))
      fputs("</p>\n", out), in = NONE;
    if (in == LIST && !is_item)
      fputs("</ul>\n", out), in = NONE;
    if (in == TABLE && !is_table)
      fputs("</table>\n", out), in = NONE;
    if (blank) {
    } else if (is_code) {
      fputs("<pre>", out);
      in = CODE;
    } else if (is_head) {
      int level = (int)strspn(p, "#");
      const char *t = p + level;
      t += strspn(t, " ");
      fprintf(out, "<h%d>", level > 6 ? 6 : level);
      inline_text(out, t, (size_t)(p + n - t));
      fprintf(out, "</h%d>\n", level > 6 ? 6 : level);
    } else if (is_table) {
      if (in != TABLE) {
        fputs("<table>\n", out);
        in = TABLE;
        rows = 0;
      }
      if (strspn(p, "|-: ") >= n) { /* the separator line */
        p = next;
        continue;
      }
      table_row(out, p, n, rows++ == 0 ? "th" : "td");
    } else if (is_item) {
      if (in != LIST) {
        fputs("<ul>\n", out);
        in = LIST;
      }
      fputs("<li>", out);
      inline_text(out, p + 2, n - 2);
      fputs("</li>\n", out);
    } else {
      if (in != PARA) {
        fputs("<p>", out);
        in = PARA;
      } else {
        fputc('\n', out);
      }
      inline_text(out, p, n);
    }
    p = next;
  }
  fputs(in == PARA ? "</p>\n" : in == LIST ? "</ul>\n" : in == TABLE ? "</table>\n"
        : in == CODE ? "</pre>\n" : "", out);
  fputs("</body>\n</html>\n", out);
  return ferror(out) ? -1 : 0;
}
