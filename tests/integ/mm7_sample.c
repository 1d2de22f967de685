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
 * The C side of tests/integ/mm7_mmsc.sh. "req gif|3gp DIR" writes an MM7
 * SubmitReq (core/msg/mm7.c) with a real animated GIF (core/media/gif_enc.c) or
 * 3GP (core/media/video_enc.c) of the synthetic face as DIR/body and its
 * Content-Type as DIR/ctype; "rsp FILE" reads an MMSC's answer with
 * mm7_submit_rsp_parse() and prints what it found, one key=value each.
 * "parse-report CTYPE" reads a DeliveryReportReq from stdin with
 * mm7_report_parse() and prints it alike; "report-rsp TID [CODE [NS]]"
 * writes the DeliveryReportRsp of mm7_report_rsp() to stdout.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavutil/log.h>

#include "gif_enc.h"
#include "image.h"
#include "media_synth.h"
#include "mm7.h"
#include "mms.h"
#include "video_enc.h"
#include "wbuf.h"
#include "testfile.h"
#include "testmms.h"

#define W	128
#define H	96
#define FPS	10

/* One second of the talking face, as a GIF or a 3GP in DIR/face.3gp. */
static uint8_t *
media(int video, const char *dir, size_t *len)
{
	struct image		 im;
	struct gif_enc		*g = NULL;
	struct video_enc	*v = NULL;
	char			 err[256], path[1024];
	uint8_t			*out = NULL;
	int			 k;

	if (image_alloc(&im, W, H, 3) == -1)
		return NULL;
	snprintf(path, sizeof(path), "%s/face.3gp", dir);
	if (video)
		v = video_enc_open(VIDEO_3GP, W, H, FPS, 0, path, err,
		    sizeof(err));
	else
		g = gif_enc_open(W, H, FPS, GIF_ENC_LOOP_FOREVER, err,
		    sizeof(err));
	if (v == NULL && g == NULL)
		goto fail;
	for (k = 0; k < FPS; k++) {
		media_synth_face(&im, k, FPS, 1);
		if (video ? video_enc_frame(v, &im, err, sizeof(err)) :
		    gif_enc_frame(g, &im, err, sizeof(err)))
			goto fail;
	}
	if (video) {
		if (video_enc_close(v, err, sizeof(err)) == -1)
			goto fail;
		out = (uint8_t *)testfile_read(path, len);
	} else if (gif_enc_close(g, &out, len, err, sizeof(err)) == -1)
		goto fail;
	image_free(&im);
	return out;
fail:
	fprintf(stderr, "media: %s\n", err);
	image_free(&im);
	return NULL;
}

static int
req(int video, const char *dir)
{
	static const char	 text[] = "Alice says: \xc3\xa7" "a va? "
				    "\xf0\x9f\x98\x80 <&>";
	struct mms_part		 parts[3];
	struct mm7_submit	 s;
	struct wbuf		 smil, out;
	char			 err[256], ctype[256];
	uint8_t			*m;
	size_t			 mlen;

	if ((m = media(video, dir, &mlen)) == NULL)
		return 1;
	wbuf_init(&smil);
	wbuf_init(&out);
	if (mms_smil(&smil, video ? "face.3gp" : "face.gif", video,
	    "text.txt", 1000, 176, 144, err, sizeof(err)) == -1) {
		fprintf(stderr, "smil: %s\n", err);
		return 1;
	}
	testmms_parts(parts, &smil, video ? "video/3gpp" : "image/gif",
	    video ? "face.3gp" : "face.gif", m, mlen, text);
	memset(&s, 0, sizeof(s));
	s.transaction_id = video ? "lm-mm7-3gp" : "lm-mm7-gif";
	s.vasp_id = "livemail";
	s.vas_id = "talking-faces";
	s.sender = "84444";
	s.to = "+447700900999";
	s.subject = "A talking face from Alice \xe2\x98\xba & co";
	s.service_code = "lm-mms";
	s.delivery_report = 1;
	s.parts = parts;
	s.nparts = 3;
	if (mm7_submit_req(&s, &out, ctype, sizeof(ctype), err,
	    sizeof(err)) == -1) {
		fprintf(stderr, "mm7_submit_req: %s\n", err);
		return 1;
	}
	if (testfile_write(dir, "body", out.data, out.len) == -1 ||
	    testfile_write(dir, "ctype", ctype, strlen(ctype)) == -1)
		return 1;
	printf("body=%zu media=%zu\n", out.len, mlen);
	wbuf_free(&smil);
	wbuf_free(&out);
	free(m);
	return 0;
}

static int
rsp(const char *path)
{
	static const char *const	 cls[] = { "ok", "tempfail",
					    "permfail" };
	struct mm7_submit_rsp		 r;
	char				 err[256];
	uint8_t				*buf;
	size_t				 len = 0;

	if ((buf = (uint8_t *)testfile_read(path, &len)) == NULL) {
		perror(path);
		return 1;
	}
	if (mm7_submit_rsp_parse(buf, len, &r, err, sizeof(err)) == -1) {
		printf("error=%s\n", err);
		free(buf);
		return 1;
	}
	printf("status=%d\nclass=%s\nfault=%d\nmessage_id=%s\n"
	    "transaction_id=%s\ntext=%s\n", r.status_code,
	    cls[mm7_status_class(r.status_code)], r.fault, r.message_id,
	    r.transaction_id, r.status_text);
	free(buf);
	return 0;
}

static int
parse_report(const char *ctype)
{
	struct mm7_report	 r;
	struct wbuf		 in;
	char			 err[256], buf[4096];
	size_t			 n;
	int			 rv = 0;

	wbuf_init(&in);
	while ((n = fread(buf, 1, sizeof(buf), stdin)) > 0)
		wbuf_add(&in, buf, n);
	if (mm7_report_parse(in.data, in.len, ctype, &r, err,
	    sizeof(err)) == -1) {
		printf("error=%s\ntransaction_id=%s\nmm7_ns=%s\n", err,
		    r.transaction_id, r.mm7_ns);
		rv = 1;
	} else
		printf("transaction_id=%s\nmessage_id=%s\nrecipient=%s\n"
		    "sender=%s\nstatus=%s\nfinal=%d\ndelivered=%d\ndate=%ld\n"
		    "text=%s\nmm7_ns=%s\nmm7_version=%s\n", r.transaction_id,
		    r.message_id, r.recipient, r.sender, r.status, r.final,
		    r.delivered, r.date, r.status_text, r.mm7_ns,
		    r.mm7_version);
	wbuf_free(&in);
	return rv;
}

static int
report_rsp(const char *tid, const char *code, const char *ns)
{
	struct wbuf	 out;
	char		 err[256];

	wbuf_init(&out);
	if (mm7_report_rsp(tid, ns, code != NULL ? atoi(code) : 1000, NULL,
	    &out, err, sizeof(err)) == -1) {
		fprintf(stderr, "mm7_report_rsp: %s\n", err);
		return 1;
	}
	fwrite(out.data, 1, out.len, stdout);
	wbuf_free(&out);
	return fflush(stdout) == 0 ? 0 : 1;
}

int
main(int argc, char *argv[])
{
	av_log_set_level(AV_LOG_ERROR);
	if (argc == 4 && strcmp(argv[1], "req") == 0 &&
	    (strcmp(argv[2], "gif") == 0 || strcmp(argv[2], "3gp") == 0))
		return req(strcmp(argv[2], "3gp") == 0, argv[3]);
	if (argc == 3 && strcmp(argv[1], "rsp") == 0)
		return rsp(argv[2]);
	if (argc == 3 && strcmp(argv[1], "parse-report") == 0)
		return parse_report(argv[2]);
	if (argc >= 3 && argc <= 5 && strcmp(argv[1], "report-rsp") == 0)
		return report_rsp(argv[2], argc > 3 ? argv[3] : NULL,
		    argc > 4 ? argv[4] : NULL);
	fprintf(stderr, "usage: mm7_sample req gif|3gp DIR\n"
	    "       mm7_sample rsp FILE\n"
	    "       mm7_sample parse-report CTYPE <BODY\n"
	    "       mm7_sample report-rsp TID [CODE [NS]]\n");
	return 2;
}
