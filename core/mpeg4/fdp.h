/*
 * Copyright (c) 2026 The LiveMail authors
 *
 * Permission to use, copy, modify, and distribute this software for any
 * purpose with or without fee is hereby granted, provided that the above
 * copyright notice and this permission notice appear in all copies.
 *
 * THE SOFTWARE IS PROVIDED "AS IS" AND THE AUTHOR DISCLAIMS ALL WARRANTIES
 * WITH REGARD TO THIS SOFTWARE INCLUDING ALL IMPLIED WARRANTIES OF
 * MERCHANTABILITY AND FITNESS. IN NO EVENT SHALL THE AUTHOR BE LIABLE FOR
 * ANY SPECIAL, DIRECT, INDIRECT, OR CONSEQUENTIAL DAMAGES OR ANY DAMAGES
 * WHATSOEVER RESULTING FROM LOSS OF USE, DATA OR PROFITS, WHETHER IN AN
 * ACTION OF CONTRACT, NEGLIGENCE OR OTHER TORTIOUS ACTION, ARISING OUT OF
 * OR IN CONNECTION WITH THE USE OR PERFORMANCE OF THIS SOFTWARE.
 */

/*
 * MPEG-4 face definition parameters (ISO/IEC 14496-2 Annex C): the
 * feature points of Figure C-1, the FAP table C-1 and the FAP units.
 */

#ifndef LM_FDP_H
#define LM_FDP_H

#include <stddef.h>

#define FDP_COUNT	84	/* feature points of groups 2 to 11 */

/* Which side of the subject a point is on (Annex C: the subject's own). */
#define FDP_SIDE_MID	0
#define FDP_SIDE_LEFT	1	/* subject's left: image right, +x */
#define FDP_SIDE_RIGHT	(-1)

struct fdp_point {
	int		 group, index;	/* "group.index" as in Figure C-1 */
	const char	*name;
	int		 side;		/* FDP_SIDE_* */
	int		 mirror_index;	/* same group; itself when MID */
	int		 required;	/* a model must tie it to a vertex */
};

/*
 * The facial animation parameter units (Annex C, Table C-2). Each is
 * a distance of the neutral face divided by 1024, except AU.
 */
enum fdp_unit {
	FDP_UNIT_NONE,		/* FAPs 1 and 2 (high level) */
	FDP_UNIT_IRISD,		/* 3.1.y - 3.3.y */
	FDP_UNIT_ES,		/* 3.5.x - 3.6.x */
	FDP_UNIT_ENS,		/* 3.5.y - 9.15.y */
	FDP_UNIT_MNS,		/* 9.15.y - 2.2.y */
	FDP_UNIT_MW,		/* 8.3.x - 8.4.x */
	FDP_UNIT_AU,		/* 1e-5 rad */
	FDP_UNIT_COUNT
};

/* One row of Table C-1. */
struct fdp_fap {
	const char	*name;		/* "open_jaw" */
	enum fdp_unit	 unit;
	int		 bidir;		/* 1 bidirectional, 0 one way */
	const char	*dir;		/* positive motion: "down", "left" */
	int		 group, index;	/* the FDP it moves; 0.0 if none */
};

#define FDP_FAP_COUNT	68	/* FAPs are numbered 1..68 */

/* Point i (0 <= i < FDP_COUNT); the order is by group, then index. */
const struct fdp_point	*fdp_get(int i);

/* The table index of "group.index", or -1. */
int	fdp_find(int group, int index);

/*
 * Parse "G.I" (len bytes, no NUL needed) to a table index; -1 unless it
 * names a point of the table.
 */
int	fdp_parse(const char *s, size_t len);

/* The table index of the point on the other side (itself on the midline). */
int	fdp_mirror(int i);

/* Write "G.I" of point i into buf (at least 6 bytes); returns buf. */
const char *fdp_label(int i, char *buf, size_t len);

/* Row n (1..68) of Table C-1, or NULL. */
const struct fdp_fap	*fdp_fap_get(int n);

/* "IRISD", "ES", ... for unit u; "?" when out of range. */
const char *fdp_unit_name(enum fdp_unit u);

#endif
