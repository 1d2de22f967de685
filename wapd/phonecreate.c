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
 * The phone's mask editor over a draft of create.c: the mask drawn on
 * the photo as a small GIF, and links that move one point by a small or
 * a large step, so an XHTML-MP browser with no script places the points.
 */

#include <sys/stat.h>

#include <fcntl.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "create.h"
#include "err.h"
#include "file.h"
#include "gif_enc.h"
#include "image.h"
#include "log.h"
#include "mask.h"
#include "phonecreate.h"
#include "photo.h"
#include "reply.h"
#include "route.h"
#include "store.h"
#include "store_limit.h"

/* A decimal integer of at most 5 digits, a '-' allowed; -1 if not. */
static int
phonecreate_int(const char *s, int *v)
{
	int	neg = 0, n = 0, digits = 0;

	if (s == NULL)
		return -1;
	if (*s == '-') {
		neg = 1;
		s++;
	}
	for (; *s >= '0' && *s <= '9' && digits < 5; s++, digits++)
		n = n * 10 + (*s - '0');
	if (digits == 0 || *s != '\0')
		return -1;
	*v = neg ? -n : n;
	return 0;
}

int
phonecreate_nudge_parse(const char *p, const char *dx, const char *dy,
    int large, struct phonecreate_nudge *out, char *err, size_t errlen)
{
	memset(out, 0, sizeof(*out));
	out->point = -1;
	if (p == NULL || *p == '\0')
		return err_set(err, errlen, "no point given");
	if (strlen(p) > 8 || (out->point = mask_lookup(p, strlen(p))) < 0)
		return err_set(err, errlen, "unknown point %.8s", p);
	if (phonecreate_int(dx != NULL ? dx : "0", &out->dx) == -1 ||
	    phonecreate_int(dy != NULL ? dy : "0", &out->dy) == -1)
		return err_set(err, errlen, "a step is not a whole number");
	if (out->dx < -large || out->dx > large || out->dy < -large ||
	    out->dy > large)
		return err_set(err, errlen, "step out of range (at most %d "
		    "pixels)", large);
	if (out->dx == 0 && out->dy == 0)
		return err_set(err, errlen, "step out of range (zero)");
	return 0;
}

void
phonecreate_move(struct mask *m, int w, int h,
    const struct phonecreate_nudge *n)
{
	double	x = m->x[n->point] + n->dx, y = m->y[n->point] + n->dy;

	/* On the photo: mask_validate() wants every point inside it. */
	m->x[n->point] = x < 0 ? 0 : x > w - 1 ? w - 1 : x;
	m->y[n->point] = y < 0 ? 0 : y > h - 1 ? h - 1 : y;
}

static void
phonecreate_dot(struct image *im, int cx, int cy, int r, const uint8_t *rgb)
{
	uint8_t	*px;
	int	 x, y;

	for (y = cy - r; y <= cy + r; y++)
		for (x = cx - r; x <= cx + r; x++) {
			if (x < 0 || y < 0 || x >= im->w || y >= im->h)
				continue;
			px = im->px + (size_t)y * im->stride + (size_t)x * 3;
			px[0] = rgb[0];
			px[1] = rgb[1];
			px[2] = rgb[2];
		}
}

void
phonecreate_draw(struct image *im, const struct mask *m, const int crop[4],
    int sel)
{
	static const uint8_t	 black[3] = { 0, 0, 0 };
	static const uint8_t	 side[3][3] = {
		{ 255, 230, 0 },	/* the midline */
		{ 0, 220, 255 },	/* the subject's left */
		{ 60, 255, 60 }		/* the subject's right */
	};
	static const uint8_t	 picked[3] = { 255, 0, 40 };
	double			 sx = (double)im->w / crop[2];
	double			 sy = (double)im->h / crop[3];
	int			 i, k, x, y, c;

	for (i = 0; i < MASK_NPOINTS; i++) {
		if (i == sel)
			continue;
		x = (int)((m->x[i] - crop[0]) * sx + 0.5);
		y = (int)((m->y[i] - crop[1]) * sy + 0.5);
		c = mask_points[i].side == MASK_SIDE_LEFT ? 1 :
		    mask_points[i].side == MASK_SIDE_RIGHT ? 2 : 0;
		phonecreate_dot(im, x, y, 2, black);
		phonecreate_dot(im, x, y, 1, side[c]);
	}
	if (sel < 0 || sel >= MASK_NPOINTS)
		return;
	/* The point picked: a red cross over everything, seen at once. */
	x = (int)((m->x[sel] - crop[0]) * sx + 0.5);
	y = (int)((m->y[sel] - crop[1]) * sy + 0.5);
	for (k = -6; k <= 6; k++) {
		phonecreate_dot(im, x + k, y, 1, black);
		phonecreate_dot(im, x, y + k, 1, black);
	}
	for (k = -5; k <= 5; k++) {
		phonecreate_dot(im, x + k, y, 0, picked);
		phonecreate_dot(im, x, y + k, 0, picked);
	}
}

/* The view of draft d into im (vw x vh RGB); -1 when it is gone. */
static int
phonecreate_view_read(struct wreq *wr, const struct create_draft *d,
    struct image *im)
{
	struct stat	st;
	char		path[CONF_PATH + 80];
	size_t		want, done = 0;
	ssize_t		n;
	int		fd;

	if (d->vw < 1 || d->vh < 1 || d->vw > CREATE_VIEW_W || d->vh >
	    CREATE_VIEW_H || image_alloc(im, d->vw, d->vh, 3) == -1)
		return -1;
	want = im->stride * (size_t)im->h;
	create_view_path(wr->w, d->token, path, sizeof(path));
	if ((fd = open(path, O_RDONLY | O_CLOEXEC)) == -1)
		goto fail;
	if (fstat(fd, &st) == -1 || (size_t)st.st_size != want) {
		close(fd);
		goto fail;
	}
	while (done < want && (n = read(fd, im->px + done, want - done)) > 0)
		done += (size_t)n;
	close(fd);
	if (done == want)
		return 0;
fail:
	image_free(im);
	return -1;
}

/*
 * GET /create/DRAFT/view: the mask on the photo as a GIF for the
 * draft's owner alone (the draft's token is the capability, the
 * session must own it). Its URL carries the nudge count, so a phone's
 * cache never shows an old mask.
 */
static void
phonecreate_get_view(struct wreq *wr, const char *arg, const char *ext)
{
	struct create_draft	*d;
	struct image		 im;
	const char		*p;
	uint8_t			*gif = NULL;
	size_t			 len = 0;
	char			 err[256];
	int			 sel;

	(void)ext;
	if ((d = create_draft_get(wr, arg, NULL)) == NULL)
		return;
	memset(&im, 0, sizeof(im));
	if (phonecreate_view_read(wr, d, &im) == -1) {
		reply_notice(wr, 404, "That photo is gone; upload it again.");
		return;
	}
	p = http_param(wr, "p");
	sel = p != NULL && strlen(p) <= 8 ? mask_lookup(p, strlen(p)) : -1;
	phonecreate_draw(&im, &d->mask, d->crop, sel);
	if (gif_enc_still(&im, &gif, &len, err, sizeof(err)) == -1) {
		image_free(&im);
		reply_fail(wr, err);
		return;
	}
	image_free(&im);
	reply_type(wr, 200, "image/gif", "private, max-age=3600", gif, len);
	free(gif);
}

/*
 * GET /create/DRAFT/nudge?p=FDP&dx=N&dy=N: move point p of the viewer's
 * draft by (dx, dy) photo pixels (at most the large step each way),
 * then back to the editor with p still picked. A link, not a form: a
 * phone of 2005 follows links at one key; the draft's token in the URL
 * keeps foreign pages from making one.
 */
static void
phonecreate_get_nudge(struct wreq *wr, const char *arg, const char *ext)
{
	struct phonecreate_nudge	 n;
	struct create_draft		*d;
	char				 err[128], loc[WREQ_PATH_MAX];
	int				 slot, small, large;

	(void)ext;
	if ((d = create_draft_get(wr, arg, &slot)) == NULL)
		return;
	create_steps(d, &small, &large);
	if (phonecreate_nudge_parse(http_param(wr, "p"), http_param(wr, "dx"),
	    http_param(wr, "dy"), large, &n, err, sizeof(err)) == -1) {
		log_info("%" PRIu64 " wapd nudge-refused reason=\"%s\"", wr->id,
		    err);
		snprintf(loc, sizeof(loc), "That move cannot be made: %s.",
		    err);
		create_show(wr, slot, loc, 400);
		return;
	}
	phonecreate_move(&d->mask, d->w, d->h, &n);
	d->seq++;
	snprintf(loc, sizeof(loc), "/create/%s?p=%s", d->token,
	    mask_points[n.point].fdp);
	reply_redirect(wr, loc);
}

/*
 * GET /create/mms/TOKEN: the photo of an MMS in which livemail-gateway
 * found no face (DATA/tmp/mms-USER-TOKEN.jpg, written for its sender)
 * becomes a draft of the viewer's, if it is theirs, once: its editor
 * places the points. Another account's token is not found.
 */
static void
phonecreate_get_mms(struct wreq *wr, const char *arg, const char *ext)
{
	char	 path[CONF_PATH + 96], err[128], *buf;
	size_t	 len;
	int	 rv;

	(void)ext;
	snprintf(path, sizeof(path), "%s/mms-%" PRId64 "-%s.jpg",
	    wr->w->tmp_dir, wr->user.id, arg);
	if (file_read(path, PHOTO_MAX_BYTES, &buf, &len, err,
	    sizeof(err)) == -1) {
		reply_notice(wr, 404, "That photo is gone; send it again.");
		return;
	}
	(void)unlink(path);
	/* Counted as an upload, as the web's. */
	if ((rv = store_limit_account(wr->w->store, &wr->w->conf.limits,
	    "upload", wr->user.id)) != 1) {
		free(buf);
		reply_notice(wr, rv == 0 ? 429 : 500, rv == 0 ? "That is "
		    "enough uploads for this hour." : "Please try again "
		    "later.");
		return;
	}
	create_from_photo(wr, "My photo", 0, "", (const uint8_t *)buf, len);
	free(buf);
}

/* livemail-wapd(8), URLS: the phone's mask editor (XHTML-MP). */
const struct route phonecreate_routes[] = {
	{ ROUTE_GET, "/create/", ROUTE_ARG_TOKEN, "/view", ROUTE_SESSION,
	    phonecreate_get_view },
	{ ROUTE_GET, "/create/", ROUTE_ARG_TOKEN, "/nudge", ROUTE_SESSION,
	    phonecreate_get_nudge },
	{ ROUTE_GET, "/create/mms/", ROUTE_ARG_TOKEN, "", ROUTE_SESSION,
	    phonecreate_get_mms },
	{ 0, NULL, ROUTE_ARG_NONE, NULL, 0, NULL }
};
