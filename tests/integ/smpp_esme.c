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
 * The SMPP session (gateway/smpp.c) against a real peer: npm smpp as the
 * SMSC (tests/integ/smsc.mjs), started here as a child and steered by
 * its stdin. TAP on stdout. Usage: smpp_esme NODE SMSC.MJS
 */

#include <sys/types.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <event2/buffer.h>
#include <event2/bufferevent.h>
#include <event2/event.h>

#include "log.h"
#include "smpp.h"
#include "smsc_peer.h"
#include "tap.h"

#define MAX_RESULTS	2000

static struct {
	void		*cookie;
	uint32_t	 status;
	int		 dup;
	int		 part, nparts;
	char		 id[65];
} results[MAX_RESULTS];
static int		nresults;

static char		mo_text[64][256], mo_from[64][SMPP_ADDR_MAX];
static int		nmo, mo_parts[64], links_up, links_down, closed;
static char		receipt_ids[MAX_RESULTS][65];
static int		nreceipts;

static void
cb_link(void *arg, int up, const char *why)
{
	if (up)
		links_up++;
	else
		links_down++;
}

static void
cb_submitted(void *arg, void *cookie, const struct smpp_result *r)
{
	if (nresults == MAX_RESULTS)
		return;
	results[nresults].cookie = cookie;
	results[nresults].status = r->status;
	results[nresults].dup = r->possible_dup;
	results[nresults].part = r->part;
	results[nresults].nparts = r->nparts;
	snprintf(results[nresults].id, sizeof(results[nresults].id), "%s",
	    r->message_id ? r->message_id : "");
	nresults++;
}

static uint64_t	deferred;
static int	ndeferred;

static int
cb_mo(void *arg, const struct smpp_mo *mo)
{
	/* "DEFER ...": answered later with smpp_ack(), as after a store. */
	if (strncmp(mo->text, "DEFER", 5) == 0) {
		deferred = mo->token;
		ndeferred++;
		return SMPP_DEFER;
	}
	if (nmo < 64) {
		snprintf(mo_text[nmo], sizeof(mo_text[nmo]), "%.255s",
		    mo->text);
		snprintf(mo_from[nmo], sizeof(mo_from[nmo]), "%s", mo->from);
		mo_parts[nmo] = mo->parts;
		nmo++;
	}
	return SMPP_ESME_ROK;
}

static int
cb_receipt(void *arg, const struct smpp_receipt *r)
{
	if (nreceipts < MAX_RESULTS)
		snprintf(receipt_ids[nreceipts++], 65, "%s", r->message_id);
	return SMPP_ESME_ROK;
}

static void
cb_closed(void *arg)
{
	closed++;
}

static struct smpp *
open_session(enum smpp_bind bind, const char *password, int tps,
    int response_ms)
{
	struct smpp_conf	c;
	struct smpp_cb		cb = { cb_link, cb_submitted, cb_mo,
				    cb_receipt, cb_closed, NULL };
	char			err[256];
	struct smpp		*s;

	smpp_conf_defaults(&c);
	snprintf(c.host, sizeof(c.host), "127.0.0.1");
	c.port = peer.port;
	snprintf(c.system_id, sizeof(c.system_id), "livemail");
	snprintf(c.password, sizeof(c.password), "%s", password);
	snprintf(c.system_type, sizeof(c.system_type), "LM");
	snprintf(c.source, sizeof(c.source), "1234");
	c.source_ton = SMPP_TON_NETWORK;
	snprintf(c.country_code, sizeof(c.country_code), "44");
	c.bind = bind;
	c.tps = tps;
	c.enquire_ms = 400;
	c.response_ms = response_ms;
	c.reconnect_min_ms = 100;
	c.reconnect_max_ms = 800;
	c.throttle_ms = 150;
	c.throttle_max_ms = 600;
	if ((s = smpp_open(base, &c, &cb, err, sizeof(err))) == NULL)
		tap_diag("smpp_open: %s", err);
	return s;
}

static int
count_ok(int from, int *dups)
{
	int	i, n = 0;

	*dups = 0;
	for (i = from; i < nresults; i++) {
		n += results[i].status == 0;
		*dups += results[i].dup;
	}
	return n;
}

/* MOs of every kind, a redelivery and a deferred acknowledgement. */
static void
test_trx_mo(struct smpp *s)
{
	struct smpp_stats	 st;
	int			 e0, ok;

	/* MOs: plain, national, UCS-2, two parts, a redelivery. */
	peer_cmd("mo 447700900123 1234 LIST");
	ok = wait_int(&nmo, 1, 3000);
	tap_ok(ok && strcmp(mo_text[0], "LIST") == 0 &&
	    strcmp(mo_from[0], "+447700900123") == 0,
	    "an MO reaches the callback: LIST from +447700900123");
	peer_cmd("mo-national 07700900124 1234 HELP");
	ok = wait_int(&nmo, 2, 3000);
	tap_ok(ok && strcmp(mo_from[1], "+447700900124") == 0,
	    "a national sender becomes +447700900124");
	peer_cmd("mo-ucs2 447700900123 1234 SEND bob +33612345678 "
	    "\xc3\xa7" "a va \xf0\x9f\x98\x80");
	ok = wait_int(&nmo, 3, 3000);
	tap_ok(ok && strcmp(mo_text[2], "SEND bob +33612345678 \xc3\xa7"
	    "a va \xf0\x9f\x98\x80") == 0, "a UCS-2 MO with an emoji");
	peer_cmd("mo-concat 447700900123 1234 SEND alice +447700900999 "
	    "this reply is long enough to be sent in two parts");
	ok = wait_int(&nmo, 4, 3000);
	tap_ok(ok && mo_parts[3] == 2 && strcmp(mo_text[3], "SEND alice "
	    "+447700900999 this reply is long enough to be sent in two "
	    "parts") == 0, "an MO in two parts is joined: one callback");
	e0 = peer.nev;
	peer_cmd("mo-twice 447700900123 1234 LIST again");
	wait_events(e0, "deliver_resp", "\"status\":0", 2, 3000);
	pause_ms(100);
	smpp_stats(s, &st);
	tap_ok(nmo == 5 && st.duplicates == 1, "an MO delivered twice makes "
	    "one message (key), both acknowledged");

	/* An MO acknowledged later: ESME_RX_T_APPN, then again and 0. */
	e0 = peer.nev;
	peer_cmd("mo 447700900123 1234 DEFER me");
	ok = wait_int(&ndeferred, 1, 3000);
	pause_ms(100);
	tap_ok(ok && peer_count(e0, "deliver_resp", NULL) == 0,
	    "a deferred MO is not answered yet");
	smpp_ack(s, deferred, SMPP_ESME_RX_T_APPN);
	ok = wait_events(e0, "deliver_resp", "\"status\":100", 1, 3000);
	tap_ok(ok, "smpp_ack sends its status (ESME_RX_T_APPN)");
	peer_cmd("mo 447700900123 1234 DEFER me");
	ok = wait_int(&ndeferred, 2, 3000);
	tap_ok(ok, "the SMSC's second try is not taken for a duplicate");
	smpp_ack(s, deferred, SMPP_ESME_ROK);
	ok = wait_events(e0, "deliver_resp", "\"status\":0", 1, 3000);
	tap_ok(ok, "and is acknowledged when the application says so");
	peer_cmd("mo 447700900123 1234 DEFER me");
	wait_events(e0, "deliver_resp", "\"status\":0", 2, 3000);
	tap_ok(ndeferred == 2, "a third copy after that is a duplicate");
}

/* A dropped link with submits in flight; throttling. */
static void
test_trx_link(struct smpp *s)
{
	struct smpp_stats	 st;
	char			 err[256];
	int			 i, r0, e0, dups, ok, distinct;
	long			 t0;

	/* The link drops with submits in flight: resent, none lost. */
	peer_cmd("hold");
	pause_ms(50);
	e0 = peer.nev;
	r0 = nresults;
	for (i = 0; i < 5; i++)
		smpp_submit(s, NULL, "+447700900123", "in flight", 9, 0,
		    (void *)(intptr_t)(200 + i), err, sizeof(err));
	ok = wait_events(e0, "\"event\":\"submit\"", NULL, 5, 3000);
	tap_ok(ok && nresults == r0, "5 submits in flight, held by the SMSC");
	peer_cmd("kill");
	t0 = now_ms();
	ok = wait_int(&links_up, 2, 5000);
	tap_ok(ok && links_down == 1, "the link drops and binds again after "
	    "%ld ms", now_ms() - t0);
	ok = wait_int(&nresults, r0 + 5, 5000);
	distinct = 0;
	for (i = r0; i < nresults; i++)
		distinct += results[i].status == 0 &&
		    (intptr_t)results[i].cookie == 200 + (i - r0);
	tap_ok(ok && distinct == 5 && count_ok(r0, &dups) == 5 && dups == 5,
	    "all 5 resent and accepted in order, marked possible duplicates");
	tap_ok(peer_count(e0, "\"event\":\"submit\"", "in flight", NULL) == 10,
	    "each was sent twice, nothing else was repeated");

	/* ESME_RTHROTTLED: back off and continue. */
	peer_cmd("throttle 3");
	pause_ms(50);
	e0 = peer.nev;
	r0 = nresults;
	t0 = now_ms();
	for (i = 0; i < 5; i++)
		smpp_submit(s, NULL, "+447700900123", "throttled", 9, 0,
		    (void *)(intptr_t)(300 + i), err, sizeof(err));
	ok = wait_int(&nresults, r0 + 5, 8000);
	smpp_stats(s, &st);
	tap_ok(ok && count_ok(r0, &dups) == 5 && dups == 0 &&
	    st.throttled == 3, "3 ESME_RTHROTTLED, then all 5 accepted, not "
	    "duplicates");
	t0 = now_ms() - t0;
	tap_ok(t0 >= 140 && wait_events(e0, "\"throttled\"", NULL, 3, 3000),
	    "after a pause of 150 ms (%ld ms)", t0);
	/* Throttled again after the pause: the pause doubles. */
	peer_cmd("throttle 2");
	pause_ms(50);
	r0 = nresults;
	t0 = now_ms();
	smpp_submit(s, NULL, "+447700900123", "again", 5, 0, (void *)350,
	    err, sizeof(err));
	ok = wait_int(&nresults, r0 + 1, 8000);
	tap_ok(ok && results[r0].status == 0 && now_ms() - t0 >= 150 + 300 -
	    20, "throttled twice in a row: 150 + 300 ms (%ld ms)",
	    now_ms() - t0);
}

/* Bad PDUs, enquire_link, an unbind from the SMSC and our close. */
static void
test_trx_bad(struct smpp *s)
{
	char			 err[256];
	int			 r0, e0, ok;

	/* Bad PDUs: generic_nack, and the session goes on. */
	e0 = peer.nev;
	peer_cmd("bad wrong-length");
	ok = wait_events(e0, "\"nack\"", "\"status\":2", 1, 3000);
	tap_ok(ok, "command_length 12: generic_nack ESME_RINVCMDLEN");
	peer_cmd("bad unknown-id");
	ok = wait_events(e0, "\"nack\"", "\"seq\":7001,\"status\":3", 1, 3000);
	tap_ok(ok, "command_id 0x99: generic_nack ESME_RINVCMDID, seq kept");
	peer_cmd("bad truncated-tlv");
	ok = wait_events(e0, "\"nack\"", "\"seq\":7002,\"status\":192", 1,
	    3000);
	tap_ok(ok, "a truncated TLV: generic_nack ESME_RINVOPTPARSTREAM");
	peer_cmd("bad oversized");
	ok = wait_events(e0, "\"nack\"", "\"seq\":7003,\"status\":2", 1, 3000);
	tap_ok(ok, "70000 octets: generic_nack ESME_RINVCMDLEN, skipped");
	r0 = nresults;
	peer_cmd("mo 447700900123 1234 STATUS 42");
	smpp_submit(s, NULL, "+447700900123", "still here", 10, 0,
	    (void *)400, err, sizeof(err));
	ok = wait_int(&nmo, 6, 3000) && wait_int(&nresults, r0 + 1, 3000);
	tap_ok(ok && strcmp(mo_text[5], "STATUS 42") == 0 &&
	    results[r0].status == 0 && links_down == 1,
	    "after them an MO and a submit still pass, on the same link");

	/* enquire_link both ways. */
	e0 = peer.nev;
	ok = wait_events(e0, "\"enquire_link\"", NULL, 1, 3000);
	tap_ok(ok, "an idle link sends enquire_link");
	peer_cmd("enquire");
	pause_ms(200);
	tap_ok(links_down == 1, "and answers the SMSC's");

	/* The SMSC unbinds: answer, reconnect. */
	e0 = peer.nev;
	peer_cmd("unbind");
	ok = wait_int(&links_up, 3, 5000);
	tap_ok(ok && peer_find(e0, "unbind_resp") != NULL,
	    "unbind from the SMSC: unbind_resp, then a new bind");

	/* Close: unbind, then the closed callback. */
	e0 = peer.nev;
	smpp_close(s);
	ok = wait_int(&closed, 1, 5000);
	tap_ok(ok && wait_events(e0, "\"event\":\"unbind\"", NULL, 1, 3000),
	    "smpp_close unbinds and reports closed");
}

static void
test_trx(void)
{
	struct smpp		*s;
	char			 err[256], text[400];
	int			 i, r0, e0, dups, ok;

	s = open_session(SMPP_BIND_TRX, "secret", 0, 3000);
	tap_ok(s != NULL && wait_int(&links_up, 1, 5000) &&
	    wait_events(0, "\"bind\"", NULL, 1, 3000),
	    "trx: binds to npm smpp");
	tap_ok(peer_count(0, "\"bind\"", "\"transceiver\"",
	    "\"system_id\":\"livemail\"", NULL) == 1,
	    "the SMSC saw one bind_transceiver as livemail");

	/* 30 texts with receipts. */
	e0 = peer.nev;
	r0 = nresults;
	for (i = 0; i < 30; i++)
		smpp_submit(s, NULL, "+447700900123", "Hello from LiveMail", 19,
		    1, (void *)(intptr_t)(i + 1), err, sizeof(err));
	ok = wait_int(&nresults, r0 + 30, 5000);
	tap_ok(ok && count_ok(r0, &dups) == 30 && dups == 0,
	    "30 submit_sm acknowledged with message ids, none a duplicate");
	/* The SMSC's lines may trail its responses: wait, then count. */
	(void)wait_events(e0, "\"event\":\"submit\"", "\"to\":\"447700900123\"",
	    30, 5000);
	tap_ok(peer_count(e0, "\"event\":\"submit\"", "\"to\":\"447700900123\"",
	    NULL) == 30 && peer_count(e0, "\"to_ton\":1", "\"from\":\"1234\"",
	    NULL) == 30, "the SMSC got 30, to 447700900123 TON 1 from 1234");
	tap_ok(wait_int(&nreceipts, 30, 5000) &&
	    strcmp(receipt_ids[0], results[r0].id) == 0,
	    "30 delivery receipts matched to their message ids (%d)",
	    nreceipts);

	/* A long text in 2 parts, and UCS-2. */
	e0 = peer.nev;
	r0 = nresults;
	memset(text, 'x', 200);
	smpp_submit(s, NULL, "+447700900123", text, 200, 0, (void *)100, err,
	    sizeof(err));
	smpp_submit(s, NULL, "+447700900123", "caf\xc3\xa7 \xf0\x9f\x98\x80",
	    11, 0, (void *)101, err, sizeof(err));
	ok = wait_int(&nresults, r0 + 3, 5000);
	tap_ok(ok && results[r0].nparts == 2 && results[r0 + 1].part == 2,
	    "200 characters go as 2 parts");
	/* npm smpp shows the elements without the UDHL octet. */
	tap_ok(peer_count(e0, "\"udh\":\"0003", "\"esm\":64", NULL) == 2,
	    "with 05 00 03 UDHs and esm_class UDHI");
	tap_ok(peer_count(e0, "\"dc\":8", "caf\xc3\xa7 \xf0\x9f\x98\x80",
	    NULL) == 1, "UCS-2 text arrives as UCS-2 (data_coding 8)");
	test_trx_mo(s);
	test_trx_link(s);
	test_trx_bad(s);
}

static void
test_txrx(void)
{
	struct smpp	*s;
	char		 err[256];
	int		 e0 = peer.nev, r0 = nresults, up0 = links_up, ok;
	long		 t0;

	s = open_session(SMPP_BIND_TXRX, "secret", 0, 3000);
	ok = wait_int(&links_up, up0 + 2, 5000) &&
	    wait_events(e0, "\"bind\"", NULL, 2, 3000);
	tap_ok(ok && peer_count(e0, "\"bind\"", "\"transmitter\"", NULL) == 1 &&
	    peer_count(e0, "\"bind\"", "\"receiver\"", NULL) == 1,
	    "txrx: a transmitter and a receiver bind");
	smpp_submit(s, NULL, "+447700900123", "via tx", 6, 1, (void *)500, err,
	    sizeof(err));
	peer_cmd("mo 447700900123 1234 via rx");
	ok = wait_int(&nresults, r0 + 1, 3000) && wait_int(&nmo, 7, 3000);
	tap_ok(ok && results[r0].status == 0 &&
	    strcmp(mo_text[6], "via rx") == 0,
	    "submits go out on one, MOs come in on the other");
	closed = 0;
	t0 = now_ms();
	smpp_close(s);
	ok = wait_int(&closed, 1, 5000);
	tap_ok(ok && now_ms() - t0 < 1000, "both unbind on close (%ld ms)",
	    now_ms() - t0);
}

static void
test_bad_password(void)
{
	struct smpp	*s;
	int		 e0 = peer.nev, up0 = links_up;

	s = open_session(SMPP_BIND_TRX, "wrong", 0, 3000);
	wait_events(e0, "\"bind\"", "\"status\":14", 3, 3000);
	tap_ok(peer_count(e0, "\"bind\"", "\"status\":14", NULL) >= 3 &&
	    links_up == up0, "a wrong password: ESME_RINVPASWD, retried with "
	    "backoff, never bound");
	smpp_free(s);
}

static void
test_tps(void)
{
	struct smpp	*s;
	char		 err[256];
	int		 i, up0 = links_up, r0 = nresults, ok;
	long		 t0;

	s = open_session(SMPP_BIND_TRX, "secret", 100, 3000);
	wait_int(&links_up, up0 + 1, 5000);
	t0 = now_ms();
	for (i = 0; i < 60; i++)
		smpp_submit(s, NULL, "+447700900123", "rate", 4, 0,
		    (void *)(intptr_t)(600 + i), err, sizeof(err));
	ok = wait_int(&nresults, r0 + 60, 5000);
	t0 = now_ms() - t0;
	tap_ok(ok && t0 >= 450 && t0 < 1500, "tps=100: 60 submits take "
	    "%ld ms (burst 5, then 10 ms apart)", t0);
	smpp_free(s);
}

/* The SMSC keeps the link but never answers: drop, rebind, resend. */
static void
test_response_timeout(void)
{
	struct smpp	*s;
	char		 err[256];
	int		 up0 = links_up, down0 = links_down, r0, dups, ok;
	long		 t0;

	s = open_session(SMPP_BIND_TRX, "secret", 0, 400);
	wait_int(&links_up, up0 + 1, 5000);
	peer_cmd("hold");
	pause_ms(50);
	r0 = nresults;
	t0 = now_ms();
	smpp_submit(s, NULL, "+447700900123", "lost response", 13, 0,
	    (void *)700, err, sizeof(err));
	smpp_submit(s, NULL, "+447700900123", "lost response", 13, 0,
	    (void *)701, err, sizeof(err));
	ok = wait_int(&links_down, down0 + 1, 3000);
	tap_ok(ok && now_ms() - t0 >= 380, "no submit_sm_resp in 400 ms: the "
	    "link is dropped (%ld ms)", now_ms() - t0);
	peer_cmd("release");
	ok = wait_int(&nresults, r0 + 2, 5000);
	tap_ok(ok && count_ok(r0, &dups) == 2 && dups == 2 &&
	    links_up == up0 + 2, "rebound, both resent as possible "
	    "duplicates and accepted");
	smpp_free(s);
}

int
main(int argc, char *argv[])
{
	if (argc != 3) {
		fprintf(stderr, "usage: smpp_esme NODE SMSC.MJS\n");
		return 2;
	}
	signal(SIGPIPE, SIG_IGN);
	if (getenv("LM_TEST_DUMP"))
		log_init("smpp_esme", 1, 2);
	base = event_base_new();
	if (peer_start(argv[1], argv[2], "--password secret") == -1) {
		printf("not ok 1 - the npm smpp SMSC starts\n1..1\n");
		return 1;
	}
	tap_ok(peer.port > 0, "the npm smpp SMSC listens on port %d",
	    peer.port);
	test_trx();
	test_txrx();
	test_bad_password();
	test_tps();
	test_response_timeout();
	peer_stop();
	event_base_free(base);
	return tap_done();
}
