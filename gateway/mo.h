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
 * What an MO asks for, done against the store, in a store thread: the
 * duplicate check, the block list and quotas, the command (the SMS
 * language of livemail-protocol(7), parsed by gateway/smscmd.c), and
 * the reply queued as an MT, all committed before the SMSC hears that
 * the MO is ours.
 */

#ifndef LM_MO_H
#define LM_MO_H

#include <stddef.h>
#include <stdint.h>

#include "linep.h"
#include "smsc.h"
#include "store.h"

#define MO_REPLY_MAX		480	/* three SMS of 160 */
#define MO_DUP_WINDOW		120	/* seconds: as the SMPP session's */
#define MO_LIST_MAX		20	/* characters named in a LIST reply */

struct conf;
struct store;

struct mo_env {
	const struct conf	*conf;
	struct linep_limits	 limits;
	int			 sms_per_hour;	/* MOs answered per sender */
	int			 queue_reply;	/* 1: an MT; 0: the caller
						   answers (Kannel's HTTP) */
};

struct mo_result {
	int	stored;		/* the MO is committed: acknowledge it */
	int	duplicate;	/* seen within the window: dropped */
	int	quiet;		/* no reply (STOPped, over quota, ...) */
	int64_t	mo, mt, message;
	char	token[STORE_TOKEN_MAX];	/* the message's */
	char	verb[16];
	char	reply[MO_REPLY_MAX + 1];
	char	why[256];	/* for the log when not stored */
};

/*
 * The MO's sender as E.164 ("+" and 8 to 15 digits, the first not 0;
 * ITU-T E.164 §6), from the forms SMSCs and Kannel pass it in
 * (Kannel's unified-prefix: +CC..., 00CC..., 0 and a national number
 * with cc, CC... without the +). -1 with err for anything else: an
 * alphanumeric sender, spaces, too short or too long.
 */
int	mo_sender(const char *in, const char *cc, char *out, size_t outsz,
	    char *err, size_t errlen);

/*
 * Do what the MO in asks, in a transaction of its own, or (in_tx) under
 * a mark in the caller's, which then commits (a batch of MOs). out->
 * stored says whether the SMSC may be told it is ours, once that
 * commit is done; the reply, when there is one, is queued as an MT
 * (env->queue_reply) or left in out->reply for the caller.
 */
void	mo_exec(struct store *, const struct mo_env *env,
	    const struct smsc_mo *in, int in_tx, struct mo_result *out);

#endif
