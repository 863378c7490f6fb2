/* report_pdf.h - the text pages of a PDF report: a heading and lines of
 * fixed-width text (the commands' tables as the terminal shows them) laid
 * out on A4 or Letter pages, written as a small PDF of its own with the
 * standard fonts (Courier, Helvetica), which every PDF reader has and
 * pdftotext reads back character for character.  The chart pages are
 * gnuplot's (pdfcairo); a tool joins the two (cmd_report.c). */
#ifndef KS_REPORT_PDF_H
#define KS_REPORT_PDF_H

#include <stdio.h>

enum report_paper { PAPER_A4, PAPER_LETTER, PAPER_N };
extern const char *const ks_paper_names[PAPER_N];
/* a page's size in points (1/72 in) */
void report_paper_size(enum report_paper p, double *w, double *h);

/* The characters a line of text may hold on the paper (longer lines are
 * broken, the rest indented). */
int report_pdf_columns(enum report_paper p);

/* Write to f the pages of one section: its heading (bold) on the first,
 * then text, lines split at '\n', as many pages as they need; footer
 * names each page (footer: "kinestat report: VEHICLE").  Returns the
 * pages written, or -1 when writing f failed (errno set). */
int report_pdf_text(FILE *f, enum report_paper p, const char *heading, const char *text, const char *footer);

#endif
