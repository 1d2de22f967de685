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
 * The line protocol of livemail-protocol(7): framing, one line into a
 * verb and its checked arguments, the verb table, the points line of
 * MASK and CREATE, and dot-stuffing. No I/O: the TCP and HTTP sessions,
 * the unit tests and the fuzzer all call these same functions.
 */

#ifndef LM_LINEP_H
#define LM_LINEP_H

#include <stddef.h>

#include "mask.h"

#define LINEP_LINE_MAX		4096	/* bytes of a line, CR LF not counted */
#define LINEP_TEXT_MAX		1000	/* code points of a SEND text */
#define LINEP_PHOTO_MAX		(10 * 1024 * 1024) /* = PHOTO_MAX_BYTES */
#define LINEP_WAIT_DEFAULT	30	/* seconds */
#define LINEP_WAIT_MAX		120
#define LINEP_ERRORS_MAX	10	/* errors in a row, then close */
#define LINEP_ARGV_MAX		3
#define LINEP_LIST_MAX		1000	/* characters in one LIST reply */

/* Reply codes (livemail-protocol(7), ERRORS); 0 is OK. */
#define LINEP_OK		0
#define LINEP_IGNORE		1	/* an empty line: no reply */
#define LINEP_ERR_SYNTAX	400
#define LINEP_ERR_LOGIN		401
#define LINEP_ERR_NOTYOURS	403
#define LINEP_ERR_NOTFOUND	404
#define LINEP_ERR_NOTREADY	409
#define LINEP_ERR_TOOLONG	413
#define LINEP_ERR_RATE		429
#define LINEP_ERR_INTERNAL	500
#define LINEP_ERR_BUSY		503

/*
 * Session states. Lines are read as commands only in ANON and USER;
 * BODY reads the photo bytes a MASK or CREATE header announced, POINTS
 * the points line that follows a CREATE photo, BUSY waits for the store
 * or a worker, WAIT for a message to change, CLOSING for the last reply
 * to leave.
 */
enum linep_state {
	LINEP_STATE_ANON = 0,
	LINEP_STATE_USER,
	LINEP_STATE_BODY,
	LINEP_STATE_POINTS,
	LINEP_STATE_BUSY,
	LINEP_STATE_WAIT,
	LINEP_STATE_CLOSING,
	LINEP_STATE_MAX
};

#define LINEP_IN(st)		(1u << (st))
#define LINEP_ANYONE		(LINEP_IN(LINEP_STATE_ANON) | \
				 LINEP_IN(LINEP_STATE_USER))
#define LINEP_LOGGED_IN		LINEP_IN(LINEP_STATE_USER)

/* One verb per row of linep_verbs.def. */
enum linep_verb {
#define LINEP_VERB(v, states, nmin, nmax, rest, check, run, usage, sec) \
	LINEP_VERB_##v,
#include "linep_verbs.def"
#undef LINEP_VERB
	LINEP_VERB_MAX
};

/* SEND recipients. */
enum linep_rcpt {
	LINEP_RCPT_LINK = 0,	/* "-": a link only */
	LINEP_RCPT_MSISDN,
	LINEP_RCPT_EMAIL
};

/* URL kinds, in the order of the protocol. */
enum linep_media {
	LINEP_MEDIA_GIF = 0,
	LINEP_MEDIA_3GP,
	LINEP_MEDIA_MP4,
	LINEP_MEDIA_FAP,
	LINEP_MEDIA_WAV,
	LINEP_MEDIA_PAGE,
	LINEP_MEDIA_3D,		/* model, FAP stream and speech: 3 URLs */
	LINEP_MEDIA_MAX
};

/* Limits of a deployment (livemail.conf(5)); never above the protocol's. */
struct linep_limits {
	size_t	max_photo;		/* bytes */
	int	max_text;		/* code points */
};

/* One parsed request; argv and text point into line. */
struct linep_req {
	enum linep_verb	 verb;
	int		 argc;
	char		*argv[LINEP_ARGV_MAX];
	char		*text;		/* SEND: the rest of the line */
	char		*voice;		/* SEND, CREATE voice=NAME, or NULL */
	size_t		 textlen;	/* bytes */
	enum linep_rcpt	 rcpt;		/* SEND */
	enum linep_media media;		/* URL */
	int		 seconds;	/* WAIT, capped at LINEP_WAIT_MAX */
	size_t		 nbytes;	/* MASK, CREATE: photo bytes to read */
	int		 points;	/* CREATE: a points line follows */
	int		 close;		/* the reply must end the session */
	char		 line[LINEP_LINE_MAX + 1];
};

/*
 * A row of the verb table: the states it is allowed in (others give
 * 401), its argument count (rest: the last takes the rest of the line),
 * its argument check, its usage for HELP and the section of the
 * specification it implements.
 */
struct linep_verb_info {
	const char	*name;
	enum linep_verb	 verb;
	unsigned	 states;
	int		 nmin, nmax, rest;
	int		(*check)(struct linep_req *,
			    const struct linep_limits *, char *, size_t);
	const char	*usage;
	const char	*spec;
};

/* Indexed by enum linep_verb. */
extern const struct linep_verb_info linep_verbs[LINEP_VERB_MAX];

/* The protocol's own limits: 10 MiB photos, 1000 code points. */
void	linep_limits_default(struct linep_limits *);

/*
 * Framing: find the end of the first line in buf (len bytes). Returns 1
 * with the line's length without CR LF (a bare LF is accepted) in
 * *linelen and the bytes to consume in *used; 0 if more bytes are
 * needed; -1 if no line end can come within LINEP_LINE_MAX bytes (the
 * caller answers 413 and skips to the next LF).
 */
int	linep_frame(const void *buf, size_t len, size_t *linelen,
	    size_t *used);

/*
 * Parse one line (without its line end) into req: the verb (case does
 * not matter), its argument count and every argument checked. Returns
 * LINEP_OK, LINEP_IGNORE for an empty line, or an error code (400, 413)
 * with the text of the reply in err. Even on error req->nbytes and
 * req->points tell how many bytes follow a MASK or CREATE header, so
 * the caller can read them; req->close is set when they cannot be read
 * (more than the photo limit). lim may be NULL for the protocol's own.
 */
int	linep_parse(const void *buf, size_t len, const struct linep_limits *lim,
	    struct linep_req *req, char *err, size_t errlen);

/* 0 if req's verb is allowed in state, else the error code (401). */
int	linep_allowed(const struct linep_req *req, enum linep_state state,
	    char *err, size_t errlen);

/*
 * 1 if an error reply with code counts toward the LINEP_ERRORS_MAX in a
 * row: the client's mistakes (400 401 403 404 413), not the server's
 * answers about time and load (409 429 500 503).
 */
int	linep_counts(int code);

/*
 * Write one data line of a multi-line reply into out: a leading "."
 * doubled, then CR LF. Returns the length it needs (without NUL), as
 * snprintf does; out is NUL-terminated when outlen > 0.
 */
size_t	linep_stuff(const char *line, size_t len, char *out, size_t outlen);

/*
 * Parse a points line: the 26 feature points of mask(5) as "fdp:x,y"
 * separated by spaces, in any order, each exactly once, x and y plain
 * decimal numbers; the fields MASK adds (face=found, face=none,
 * confidence=N with N from 0 to 1) are skipped, so a MASK reply may be
 * sent back whole. Returns 0, or -1 with the bad, repeated or missing
 * points named in err.
 */
int	linep_points_parse(const char *buf, size_t len, struct mask *m,
	    char *err, size_t errlen);

/*
 * Write m as a points line (no line end), coordinates rounded to 0.01
 * and trailing zeros dropped. Returns the length, or -1 if len is too
 * small (LINEP_LINE_MAX always suffices).
 */
int	linep_points_format(const struct mask *m, char *buf, size_t len);

/*
 * The MASK reply after "OK ": the points line, then "face=found
 * confidence=N" (N with two decimals, 0 to 1) or "face=none
 * confidence=0.00". Returns the length, or -1 if len is too small.
 */
int	linep_mask_format(const struct mask *m, int found, double confidence,
	    char *buf, size_t len);

/* "gif", "3gp", "mp4", "fap", "wav"; "" for the page. */
const char	*linep_media_ext(enum linep_media);

/* "anon", "user", ... for logs. */
const char	*linep_state_name(enum linep_state);

#endif
