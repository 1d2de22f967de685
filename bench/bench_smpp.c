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
 * Sustained submit_sm throughput of gateway/smpp.c to npm smpp on
 * loopback (tests/integ/smsc.mjs) with a window of 10, and the time
 * from an MO to its reply's submit_sm_resp, and pack/unpack speed.
 * Usage: bench_smpp [-n SUBMITS] [-w WINDOW] NODE SMSC.MJS
 * (LM_NODE_DIR names the folder whose node_modules holds smpp).
 */

#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench.h"
#include "clock.h"
#include "smpp.h"
#include "smpp_pdu.h"
#include "smsc_peer.h"

#define LAT_RUNS	200
#define USAGE	\
    "usage: bench_smpp [-n submits] [-w window] NODE SMSC.MJS\n"

static struct smpp	*sess;
static int		 up, done, failed, nmo;
static double		 mo_sent, lat[LAT_RUNS];	/* us */

static void
cb_link(void *arg, int u, const char *why)
{
	up += u;
}

static void
cb_submitted(void *arg, void *cookie, const struct smpp_result *r)
{
	if (r->status != 0)
		failed++;
	if ((intptr_t)cookie >= 1000000 && nmo <= LAT_RUNS)
		lat[nmo - 1] = (double)clock_mono_us() - mo_sent;
	done++;
}

/* An MO gets a reply at once, as LIST or HELP would. */
static int
cb_mo(void *arg, const struct smpp_mo *mo)
{
	char	err[128];

	nmo++;
	smpp_submit(sess, NULL, mo->from, "Your characters: alice bob", 26, 0,
	    (void *)(intptr_t)(1000000 + nmo), err, sizeof(err));
	return 0;
}

static void
bench_codec(void)
{
	struct smpp_pdu	p, q;
	uint8_t		buf[512];
	size_t		n = 0;
	long		t0, i, runs = 1000000;
	char		err[64];

	smpp_pdu_init(&p, SMPP_SUBMIT_SM, 1);
	strcpy(p.source_addr, "1234");
	strcpy(p.destination_addr, "447700900123");
	p.sm_length = 160;
	memset(p.short_message, 'a', 160);
	t0 = now_ms();
	for (i = 0; i < runs; i++) {
		p.sequence_number = (uint32_t)i + 1;
		smpp_pdu_pack(&p, buf, sizeof(buf), &n, err, sizeof(err));
		smpp_pdu_unpack(&q, buf, n, err, sizeof(err));
	}
	t0 = now_ms() - t0;
	printf("codec: pack+unpack of a 160-character submit_sm (%zu octets): "
	    "%.0f per second\n", n, runs * 1000.0 / (t0 ? t0 : 1));
}

int
main(int argc, char *argv[])
{
	struct smpp_conf	 c;
	struct smpp_cb		 cb = { cb_link, cb_submitted, cb_mo, NULL,
				    NULL, NULL };
	char			 err[256];
	int			 n = 20000, window = 10, i, sent;
	long			 t0, t;
	const struct bench_opt	 opts[] = {
		{ .ch = 'n', .i = &n }, { .ch = 'w', .i = &window }, { .ch = 0 }
	};

	if (bench_getopt(argc, argv, opts, USAGE) == -1)
		return 2;
	if (argc - optind != 2 || n < 1 || window < 1)
		goto usage;
	signal(SIGPIPE, SIG_IGN);
	bench_codec();
	base = event_base_new();
	if (peer_start(argv[optind], argv[optind + 1], "--quiet --no-dlr")) {
		fprintf(stderr, "bench_smpp: the SMSC did not start\n");
		return 1;
	}
	smpp_conf_defaults(&c);
	snprintf(c.host, sizeof(c.host), "127.0.0.1");
	c.port = peer.port;
	snprintf(c.system_id, sizeof(c.system_id), "bench");
	snprintf(c.source, sizeof(c.source), "1234");
	c.window = window;
	c.max_queue = n + LAT_RUNS + 10;
	if ((sess = smpp_open(base, &c, &cb, err, sizeof(err))) == NULL ||
	    !wait_int(&up, 1, 5000)) {
		fprintf(stderr, "bench_smpp: no bind: %s\n", err);
		return 1;
	}

	/* Keep the queue fed in batches, as a delivery queue would. */
	t0 = now_ms();
	for (sent = 0; sent < n; ) {
		for (i = 0; i < 1000 && sent < n; i++, sent++)
			smpp_submit(sess, NULL, "+447700900123", "LiveMail "
			    "message ready: http://lm.example/m/42", 46, 0,
			    (void *)(intptr_t)sent, err, sizeof(err));
		wait_int(&done, sent - 500, 30000);
	}
	wait_int(&done, n, 60000);
	t = now_ms() - t0;
	printf("submit_sm: %d with window %d in %ld ms: %.0f per second, "
	    "%d failed\n", done, window, t, done * 1000.0 / (t ? t : 1),
	    failed);

	/* MO to the reply's submit_sm_resp, one at a time. */
	for (i = 0; i < LAT_RUNS; i++) {
		mo_sent = (double)clock_mono_us();
		peer_cmd("mo 447700900123 1234 LIST %d", i);
		wait_int(&done, n + i + 1, 5000);
	}
	bench_sort(lat, LAT_RUNS);
	printf("MO to its reply's submit_sm_resp (through node and back): "
	    "median %.2f ms, p90 %.2f ms, max %.2f ms over %d\n",
	    lat[LAT_RUNS / 2] / 1000.0, lat[LAT_RUNS * 9 / 10] / 1000.0,
	    lat[LAT_RUNS - 1] / 1000.0, LAT_RUNS);
	smpp_free(sess);
	peer_stop();
	event_base_free(base);
	return failed ? 1 : 0;
usage:
	fputs(USAGE, stderr);
	return 2;
}
