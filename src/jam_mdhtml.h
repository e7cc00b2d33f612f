/* jam_mdhtml.h -- the report's Markdown as a standalone HTML page. */
/* SPDX-License-Identifier: MIT */
#ifndef JAM_MDHTML_H
#define JAM_MDHTML_H

#include <stdio.h>

/* jam_mdhtml_write: write md (the Markdown jam_report_write makes: '#' and
   '##' headings, paragraphs, '- ' lists, '|' tables with a '|---|' line,
   ``` code blocks, `code`, *em* and **strong**) to out as one HTML page
   titled title, every character of the text escaped. Other Markdown is
   written as text. Returns 0, or -1 when a write failed. */
int jam_mdhtml_write(FILE *out, const char *md, const char *title);

#endif
