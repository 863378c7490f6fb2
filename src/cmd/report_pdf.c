/* report_pdf.c - the text pages of a PDF report (report_pdf.h).
 *
 * A PDF 1.4 file of its own: a catalog, a page tree, three of the
 * standard Type 1 fonts (no font is embedded: every reader has them) and
 * per page a content stream that places each line with Td and Tj.  The
 * text is ASCII (the tables are), so WinAnsiEncoding shows it as it is and
 * pdftotext reads back the very characters written. */
#include "report_pdf.h"
#include "sbuf.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

const char *const ks_paper_names[PAPER_N] = { "a4", "letter" };

#define MARGIN 48.0      /* pt, every side */
#define BODY_PT 9.0      /* Courier: each character 0.6 em wide */
#define LEAD_PT 10.8
#define HEAD_PT 13.0
#define FOOT_PT 7.0
#define MAXPAGES 4096

void report_paper_size(enum report_paper p, double *w, double *h)
{
	if (p == PAPER_LETTER) {
		*w = 612; /* 8.5 x 11 in */
		*h = 792;
	} else {
		*w = 595.28; /* 210 x 297 mm */
		*h = 841.89;
	}
}

int report_pdf_columns(enum report_paper p)
{
	double w, h;
	report_paper_size(p, &w, &h);
	return (int)((w - 2 * MARGIN) / (0.6 * BODY_PT));
}

/* s as a PDF string: ( ) and \ escaped, anything not printable ASCII a '?' */
static void pdf_string(struct sbuf *b, const char *s, size_t n)
{
	sb_putc(b, '(');
	for (size_t i = 0; i < n; i++) {
		unsigned char c = (unsigned char)s[i];
		if (c == '(' || c == ')' || c == '\\')
			sb_putc(b, '\\');
		sb_putc(b, c >= 32 && c < 127 ? (char)c : '?');
	}
	sb_putc(b, ')');
}

static void text_at(struct sbuf *b, const char *font, double pt, double x, double y, const char *s, size_t n)
{
	sb_printf(b, "BT /%s %.1f Tf %.2f %.2f Td ", font, pt, x, y);
	pdf_string(b, s, n);
	sb_puts(b, " Tj ET\n");
}

/* the end of a page: its footer */
static void page_foot(struct sbuf *b, const char *footer)
{
	if (footer)
		text_at(b, "F3", FOOT_PT, MARGIN, MARGIN / 2, footer, strlen(footer));
}

int report_pdf_text(FILE *f, enum report_paper p, const char *heading, const char *text, const char *footer)
{
	double w, h, y;
	int cols = report_pdf_columns(p), npages = 0, ok;
	struct sbuf page[1] = { { 0 } }, out = { 0 };
	char **streams = calloc(MAXPAGES, sizeof *streams);
	size_t *off, nobj;
	const char *line = text ? text : "";

	if (!streams)
		return -1;
	report_paper_size(p, &w, &h);
	y = h - MARGIN - HEAD_PT;
	text_at(page, "F2", HEAD_PT, MARGIN, y, heading, strlen(heading));
	y -= HEAD_PT + 4;
	while (*line && npages < MAXPAGES - 1) {
		const char *end = strchr(line, '\n');
		size_t n = end ? (size_t)(end - line) : strlen(line), at = 0;
		do { /* a line too long for the page goes on below, indented */
			size_t k = n - at, room = (size_t)cols - (at ? 4 : 0);
			if (k > room) { /* at a space if there is one in its second half */
				size_t sp = room;
				while (sp > room / 2 && line[at + sp] != ' ')
					sp--;
				k = sp > room / 2 ? sp + 1 : room;
			}
			if (y < MARGIN + LEAD_PT) {
				page_foot(page, footer);
				streams[npages++] = sb_take(page);
				y = h - MARGIN - BODY_PT;
			}
			y -= LEAD_PT;
			text_at(page, "F1", BODY_PT, MARGIN + (at ? 4 * 0.6 * BODY_PT : 0), y, line + at, k);
			at += k;
		} while (at < n);
		line += n + (end ? 1 : 0);
	}
	page_foot(page, footer);
	streams[npages++] = sb_take(page);

	/* objects: 1 catalog, 2 pages, 3-5 fonts, then a page and its stream each */
	nobj = 5 + 2 * (size_t)npages;
	off = calloc(nobj + 1, sizeof *off);
	if (!off) {
		for (int i = 0; i < npages; i++)
			free(streams[i]);
		free(streams);
		return -1;
	}
	sb_puts(&out, "%PDF-1.4\n");
	off[1] = out.len;
	sb_puts(&out, "1 0 obj\n<< /Type /Catalog /Pages 2 0 R >>\nendobj\n");
	off[2] = out.len;
	sb_puts(&out, "2 0 obj\n<< /Type /Pages /Kids [");
	for (int i = 0; i < npages; i++)
		sb_printf(&out, " %d 0 R", 6 + 2 * i);
	sb_printf(&out, " ] /Count %d >>\nendobj\n", npages);
	{
		static const char *const fonts[3] = { "Courier", "Helvetica-Bold", "Helvetica" };
		for (int i = 0; i < 3; i++) {
			off[3 + i] = out.len;
			sb_printf(&out, "%d 0 obj\n<< /Type /Font /Subtype /Type1 /BaseFont /%s /Encoding /WinAnsiEncoding >>\n"
				"endobj\n", 3 + i, fonts[i]);
		}
	}
	for (int i = 0; i < npages; i++) {
		size_t len = strlen(streams[i]);
		off[6 + 2 * i] = out.len;
		sb_printf(&out, "%d 0 obj\n<< /Type /Page /Parent 2 0 R /MediaBox [0 0 %.2f %.2f] /Resources << /Font "
			"<< /F1 3 0 R /F2 4 0 R /F3 5 0 R >> >> /Contents %d 0 R >>\nendobj\n", 6 + 2 * i, w, h, 7 + 2 * i);
		off[7 + 2 * i] = out.len;
		sb_printf(&out, "%d 0 obj\n<< /Length %zu >>\nstream\n", 7 + 2 * i, len);
		sb_putn(&out, streams[i], len);
		sb_puts(&out, "endstream\nendobj\n");
		free(streams[i]);
	}
	free(streams);
	{
		size_t xref = out.len;
		sb_printf(&out, "xref\n0 %zu\n0000000000 65535 f \n", nobj + 1);
		for (size_t i = 1; i <= nobj; i++)
			sb_printf(&out, "%010zu 00000 n \n", off[i]);
		sb_printf(&out, "trailer\n<< /Size %zu /Root 1 0 R >>\nstartxref\n%zu\n%%%%EOF\n", nobj + 1, xref);
	}
	free(off);
	ok = fwrite(out.s, 1, out.len, f) == out.len;
	free(out.s);
	if (!ok) {
		if (!errno)
			errno = EIO;
		return -1;
	}
	return npages;
}
