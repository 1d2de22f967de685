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
 * Writes the WAP Push and MMS PDUs of core/msg/wsp.c and core/msg/mms.c into
 * DIR for tests/integ/mms_tshark.sh to give to tshark and libwbxml:
 * si.wbxml, si.push, notification.mms, notification.push,
 * retrieve-gif.mms, retrieve-3gp.mms, send.mms, and the SMS parts of
 * the notification push as sms-N.bin (UDH, then data).
 * Usage: wap_sample DIR
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gsm.h"
#include "mms.h"
#include "wbuf.h"
#include "wsp.h"
#include "testfile.h"
#include "testmms.h"

/* A 2x2 GIF89a, two colours (enough for a part; wapd sends real ones). */
static const uint8_t gif[] = {
	'G', 'I', 'F', '8', '9', 'a', 2, 0, 2, 0, 0x80, 0, 0,
	0xff, 0xff, 0xff, 0, 0, 0, 0x2c, 0, 0, 0, 0, 2, 0, 2, 0, 0,
	2, 2, 0x84, 0x51, 0, 0x3b
};

/* Say what failed; 1, the exit status of a failure. */
static int
fail(const char *what, const char *err)
{
	fprintf(stderr, "%s: %s\n", what, err);
	return 1;
}

static int
message(const char *dir, const char *name, int send, int video)
{
	static uint8_t		 fake3gp[4000], amr[6 + 5 * 32];
	struct mms_part		 parts[4];
	struct mms_message	 m;
	struct wbuf		 smil, out;
	const char		*text = "Alice says: \xc3\xa7" "a va? "
				    "\xf0\x9f\x98\x80";
	char			 err[256];
	int			 rv;

	wbuf_init(&smil);
	wbuf_init(&out);
	/* A GIF slide plays the speech as AMR-NB (RFC 4867 section 5). */
	if (mms_smil_audio(&smil, video ? "face.3gp" : "face.gif", video,
	    video ? NULL : "face.amr", "text.txt", 8000, 176, 144, err,
	    sizeof(err)) == -1)
		return fail("smil", err);
	memcpy(amr, "#!AMR\n", 6);
	for (rv = 0; rv < 5; rv++)
		amr[6 + rv * 32] = 0x3c;	/* a 12.2 kbit/s frame, FT 7, Q 1 */
	if (video) {
		/* Any octets: tshark hands video/3gpp parts on as data. */
		memcpy(fake3gp, "\0\0\0\x18" "ftyp3gp4", 12);
		testmms_parts(parts, &smil, "video/3gpp", "face.3gp", fake3gp,
		    sizeof(fake3gp), text);
	} else
		testmms_parts(parts, &smil, "image/gif", "face.gif", gif,
		    sizeof(gif), text);
	memset(&m, 0, sizeof(m));
	m.transaction_id = send ? "lm-send-1" : "lm-tx-42";
	m.message_id = send ? NULL : "lm-42@livemail";
	m.date = 1767225600;
	m.from = send ? NULL : "+447700900123/TYPE=PLMN";
	m.to = "+447700900999/TYPE=PLMN";
	m.subject = "A message from Alice \xe2\x98\xba";
	m.parts = parts;
	m.nparts = 3;
	if (!video) {
		parts[3] = (struct mms_part){ "audio/amr", NULL, "<face.amr>",
		    "face.amr", amr, sizeof(amr) };
		m.nparts = 4;
	}
	m.start = "<smil>";
	rv = send ? mms_send_req(&m, &out, err, sizeof(err)) :
	    mms_retrieve_conf(&m, &out, err, sizeof(err));
	if (rv == -1)
		return fail(name, err);
	rv = testfile_write(dir, name, out.data, out.len);
	wbuf_free(&smil);
	wbuf_free(&out);
	return rv;
}

int
main(int argc, char *argv[])
{
	static struct gsm_part	 sms[8];
	struct wsp_si		 si;
	struct mms_notification	 n;
	struct wbuf		 b, push;
	char			 err[256], name[32];
	int			 nparts, i;
	uint8_t			 buf[300];

	if (argc != 2) {
		fprintf(stderr, "usage: wap_sample DIR\n");
		return 2;
	}
	si = (struct wsp_si){
		.href = "http://lm.example/m/42",
		.si_id = "lm-42",
		.text = "Alice sent you a talking face \xc3\xa7" "a va",
		.created = 1767225600,		/* 2026-01-01T00:00:00Z */
		.expires = 1767225600 + 7 * 86400 + 3600 + 60,
		.action = WSP_SI_SIGNAL_HIGH,
	};
	wbuf_init(&b);
	wbuf_init(&push);
	if (wsp_si_encode(&si, &b, err, sizeof(err)) == -1)
		return fail("si", err);
	testfile_write(argv[1], "si.wbxml", b.data, b.len);
	printf("SI %zu octets, ", b.len);
	wsp_push_encode(&push, 1, WSP_CT_SIC, WSP_APP_WML_UA, b.data, b.len);
	testfile_write(argv[1], "si.push", push.data, push.len);

	n = (struct mms_notification){
		.transaction_id = "lm-tx-42",
		.from = "+447700900123/TYPE=PLMN",
		.subject = "A message from Alice \xe2\x98\xba",
		.size = 24000,
		.expiry = 7 * 86400,
		.location = "http://lm.example/mms/42",
	};
	wbuf_free(&b);
	wbuf_init(&b);
	if (mms_notification_ind(&n, &b, err, sizeof(err)) == -1)
		return fail("notification", err);
	testfile_write(argv[1], "notification.mms", b.data, b.len);
	wbuf_free(&push);
	wbuf_init(&push);
	wsp_push_encode(&push, 2, WSP_CT_MMS, WSP_APP_MMS_UA, b.data, b.len);
	testfile_write(argv[1], "notification.push", push.data, push.len);
	nparts = wsp_push_sms(push.data, push.len, 0x2a, sms, 8, err,
	    sizeof(err));
	if (nparts < 1) {
		fprintf(stderr, "push sms: %s\n", err);
		return 1;
	}
	for (i = 0; i < nparts; i++) {
		memcpy(buf, sms[i].udh, sms[i].udh_len);
		memcpy(buf + sms[i].udh_len, sms[i].data, sms[i].data_len);
		snprintf(name, sizeof(name), "sms-%d.bin", i + 1);
		testfile_write(argv[1], name, buf, sms[i].udh_len + sms[i].data_len);
	}
	printf("notification %zu octets, its push %zu in %d SMS\n", b.len,
	    push.len, nparts);
	wbuf_free(&b);
	wbuf_free(&push);
	if (message(argv[1], "retrieve-gif.mms", 0, 0) != 0 ||
	    message(argv[1], "retrieve-3gp.mms", 0, 1) != 0 ||
	    message(argv[1], "send.mms", 1, 0) != 0)
		return 1;
	return 0;
}
