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
 * The e-mail delivery end to end for tests/integ/smtp_aiosmtpd.sh: an
 * animated GIF from core/media/gif_enc.c, the e-mail from core/msg/mail.c, sent
 * with gateway/smtp.c to the relay. With -r N a TEMPFAIL is tried
 * again every 200 ms, up to N attempts, with the same message (as the
 * gateway's delivery queue does). One line per attempt on stdout:
 *   attempt=1 result=tempfail code=0 ms=1 reply=connect: Connection refused
 * Usage: smtp_send [-r N] [-t TIMEOUT-MS] [-H HELO] HOST PORT RCPT GIF-OUT
 * Exit: 0 ok, 1 tempfail, 2 permfail, 3 could not try.
 */

#include <sys/time.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <event2/event.h>

#include "gif_enc.h"
#include "image.h"
#include "mail.h"
#include "smtp.h"
#include "wbuf.h"

#define SUBJECT	"Gr\xc3\xbc\xc3\x9f" "e von Bob \xf0\x9f\x98\x80"
#define TEXT	"Hello Alice,\n\nBob sent you a talking face:\n.a line " \
		"with a leading dot\nFrom here on, \xe2\x82\xac 5 and " \
		"<b>no</b> tags.\n"
#define LINK	"https://lm.example.org/m/4f2a?k=1&v=2"

static struct event_base	*base;
static struct smtp_conf		 conf;
static const char		*rcpt;
static uint8_t			*msg;
static size_t			 msg_len;
static int			 attempt, max_attempts = 1, status = 3;
static struct timeval		 t0;
static struct event		*retry;

static void	try_send(void);

/* Four 40 x 30 frames: a bar that moves, enough to be animated. */
static int
make_gif(uint8_t **out, size_t *len)
{
	struct gif_enc	*enc;
	struct image	 im;
	char		 err[256];
	int		 f, x, y;

	if ((enc = gif_enc_open(40, 30, 10, GIF_ENC_LOOP_FOREVER, err,
	    sizeof(err))) == NULL || image_alloc(&im, 40, 30, 3) == -1) {
		fprintf(stderr, "gif: %s\n", err);
		return -1;
	}
	for (f = 0; f < 4; f++) {
		for (y = 0; y < 30; y++)
			for (x = 0; x < 40; x++) {
				uint8_t *p = im.px + y * im.stride + x * 3;

				p[0] = (uint8_t)(x * 6);
				p[1] = (uint8_t)(y * 8);
				p[2] = x / 10 == f ? 255 : 40;
			}
		if (gif_enc_frame(enc, &im, err, sizeof(err)) == -1) {
			fprintf(stderr, "gif: %s\n", err);
			return -1;
		}
	}
	image_free(&im);
	if (gif_enc_close(enc, out, len, err, sizeof(err)) == -1) {
		fprintf(stderr, "gif: %s\n", err);
		return -1;
	}
	return 0;
}

static long
ms_since(const struct timeval *t)
{
	struct timeval	now;

	gettimeofday(&now, NULL);
	return (now.tv_sec - t->tv_sec) * 1000 + (now.tv_usec - t->tv_usec) /
	    1000;
}

static void
retry_cb(evutil_socket_t fd, short ev, void *arg)
{
	try_send();
}

static void
done(void *arg, enum smtp_result r, int code, const char *reply)
{
	struct timeval	tv = { 0, 200000 };

	printf("attempt=%d result=%s code=%d ms=%ld reply=%s\n", attempt,
	    smtp_result_name(r), code, ms_since(&t0), reply);
	fflush(stdout);
	status = r == SMTP_OK ? 0 : r == SMTP_TEMPFAIL ? 1 : 2;
	if (r == SMTP_TEMPFAIL && attempt < max_attempts)
		evtimer_add(retry, &tv);
}

static void
try_send(void)
{
	char	err[256];

	attempt++;
	gettimeofday(&t0, NULL);
	if (smtp_send(base, &conf, "lm@example.org", rcpt, msg, msg_len,
	    done, NULL, err, sizeof(err)) == NULL) {
		fprintf(stderr, "smtp_send: %s\n", err);
		status = 3;
	}
}

int
main(int argc, char *argv[])
{
	struct mail_msg	 m;
	struct wbuf	 b;
	FILE		*fp;
	uint8_t		*gif;
	size_t		 gif_len;
	char		 err[256];
	int		 ch;

	smtp_conf_defaults(&conf);
	conf.timeout_ms = 5000;
	snprintf(conf.helo, sizeof(conf.helo), "gw.livemail.test");
	while ((ch = getopt(argc, argv, "H:r:t:")) != -1)
		switch (ch) {
		case 'H':
			snprintf(conf.helo, sizeof(conf.helo), "%s", optarg);
			break;
		case 'r':
			max_attempts = atoi(optarg);
			break;
		case 't':
			conf.timeout_ms = atoi(optarg);
			break;
		default:
			return 3;
		}
	argc -= optind;
	argv += optind;
	if (argc != 4) {
		fprintf(stderr, "usage: smtp_send [-r N] [-t MS] [-H HELO] "
		    "HOST PORT RCPT GIF-OUT\n");
		return 3;
	}
	snprintf(conf.host, sizeof(conf.host), "%s", argv[0]);
	conf.port = atoi(argv[1]);
	rcpt = argv[2];
	if (make_gif(&gif, &gif_len) == -1)
		return 3;
	if ((fp = fopen(argv[3], "wb")) == NULL ||
	    fwrite(gif, 1, gif_len, fp) != gif_len || fclose(fp) != 0) {
		perror(argv[3]);
		return 3;
	}
	m = (struct mail_msg){
		.from = "LiveMail <lm@example.org>", .to = rcpt,
		.subject = SUBJECT, .text = TEXT, .link = LINK,
		.gif = gif, .gif_len = gif_len,
		.message_id_domain = "lm.example.org", .date = time(NULL),
	};
	wbuf_init(&b);
	if (mail_build(&m, &b, err, sizeof(err)) == -1) {
		fprintf(stderr, "mail_build: %s\n", err);
		return 3;
	}
	msg = wbuf_take(&b, &msg_len);
	free(gif);

	base = event_base_new();
	retry = evtimer_new(base, retry_cb, NULL);
	try_send();
	event_base_dispatch(base);
	event_free(retry);
	event_base_free(base);
	free(msg);
	return status;
}
