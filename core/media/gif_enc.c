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
 * Animated GIF encoder: a median-cut global palette from the first
 * frames, then per frame only the changed rectangle (GIF89a section 20,
 * Image Descriptor) with unchanged pixels transparent and disposal
 * "do not dispose" (section 23, Graphic Control Extension). No
 * dithering: error diffusion would change still areas from frame to
 * frame and defeat the differencing.
 */

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gif_lib.h>

#include "err.h"
#include "gif_enc.h"

#define GIF_ENC_COLORS		255	/* opaque; one more is clear */
#define GIF_ENC_HBITS		5	/* histogram bits per channel */
#define GIF_ENC_HSIZE		(1 << (3 * GIF_ENC_HBITS))
#define GIF_ENC_LBITS		6	/* nearest-colour cache bits */
#define GIF_ENC_LSIZE		(1 << (3 * GIF_ENC_LBITS))
#define GIF_ENC_LUT_UNSET	0xff	/* no opaque entry: <= 254 */
#define GIF_ENC_MAX_DELAY	65535	/* 16-bit field, centiseconds */
#define GIF_ENC_RING		4	/* frames queued for the thread */
/*
 * A shown pixel is kept while it is at most this much (squared RGB
 * distance, ~3 % of the cube's diagonal, like ImageMagick's -fuzz 3%)
 * worse than the best entry for the new colour: close palette entries
 * do not flicker, and a slowly moving textured head does not rewrite
 * every pixel every frame (10 s with 4 px of sway: 195 KB, not 283 KB).
 */
#define GIF_ENC_KEEP		160

/*
 * With more colours than entries, 16 entries are fixed rather than fitted
 * to the first frames: the cube's corners, six greys, and a dark and a
 * light mouth colour, so that what only appears later (teeth, the inside
 * of the mouth, a shirt as the head turns) still finds a near entry.
 */
#define GIF_ENC_FIXED		16
static const GifColorType gif_enc_fixed[GIF_ENC_FIXED] = {
	{ 0, 0, 0 }, { 255, 255, 255 }, { 255, 0, 0 }, { 0, 255, 0 },
	{ 0, 0, 255 }, { 255, 255, 0 }, { 255, 0, 255 }, { 0, 255, 255 },
	{ 36, 36, 36 }, { 73, 73, 73 }, { 109, 109, 109 }, { 146, 146, 146 },
	{ 182, 182, 182 }, { 219, 219, 219 }, { 96, 24, 32 },
	{ 200, 110, 120 }
};

/* 32-bit sums: GIF_ENC_PALETTE_BYTES / 3 pixels of 255 fit. */
struct gif_enc_hist {
	uint32_t	count;
	uint32_t	sum[3];
};
_Static_assert(GIF_ENC_PALETTE_BYTES / 3 * 255ull < UINT32_MAX,
    "histogram sums overflow");

struct gif_enc_bin {
	uint32_t	count;
	uint16_t	id;
	uint8_t		c[3];		/* mean colour of the bin */
	uint8_t		key;		/* c[] on the axis being sorted */
};

struct gif_enc_box {
	int		lo, hi;		/* bins[lo .. hi - 1] */
	int		axis;		/* of largest variance */
	double		sse;
};

struct gif_enc {
	int		 w, h, fps, loop, still;
	int		 failed;
	GifFileType	*gif;
	uint8_t		*out;
	size_t		 len, cap;

	uint8_t		*early;		/* first frames, RGB, to fit */
	int		 nearly, maxearly;
	GifColorType	 pal[256];
	int		 ncolors;	/* opaque entries */
	int		 clear;		/* transparent, == ncolors */
	uint8_t		*lut;		/* a byte a cell: fewer pages */
	uint8_t		 bygreen[256];	/* opaque entries by green */

	uint8_t		*rgb;		/* frame being converted */
	uint8_t		*last;		/* the last frame shown, RGB */
	uint8_t		*canvas;	/* indices on screen */
	uint8_t		*idx[2];	/* this frame's, pending's */
	int		 pend;		/* a frame awaits its delay */
	int		 px, py, pw, ph;	/* its rectangle */
	int		 pstart;	/* its frame number */
	int		 nin;		/* frames given */
	int		 nshown;	/* frames through the differencer */

	/*
	 * An animation is coded on a thread of its own: gif_enc_frame
	 * converts a frame into the ring and returns; the thread owns
	 * everything above but nin until gif_enc_close joins it.
	 */
	int		 threaded;
	pthread_t	 thr;
	pthread_mutex_t	 mu;
	pthread_cond_t	 cv;		/* a slot taken or freed, or done */
	uint8_t		*ring[GIF_ENC_RING];
	int		 rhead, rlen, rdone, rfail;
	char		 rerr[256];
};

static int
gif_enc_giferr(struct gif_enc *enc, const char *what, char *err,
    size_t errlen)
{
	const char	*s;

	enc->failed = 1;
	s = enc->gif != NULL ? GifErrorString(enc->gif->Error) : NULL;
	return err_set(err, errlen, "gif: %s: %s", what,
	    s != NULL ? s : "failed");
}

/* giflib's OutputFunc: append to the memory buffer. */
static int
gif_enc_write(GifFileType *gif, const GifByteType *buf, int n)
{
	struct gif_enc	*enc = gif->UserData;
	uint8_t		*p;
	size_t		 cap;

	if (n <= 0)
		return 0;
	if (enc->len + (size_t)n > GIF_ENC_MAX_BYTES)
		return 0;
	if (enc->len + (size_t)n > enc->cap) {
		cap = enc->cap ? enc->cap : 16384;
		while (cap < enc->len + (size_t)n)
			cap *= 2;
		if ((p = realloc(enc->out, cap)) == NULL)
			return 0;
		enc->out = p;
		enc->cap = cap;
	}
	memcpy(enc->out + enc->len, buf, (size_t)n);
	enc->len += (size_t)n;
	return n;
}

/* Start time of frame k in centiseconds, rounded: errors never add up. */
static long long
gif_enc_time(const struct gif_enc *enc, int k)
{
	return ((long long)k * 100 + enc->fps / 2) / enc->fps;
}

/* By the colour on the axis being cut, then by bin for a stable order. */
static int
gif_enc_cmp(const void *a, const void *b)
{
	const struct gif_enc_bin *x = a, *y = b;

	if (x->key != y->key)
		return x->key < y->key ? -1 : 1;
	return x->id < y->id ? -1 : x->id > y->id;
}

/* Count-weighted variance of a box's bins: the axis to cut and its SSE. */
static void
gif_enc_box_stats(struct gif_enc_box *box, const struct gif_enc_bin *bins)
{
	double	n = 0, s[3] = { 0, 0, 0 }, q[3] = { 0, 0, 0 }, v[3], w;
	int	i, a;

	for (i = box->lo; i < box->hi; i++) {
		w = bins[i].count;
		n += w;
		for (a = 0; a < 3; a++) {
			s[a] += w * bins[i].c[a];
			q[a] += w * bins[i].c[a] * bins[i].c[a];
		}
	}
	box->axis = 0;
	for (a = 0; a < 3; a++) {
		v[a] = q[a] - s[a] * s[a] / n;
		if (v[a] > v[box->axis])
			box->axis = a;
	}
	box->sse = v[0] + v[1] + v[2];
	if (box->hi - box->lo < 2)
		box->sse = -1;		/* one bin: cannot be cut */
}

/*
 * Median cut (Heckbert, "Color image quantization for frame buffer
 * display", SIGGRAPH 1982) over a 15-bit histogram, cutting the box
 * with the largest squared error at its weighted median.
 */
static int
gif_enc_median_cut(struct gif_enc *enc, const struct gif_enc_hist *hist,
    struct gif_enc_bin *bins, int nbins, int maxbox)
{
	struct gif_enc_box	box[GIF_ENC_COLORS];
	uint64_t		total, half, run, s[3], n;
	int			nbox = 1, best, i, m, a;

	box[0].lo = 0;
	box[0].hi = nbins;
	gif_enc_box_stats(&box[0], bins);
	while (nbox < maxbox) {
		best = -1;
		for (i = 0; i < nbox; i++)
			if (box[i].sse >= 0 &&
			    (best == -1 || box[i].sse > box[best].sse))
				best = i;
		if (best == -1)
			break;
		for (i = box[best].lo; i < box[best].hi; i++)
			bins[i].key = bins[i].c[box[best].axis];
		qsort(bins + box[best].lo, (size_t)(box[best].hi -
		    box[best].lo), sizeof(*bins), gif_enc_cmp);
		total = 0;
		for (i = box[best].lo; i < box[best].hi; i++)
			total += bins[i].count;
		/* Cut into [lo, m) and [m, hi), both non-empty. */
		half = total / 2;
		run = bins[box[best].lo].count;
		for (m = box[best].lo + 1; m < box[best].hi - 1 && run < half;
		    m++)
			run += bins[m].count;
		box[nbox].lo = m;
		box[nbox].hi = box[best].hi;
		box[best].hi = m;
		gif_enc_box_stats(&box[best], bins);
		gif_enc_box_stats(&box[nbox], bins);
		nbox++;
	}
	/* Each entry is the exact mean of the pixels in its box. */
	for (i = 0; i < nbox; i++) {
		n = 0;
		s[0] = s[1] = s[2] = 0;
		for (m = box[i].lo; m < box[i].hi; m++) {
			n += hist[bins[m].id].count;
			for (a = 0; a < 3; a++)
				s[a] += hist[bins[m].id].sum[a];
		}
		enc->pal[i].Red = (GifByteType)((s[0] + n / 2) / n);
		enc->pal[i].Green = (GifByteType)((s[1] + n / 2) / n);
		enc->pal[i].Blue = (GifByteType)((s[2] + n / 2) / n);
	}
	return nbox;
}

static void	gif_enc_sort_green(struct gif_enc *);

static int
gif_enc_palette(struct gif_enc *enc, char *err, size_t errlen)
{
	struct gif_enc_hist	*hist;
	struct gif_enc_bin	*bins;
	const uint8_t		*p;
	size_t			 i, npx;
	int			 id, nbins, a;

	npx = (size_t)enc->w * (size_t)enc->h * (size_t)enc->nearly;
	if ((hist = calloc(GIF_ENC_HSIZE, sizeof(*hist))) == NULL)
		return err_set(err, errlen, "gif: out of memory");
	for (i = 0, p = enc->early; i < npx; i++, p += 3) {
		id = (p[0] >> 3) << 10 | (p[1] >> 3) << 5 | p[2] >> 3;
		hist[id].count++;
		for (a = 0; a < 3; a++)
			hist[id].sum[a] += p[a];
	}
	nbins = 0;
	for (id = 0; id < GIF_ENC_HSIZE; id++)
		if (hist[id].count)
			nbins++;
	if ((bins = calloc((size_t)nbins, sizeof(*bins))) == NULL) {
		free(hist);
		return err_set(err, errlen, "gif: out of memory");
	}
	nbins = 0;
	for (id = 0; id < GIF_ENC_HSIZE; id++) {
		if (hist[id].count == 0)
			continue;
		bins[nbins].count = hist[id].count;
		bins[nbins].id = (uint16_t)id;
		for (a = 0; a < 3; a++)
			bins[nbins].c[a] = (uint8_t)((hist[id].sum[a] +
			    hist[id].count / 2) / hist[id].count);
		nbins++;
	}
	enc->ncolors = gif_enc_median_cut(enc, hist, bins, nbins,
	    enc->still ? GIF_ENC_COLORS : GIF_ENC_COLORS - GIF_ENC_FIXED);
	if (!enc->still) {
		memcpy(&enc->pal[enc->ncolors], gif_enc_fixed,
		    sizeof(gif_enc_fixed));
		enc->ncolors += GIF_ENC_FIXED;
	}
	enc->clear = enc->ncolors;
	memset(&enc->pal[enc->clear], 0, sizeof(enc->pal[0]) *
	    (size_t)(256 - enc->clear));
	gif_enc_sort_green(enc);
	free(bins);
	free(hist);
	return 0;
}

/* The opaque entries by green, then index (insertion sort, <= 256). */
static void
gif_enc_sort_green(struct gif_enc *enc)
{
	int	i, k, e;

	for (i = 0; i < enc->ncolors; i++) {
		e = i;
		for (k = i; k > 0 &&
		    enc->pal[enc->bygreen[k - 1]].Green > enc->pal[e].Green; k--)
			enc->bygreen[k] = enc->bygreen[k - 1];
		enc->bygreen[k] = (uint8_t)e;
	}
}

/* Squared distance of (r, g, b) to entry i; lower index wins ties. */
static void
gif_enc_try(const struct gif_enc *enc, int i, int r, int g, int b,
    int *best, int *bd)
{
	int	d;

	d = (r - enc->pal[i].Red) * (r - enc->pal[i].Red) +
	    (g - enc->pal[i].Green) * (g - enc->pal[i].Green) +
	    (b - enc->pal[i].Blue) * (b - enc->pal[i].Blue);
	if (*bd == -1 || d < *bd || (d == *bd && i < *best)) {
		*bd = d;
		*best = i;
	}
}

/*
 * Nearest palette entry (the lowest index of the nearest), cached per
 * 18-bit colour cell: searched outward from the cell's green in the
 * entries sorted by green, stopping where green alone is farther than
 * the best, so the answer is the full search's.
 */
static int
gif_enc_index(struct gif_enc *enc, const uint8_t *c)
{
	int	key, lo, hi, mid, best, bd, r, g, b, dg, up, down;

	key = (c[0] >> 2) << 12 | (c[1] >> 2) << 6 | c[2] >> 2;
	if (enc->lut[key] != GIF_ENC_LUT_UNSET)
		return enc->lut[key];
	r = (c[0] & 0xfc) + 2;
	g = (c[1] & 0xfc) + 2;
	b = (c[2] & 0xfc) + 2;
	best = 0;
	bd = -1;
	lo = 0;
	hi = enc->ncolors;
	while (lo < hi) {		/* first entry with green >= g */
		mid = (lo + hi) / 2;
		if (enc->pal[enc->bygreen[mid]].Green < g)
			lo = mid + 1;
		else
			hi = mid;
	}
	up = lo;
	down = lo - 1;
	while (up < enc->ncolors || down >= 0) {
		if (up < enc->ncolors) {
			dg = enc->pal[enc->bygreen[up]].Green - g;
			if (bd != -1 && dg * dg > bd)
				up = enc->ncolors;
			else
				gif_enc_try(enc, enc->bygreen[up++], r, g, b,
				    &best, &bd);
		}
		if (down >= 0) {
			dg = g - enc->pal[enc->bygreen[down]].Green;
			if (bd != -1 && dg * dg > bd)
				down = -1;
			else
				gif_enc_try(enc, enc->bygreen[down--], r, g, b,
				    &best, &bd);
		}
	}
	enc->lut[key] = (uint8_t)best;
	return best;
}

static int
gif_enc_dist(const struct gif_enc *enc, const uint8_t *c, int i)
{
	int	dr = c[0] - enc->pal[i].Red, dg = c[1] - enc->pal[i].Green,
		db = c[2] - enc->pal[i].Blue;

	return dr * dr + dg * dg + db * db;
}

static int
gif_enc_put_image(struct gif_enc *enc, const uint8_t *idx, int x, int y,
    int w, int h, int delay, int transparent, char *err, size_t errlen)
{
	GraphicsControlBlock	gcb;
	GifByteType		ext[4];
	size_t			n;
	int			row;

	if (!enc->still) {
		memset(&gcb, 0, sizeof(gcb));
		gcb.DisposalMode = DISPOSE_DO_NOT;
		gcb.UserInputFlag = false;
		gcb.DelayTime = delay;
		gcb.TransparentColor = transparent ? enc->clear :
		    NO_TRANSPARENT_COLOR;
		n = EGifGCBToExtension(&gcb, ext);
		if (EGifPutExtension(enc->gif, GRAPHICS_EXT_FUNC_CODE, (int)n,
		    ext) == GIF_ERROR)
			return gif_enc_giferr(enc, "graphic control", err,
			    errlen);
	}
	if (EGifPutImageDesc(enc->gif, x, y, w, h, false, NULL) == GIF_ERROR)
		return gif_enc_giferr(enc, "image descriptor", err, errlen);
	for (row = 0; row < h; row++)
		if (EGifPutLine(enc->gif, (GifPixelType *)(uintptr_t)(idx +
		    (size_t)(y + row) * (size_t)enc->w + (size_t)x), w) ==
		    GIF_ERROR)
			return gif_enc_giferr(enc, "image data", err, errlen);
	return 0;
}

/* Write the pending frame, shown until frame number end starts. */
static int
gif_enc_flush(struct gif_enc *enc, int end, char *err, size_t errlen)
{
	long long	delay;
	uint8_t		clear = (uint8_t)enc->clear;
	int		d;

	if (!enc->pend)
		return 0;
	enc->pend = 0;
	delay = gif_enc_time(enc, end) - gif_enc_time(enc, enc->pstart);
	d = delay > GIF_ENC_MAX_DELAY ? GIF_ENC_MAX_DELAY : (int)delay;
	if (gif_enc_put_image(enc, enc->idx[1], enc->px, enc->py, enc->pw,
	    enc->ph, d, enc->pstart > 0, err, errlen) == -1)
		return -1;
	/* Over 655 s still: a clear 1x1 frame carries the rest of it. */
	for (delay -= d; delay > 0; delay -= d) {
		d = delay > GIF_ENC_MAX_DELAY ? GIF_ENC_MAX_DELAY : (int)delay;
		if (gif_enc_put_image(enc, &clear, 0, 0, 1, 1, d, 1, err,
		    errlen) == -1)
			return -1;
	}
	return 0;
}

/* Compare a frame with the screen; the changed part becomes pending. */
static int
gif_enc_show(struct gif_enc *enc, const uint8_t *rgb, char *err,
    size_t errlen)
{
	uint8_t		*idx = enc->idx[0], *tmp;
	const uint8_t	*c;
	size_t		 i, row;
	int		 x, y, x0, y0, x1, y1, ni, ci, first;

	first = enc->nshown == 0;
	x0 = enc->w;
	y0 = enc->h;
	x1 = y1 = -1;
	row = (size_t)enc->w * 3;
	for (y = 0, i = 0; y < enc->h; y++) {
		/*
		 * A row as in the last frame is all clear, as its pixels
		 * would be one by one below; most rows of a talking head
		 * are, and one memcmp beats a palette look-up per pixel.
		 */
		if (!first && memcmp(rgb + i * 3, enc->last + i * 3,
		    row) == 0) {
			memset(idx + i, enc->clear, (size_t)enc->w);
			i += (size_t)enc->w;
			continue;
		}
		for (x = 0; x < enc->w; x++, i++) {
			c = rgb + i * 3;
			/*
			 * A pixel as in the last frame is what the screen
			 * shows, or within the tolerance kept it: the test
			 * below would give it the clear index again.
			 */
			if (!first && memcmp(c, enc->last + i * 3, 3) == 0) {
				idx[i] = (uint8_t)enc->clear;
				continue;
			}
			ni = gif_enc_index(enc, c);
			ci = enc->canvas[i];
			if (!first && (ni == ci || gif_enc_dist(enc, c, ci) <=
			    gif_enc_dist(enc, c, ni) + GIF_ENC_KEEP)) {
				idx[i] = (uint8_t)enc->clear;
				continue;
			}
			idx[i] = (uint8_t)ni;
			enc->canvas[i] = (uint8_t)ni;
			if (x < x0)
				x0 = x;
			if (x > x1)
				x1 = x;
			if (y < y0)
				y0 = y;
			y1 = y;
		}
	}
	memcpy(enc->last, rgb, (size_t)enc->w * (size_t)enc->h * 3);
	if (first) {
		x0 = y0 = 0;
		x1 = enc->w - 1;
		y1 = enc->h - 1;
	}
	if (x1 >= 0) {
		if (gif_enc_flush(enc, enc->nshown, err, errlen) == -1)
			return -1;
		tmp = enc->idx[1];
		enc->idx[1] = enc->idx[0];
		enc->idx[0] = tmp;
		enc->pend = 1;
		enc->pstart = enc->nshown;
		enc->px = x0;
		enc->py = y0;
		enc->pw = x1 - x0 + 1;
		enc->ph = y1 - y0 + 1;
	}
	enc->nshown++;
	return 0;
}

/* Palette, screen descriptor, loop block, then the held frames. */
static int
gif_enc_start(struct gif_enc *enc, char *err, size_t errlen)
{
	ColorMapObject	*map;
	GifByteType	 loop[3];
	int		 gerr, size, i, rv;

	if (gif_enc_palette(enc, err, errlen) == -1)
		return -1;
	for (size = 2; size < enc->ncolors + 1; size *= 2)
		;
	if ((map = GifMakeMapObject(size, enc->pal)) == NULL)
		return err_set(err, errlen, "gif: out of memory");
	if ((enc->gif = EGifOpen(enc, gif_enc_write, &gerr)) == NULL) {
		GifFreeMapObject(map);
		return err_set(err, errlen, "gif: %s",
		    GifErrorString(gerr));
	}
	EGifSetGifVersion(enc->gif, !enc->still);
	rv = EGifPutScreenDesc(enc->gif, enc->w, enc->h, 8, 0, map);
	GifFreeMapObject(map);
	if (rv == GIF_ERROR)
		return gif_enc_giferr(enc, "screen descriptor", err, errlen);
	if (enc->loop != GIF_ENC_LOOP_NONE && !enc->still) {
		/* The Netscape 2.0 application block: sub-block 1, count. */
		loop[0] = 1;
		loop[1] = enc->loop & 0xff;
		loop[2] = (enc->loop >> 8) & 0xff;
		if (EGifPutExtensionLeader(enc->gif,
		    APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
		    EGifPutExtensionBlock(enc->gif, 11, "NETSCAPE2.0") ==
		    GIF_ERROR ||
		    EGifPutExtensionBlock(enc->gif, 3, loop) == GIF_ERROR ||
		    EGifPutExtensionTrailer(enc->gif) == GIF_ERROR)
			return gif_enc_giferr(enc, "loop block", err, errlen);
	}
	for (i = 0; i < enc->nearly; i++)
		if (gif_enc_show(enc, enc->early + (size_t)i *
		    (size_t)enc->w * (size_t)enc->h * 3, err, errlen) == -1)
			return -1;
	free(enc->early);
	enc->early = NULL;
	enc->nearly = 0;
	return 0;
}

static void
gif_enc_to_rgb(const struct image *im, uint8_t *rgb)
{
	const uint8_t	*s;
	int		 x, y;

	for (y = 0; y < im->h; y++) {
		s = im->px + (size_t)y * im->stride;
		for (x = 0; x < im->w; x++, s += im->channels, rgb += 3) {
			if (im->channels < 3) {
				rgb[0] = rgb[1] = rgb[2] = s[0];
			} else {
				rgb[0] = s[0];
				rgb[1] = s[1];
				rgb[2] = s[2];
			}
		}
	}
}

static struct gif_enc *
gif_enc_new(int w, int h, int fps, int loop, int still, char *err,
    size_t errlen)
{
	struct gif_enc	*enc;
	size_t		 npx, frame;

	if (w <= 0 || h <= 0 || w > IMAGE_MAX_DIM || h > IMAGE_MAX_DIM) {
		err_set(err, errlen, "gif: bad size %dx%d", w, h);
		return NULL;
	}
	if (fps < 1 || fps > GIF_ENC_MAX_FPS) {
		err_set(err, errlen, "gif: frame rate %d not in 1..%d",
		    fps, GIF_ENC_MAX_FPS);
		return NULL;
	}
	if (loop < GIF_ENC_LOOP_NONE || loop > 65535) {
		err_set(err, errlen, "gif: loop count %d", loop);
		return NULL;
	}
	if ((enc = calloc(1, sizeof(*enc))) == NULL)
		goto nomem;
	enc->w = w;
	enc->h = h;
	enc->fps = fps;
	enc->loop = loop;
	enc->still = still;
	npx = (size_t)w * (size_t)h;
	frame = npx * 3;
	enc->maxearly = still ? 1 : (int)(GIF_ENC_PALETTE_BYTES / frame);
	if (enc->maxearly > GIF_ENC_PALETTE_FRAMES)
		enc->maxearly = GIF_ENC_PALETTE_FRAMES;
	if (enc->maxearly < 1)
		enc->maxearly = 1;
	enc->early = malloc(frame * (size_t)enc->maxearly);
	enc->rgb = malloc(frame);
	enc->last = malloc(frame);
	enc->canvas = calloc(1, npx);
	enc->idx[0] = malloc(npx);
	enc->idx[1] = malloc(npx);
	enc->lut = malloc(GIF_ENC_LSIZE * sizeof(*enc->lut));
	if (enc->early == NULL || enc->rgb == NULL || enc->last == NULL ||
	    enc->canvas == NULL ||
	    enc->idx[0] == NULL || enc->idx[1] == NULL || enc->lut == NULL) {
		gif_enc_close(enc, NULL, NULL, NULL, 0);
		goto nomem;
	}
	memset(enc->lut, 0xff, GIF_ENC_LSIZE * sizeof(*enc->lut));
	return enc;
nomem:
	err_set(err, errlen, "gif: out of memory");
	return NULL;
}

static void	*gif_enc_thread(void *);

/*
 * An animation on a thread of its own beside the frames being drawn
 * (the 25-word message's 25 ms on the second core); where no thread
 * starts, in the caller's.
 */
struct gif_enc *
gif_enc_open(int w, int h, int fps, int loop, char *err, size_t errlen)
{
	struct gif_enc	*enc;
	int		 i;

	if ((enc = gif_enc_new(w, h, fps, loop, 0, err, errlen)) == NULL)
		return NULL;
	for (i = 0; i < GIF_ENC_RING; i++)
		if ((enc->ring[i] = malloc((size_t)w * (size_t)h * 3)) ==
		    NULL)
			return enc;
	if (pthread_mutex_init(&enc->mu, NULL) != 0)
		return enc;
	if (pthread_cond_init(&enc->cv, NULL) != 0) {
		pthread_mutex_destroy(&enc->mu);
		return enc;
	}
	if (pthread_create(&enc->thr, NULL, gif_enc_thread, enc) != 0) {
		pthread_cond_destroy(&enc->cv);
		pthread_mutex_destroy(&enc->mu);
		return enc;
	}
	enc->threaded = 1;
	return enc;
}

/* The next frame, RGB: held to fit the palette, or compared and shown. */
static int
gif_enc_take(struct gif_enc *enc, const uint8_t *rgb, char *err,
    size_t errlen)
{
	size_t	fbytes = (size_t)enc->w * (size_t)enc->h * 3;

	if (enc->gif == NULL) {
		memcpy(enc->early + (size_t)enc->nearly * fbytes, rgb, fbytes);
		enc->nearly++;
		if (enc->nearly == enc->maxearly &&
		    gif_enc_start(enc, err, errlen) == -1)
			return -1;
		return 0;
	}
	return gif_enc_show(enc, rgb, err, errlen);
}

static void *
gif_enc_thread(void *arg)
{
	struct gif_enc	*enc = arg;
	int		 rv = 0;

	pthread_mutex_lock(&enc->mu);
	for (;;) {
		while (enc->rlen == 0 && !enc->rdone)
			pthread_cond_wait(&enc->cv, &enc->mu);
		if (enc->rlen == 0)
			break;
		pthread_mutex_unlock(&enc->mu);
		if (rv == 0)
			rv = gif_enc_take(enc, enc->ring[enc->rhead],
			    enc->rerr, sizeof(enc->rerr));
		pthread_mutex_lock(&enc->mu);
		enc->rhead = (enc->rhead + 1) % GIF_ENC_RING;
		enc->rlen--;
		enc->rfail = rv == -1;
		pthread_cond_broadcast(&enc->cv);
	}
	pthread_mutex_unlock(&enc->mu);
	return NULL;
}

/* Stop the thread once it has taken every frame; -1 if one failed. */
static int
gif_enc_join(struct gif_enc *enc, char *err, size_t errlen)
{
	if (!enc->threaded)
		return 0;
	pthread_mutex_lock(&enc->mu);
	enc->rdone = 1;
	pthread_cond_broadcast(&enc->cv);
	pthread_mutex_unlock(&enc->mu);
	pthread_join(enc->thr, NULL);
	pthread_cond_destroy(&enc->cv);
	pthread_mutex_destroy(&enc->mu);
	enc->threaded = 0;
	if (enc->rfail) {
		enc->failed = 1;
		return err_set(err, errlen, "%s", enc->rerr);
	}
	return 0;
}

/* frame into a free slot of the ring, for the thread. */
static int
gif_enc_queue(struct gif_enc *enc, const struct image *frame, char *err,
    size_t errlen)
{
	uint8_t	*slot;

	pthread_mutex_lock(&enc->mu);
	while (enc->rlen == GIF_ENC_RING && !enc->rfail)
		pthread_cond_wait(&enc->cv, &enc->mu);
	if (enc->rfail) {
		pthread_mutex_unlock(&enc->mu);
		return gif_enc_join(enc, err, errlen);
	}
	slot = enc->ring[(enc->rhead + enc->rlen) % GIF_ENC_RING];
	pthread_mutex_unlock(&enc->mu);
	/* No one else touches a slot outside rhead .. rhead + rlen. */
	gif_enc_to_rgb(frame, slot);
	pthread_mutex_lock(&enc->mu);
	enc->rlen++;
	pthread_cond_broadcast(&enc->cv);
	pthread_mutex_unlock(&enc->mu);
	return 0;
}

int
gif_enc_frame(struct gif_enc *enc, const struct image *frame, char *err,
    size_t errlen)
{
	if (enc->failed)
		return err_set(err, errlen, "gif: encoder failed before");
	if (frame->w != enc->w || frame->h != enc->h ||
	    frame->px == NULL || (frame->channels != 1 &&
	    frame->channels != 3 && frame->channels != 4))
		return err_set(err, errlen,
		    "gif: frame %dx%d with %d channels, want %dx%d",
		    frame->w, frame->h, frame->channels, enc->w, enc->h);
	if (enc->still && enc->nin > 0)
		return err_set(err, errlen, "gif: a still has one frame");
	enc->nin++;
	if (enc->threaded)
		return gif_enc_queue(enc, frame, err, errlen);
	gif_enc_to_rgb(frame, enc->rgb);
	if (gif_enc_take(enc, enc->rgb, err, errlen) == -1) {
		enc->failed = 1;
		return -1;
	}
	return 0;
}

int
gif_enc_close(struct gif_enc *enc, uint8_t **out, size_t *len, char *err,
    size_t errlen)
{
	int	rv = 0, gerr, i;

	if (gif_enc_join(enc, err, errlen) == -1 && out != NULL)
		rv = -1;
	if (out != NULL && rv == 0) {
		*out = NULL;
		*len = 0;
		if (enc->failed)
			rv = err_set(err, errlen,
			    "gif: encoder failed before");
		else if (enc->nin == 0)
			rv = err_set(err, errlen, "gif: no frames");
		else if (enc->gif == NULL &&
		    gif_enc_start(enc, err, errlen) == -1)
			rv = -1;
		else if (gif_enc_flush(enc, enc->nshown, err, errlen) == -1)
			rv = -1;
	}
	if (enc->gif != NULL && EGifCloseFile(enc->gif, &gerr) == GIF_ERROR &&
	    out != NULL && rv == 0)
		rv = err_set(err, errlen, "gif: %s",
		    GifErrorString(gerr));
	if (out != NULL && rv == 0) {
		*out = enc->out;
		*len = enc->len;
		enc->out = NULL;
	}
	free(enc->out);
	free(enc->early);
	free(enc->rgb);
	free(enc->last);
	free(enc->canvas);
	free(enc->idx[0]);
	free(enc->idx[1]);
	free(enc->lut);
	for (i = 0; i < GIF_ENC_RING; i++)
		free(enc->ring[i]);
	free(enc);
	return rv;
}

int
gif_enc_still(const struct image *im, uint8_t **out, size_t *len,
    char *err, size_t errlen)
{
	struct gif_enc	*enc;

	*out = NULL;
	*len = 0;
	if ((enc = gif_enc_new(im->w, im->h, 1, GIF_ENC_LOOP_NONE, 1, err,
	    errlen)) == NULL)
		return -1;
	if (gif_enc_frame(enc, im, err, errlen) == -1) {
		gif_enc_close(enc, NULL, NULL, NULL, 0);
		return -1;
	}
	return gif_enc_close(enc, out, len, err, errlen);
}
