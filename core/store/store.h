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
 * The store: users, characters, messages, media, jobs and deliveries in
 * SQLite (WAL, synchronous=FULL, foreign keys, prepared statements). All
 * SQL of LiveMail lives in core/store/; the API is narrow enough for a
 * second back end (PostgreSQL) later.
 *
 * Functions return 0 on success, STORE_NOTFOUND when a lookup found
 * nothing, STORE_CONFLICT when a uniqueness or ownership check failed,
 * and -1 on error with the reason in store_errmsg().
 */

#ifndef LM_STORE_H
#define LM_STORE_H

#include <stddef.h>
#include <stdint.h>

#define STORE_NOTFOUND		1
#define STORE_CONFLICT		2

#define STORE_MSISDN_MAX	32
#define STORE_EMAIL_MAX		254
#define STORE_HASH_MAX		160
#define STORE_NAME_MAX		64
#define STORE_PATH_MAX		256
#define STORE_TOKEN_MAX		40
#define STORE_TEXT_MAX		4096	/* bytes; 1000 code points fit */
#define STORE_ADDR_MAX		256
#define STORE_REASON_MAX	256
#define STORE_MASK_MAX		2048

struct store;

struct store_user {
	int64_t	id;
	char	msisdn[STORE_MSISDN_MAX];	/* E.164 with +, or "" */
	char	email[STORE_EMAIL_MAX + 1];	/* or "" */
	char	pin_hash[STORE_HASH_MAX];
	char	pw_hash[STORE_HASH_MAX];
	int	verified;
	int	blocked;
	int64_t	created;
};

struct store_character {
	int64_t	id;
	int64_t	owner;
	char	name[STORE_NAME_MAX];
	int	public;
	char	model[STORE_PATH_MAX];		/* folder, relative to data */
	char	mask[STORE_MASK_MAX];		/* livemail-mask(5) text */
	int64_t	created;
	char	voice[STORE_NAME_MAX];		/* "": default-voice */
};

enum store_msg_state {
	STORE_MSG_QUEUED = 0,
	STORE_MSG_RENDERING,
	STORE_MSG_READY,
	STORE_MSG_FAILED
};

struct store_message {
	int64_t			id;
	char			token[STORE_TOKEN_MAX];	/* capability id */
	int64_t			sender;		/* 0: none */
	int64_t			character;
	char			recipient[STORE_ADDR_MAX];
	char			text[STORE_TEXT_MAX];
	char			voice[STORE_NAME_MAX];
	enum store_msg_state	state;
	int			progress;	/* percent */
	char			reason[STORE_REASON_MAX];
	int64_t			created;
	int64_t			updated;
	int			preview;	/* not sent yet: its sender's */
};

enum store_job_state {
	STORE_JOB_QUEUED = 0,
	STORE_JOB_RUNNING,
	STORE_JOB_DONE,
	STORE_JOB_FAILED
};

struct store_job {
	int64_t			id;
	int64_t			message;
	char			kind[16];
	enum store_job_state	state;
	int			attempts;
	int64_t			lease_until;
	char			worker[STORE_NAME_MAX];
	char			reason[STORE_REASON_MAX];
};

struct store_delivery {
	int64_t	id;
	int64_t	message;
	char	channel[16];		/* link sms wappush mms email */
	char	address[STORE_ADDR_MAX];
	char	state[16];		/* waiting pending sending sent
					   delivered failed */
	int	attempts;
	int64_t	next_try;
	char	smsc_id[STORE_NAME_MAX];
	char	reason[STORE_REASON_MAX];
};

struct store_media {
	int64_t	 id;
	char	 kind[16];		/* gif 3gp mp4 wav fap png wbmp ... */
	char	 mime[64];
	char	 etag[STORE_TOKEN_MAX];
	uint8_t	*bytes;			/* malloc'd; free with free() */
	size_t	 len;
};

struct store_session {
	char	token[STORE_TOKEN_MAX];
	int64_t	user;
	char	kind[16];		/* web wap lmp */
	char	csrf[STORE_TOKEN_MAX];
	int64_t	expires;
};

struct store_device {
	char	user_agent[STORE_ADDR_MAX];
	char	uaprof[STORE_ADDR_MAX];
	char	accept[STORE_ADDR_MAX];
	int64_t	seen;
};

/* Current schema version: the number of the last migration. */
int		 store_schema_latest(void);

/*
 * Open (creating) the database at path and apply every migration up to
 * the latest. NULL on failure with the reason in err.
 */
struct store	*store_open(const char *path, char *err, size_t errlen);

/* As store_open, but migrate only up to version (for migration tests). */
struct store	*store_open_version(const char *path, int version, char *err,
		    size_t errlen);
void		 store_close(struct store *);
const char	*store_errmsg(struct store *);
int		 store_schema_version(struct store *);

/*
 * A counter bumped whenever anything a page shows of users or characters
 * changes, in any process: cache keys for rendered pages.
 */
int64_t		 store_generation(struct store *);

/* Users. msisdn or email may be NULL, not both. */
int	store_user_add(struct store *, const char *msisdn, const char *email,
	    const char *pin_hash, const char *pw_hash, int64_t *id);
int	store_user_get(struct store *, int64_t id, struct store_user *);
int	store_user_by_msisdn(struct store *, const char *msisdn,
	    struct store_user *);
int	store_user_by_email(struct store *, const char *email,
	    struct store_user *);
int	store_user_set_flags(struct store *, int64_t id, int verified,
	    int blocked);
int	store_user_list(struct store *,
	    int (*cb)(void *, const struct store_user *), void *arg);

/* Characters. viewer 0: public ones only; else own and public. */
int	store_character_add(struct store *, struct store_character *);
int	store_character_get(struct store *, int64_t id,
	    struct store_character *);
int	store_character_set_model(struct store *, int64_t id,
	    const char *model, const char *mask);
int	store_character_list(struct store *, int64_t viewer, int offset,
	    int limit, int (*cb)(void *, const struct store_character *),
	    void *arg);
/* Every character, for the operator's tools. */
int	store_character_list_all(struct store *,
	    int (*cb)(void *, const struct store_character *), void *arg);
/* Deletes only if owner owns it: STORE_CONFLICT otherwise. */
int	store_character_delete(struct store *, int64_t id, int64_t owner);

/*
 * Accept a message: the message, its render job and its deliveries in
 * one transaction, durable when this returns 0. m->token and m->id are
 * filled in. Nothing of it is visible if it fails.
 */
int	store_message_submit(struct store *, struct store_message *m,
	    const struct store_delivery *d, size_t nd);
int	store_message_get(struct store *, const char *token,
	    struct store_message *);
int	store_message_get_id(struct store *, int64_t id,
	    struct store_message *);
int	store_message_progress(struct store *, int64_t id,
	    enum store_msg_state, int progress, const char *reason);
/* Messages sent by user, newest first. */
int	store_message_list(struct store *, int64_t sender, int offset,
	    int limit, int (*cb)(void *, const struct store_message *),
	    void *arg);
int	store_message_delete(struct store *, int64_t id, int64_t owner);

/*
 * Previews (livemail-wapd(8), PREVIEW): a message rendered as any other
 * but with no delivery, seen by its sender only, not in any list.
 * store_message_preview() submits m so (m->preview set).
 * store_message_preview_send() sends sender's preview id to recipient
 * with deliveries d, in one transaction, without a new render: a link
 * delivery of a ready message is sent at once. STORE_NOTFOUND if id is
 * no (unfailed) preview of sender's. store_message_preview_purge()
 * deletes the previews created before `before' with their media and
 * job, and returns how many, or -1.
 */
int	store_message_preview(struct store *, struct store_message *m);
int	store_message_preview_send(struct store *, int64_t id, int64_t sender,
	    const char *recipient, const struct store_delivery *d, size_t nd);
int	store_message_preview_purge(struct store *, int64_t before);

/* A character's own voice ("" for default-voice); STORE_NOTFOUND. */
int	store_character_set_voice(struct store *, int64_t id,
	    const char *voice);

/* Media of a message (character 0) or of a character (message 0). */
int	store_media_put(struct store *, int64_t message, int64_t character,
	    const char *kind, const char *mime, const void *bytes, size_t len);
int	store_media_get(struct store *, int64_t message, int64_t character,
	    const char *kind, struct store_media *);
void	store_media_free(struct store_media *);

/*
 * Jobs: claim the oldest queued job, or one whose lease ran out, for
 * worker for lease seconds (STORE_NOTFOUND when there is none); finish
 * it; or fail an attempt, which requeues it until max_attempts, then
 * fails it and its message with reason.
 */
int	store_job_claim(struct store *, const char *worker, int lease,
	    struct store_job *);
int	store_job_done(struct store *, int64_t job);
int	store_job_fail(struct store *, int64_t job, const char *reason,
	    int max_attempts);
int	store_job_get(struct store *, int64_t job, struct store_job *);
/* Extend worker's lease on a running job; STORE_CONFLICT if lost. */
int	store_job_renew(struct store *, int64_t job, const char *worker,
	    int lease);
/*
 * Requeue the jobs a dead worker held, without waiting for their leases
 * (the attempt still counts). Returns how many, or -1.
 */
int	store_job_release(struct store *, const char *worker);
/* The job is done and its message ready, in one transaction. */
int	store_job_complete(struct store *, int64_t job);
/* Jobs in a state, or -1. */
int	store_job_count(struct store *, enum store_job_state);

int	store_delivery_list(struct store *, int64_t message,
	    int (*cb)(void *, const struct store_delivery *), void *arg);

/*
 * Login tokens of the line protocol's HTTP form (livemail-protocol(7)):
 * add writes a fresh token for user (at least STORE_TOKEN_MAX bytes),
 * valid for ttl seconds; get finds the user of a token that has not
 * expired and whose user is not blocked (STORE_NOTFOUND otherwise);
 * delete ends one (STORE_NOTFOUND if unknown); purge removes the expired
 * ones and returns how many, or -1.
 */
int	store_login_add(struct store *, int64_t user, int ttl, char *token,
	    size_t len);
int	store_login_get(struct store *, const char *token, int64_t *user);
int	store_login_delete(struct store *, const char *token);
int	store_login_purge(struct store *);

/*
 * Sessions: a random token (core/base/rand.h) for user, of kind "web"
 * (cookie) or "wap" (in the URL), living ttl
 * seconds. Expired sessions are never returned; purge deletes them.
 * Sessions and login tokens are kept as hashes (auth_token_hash()):
 * the token itself is only ever the client's.
 */
int	store_session_add(struct store *, const char *token, int64_t user,
	    const char *kind, const char *csrf, int ttl);
int	store_session_get(struct store *, const char *token,
	    struct store_session *);
int	store_session_delete(struct store *, const char *token);
int	store_session_purge(struct store *);

/*
 * One-time codes that verify a phone number: the hash of the code,
 * valid ttl seconds; get counts a try (callers cap tries).
 */
int	store_otp_put(struct store *, const char *msisdn,
	    const char *code_hash, int ttl);
int	store_otp_get(struct store *, const char *msisdn, char *code_hash,
	    size_t len, int *tries);
int	store_otp_delete(struct store *, const char *msisdn);
/*
 * As store_otp_put, with the PIN hash a sign-up asked for: it becomes
 * the account's only once the code proves the number (pin reads it
 * back, "" if none). No one resets another's PIN by signing up.
 */
int	store_otp_pending(struct store *, const char *msisdn,
	    const char *code_hash, const char *pin_hash, int ttl);
int	store_otp_pin(struct store *, const char *msisdn, char *pin_hash,
	    size_t len);

/* The device an MSISDN was last seen with, through the WAP gateway. */
int	store_device_put(struct store *, const char *msisdn,
	    const struct store_device *);
int	store_device_get(struct store *, const char *msisdn,
	    struct store_device *);

/*
 * The inbox: messages whose recipient is msisdn or email (compared in
 * lower case; wapd stores e-mail recipients so), newest first. Either
 * may be NULL or "".
 */
int	store_message_inbox(struct store *, const char *msisdn,
	    const char *email, int offset, int limit,
	    int (*cb)(void *, const struct store_message *), void *arg);

/*
 * As store_media_get but without the bytes: md->len is their length and
 * md->bytes stays NULL (for ETag checks and lists).
 */
int	store_media_stat(struct store *, int64_t message, int64_t character,
	    const char *kind, struct store_media *md);
/*
 * Media under an ETag of the caller's (a hash of the bytes, at most
 * STORE_TOKEN_MAX - 1 characters) instead of a random one, and the
 * character media of kind under etag, without the bytes, its character
 * in *character (STORE_NOTFOUND if none): content-addressed models.
 */
int	store_media_put_etag(struct store *, int64_t message,
	    int64_t character, const char *kind, const char *mime,
	    const char *etag, const void *bytes, size_t len);
int	store_media_find(struct store *, const char *kind, const char *etag,
	    int64_t *character, struct store_media *md);
/*
 * A character's folder in the store, so that any host renders it:
 * files is a NULL-ended list of triples {file, kind, mime}; put stores
 * each file of dir as the character's media of that kind, get writes
 * those missing in dir (made if need be) from the store, each whole.
 */
int	store_media_put_files(struct store *, int64_t character,
	    const char *dir, const char *const *files);
int	store_media_get_files(struct store *, int64_t character,
	    const char *dir, const char *const *files);


/* A new PIN hash (the operator's tools). */
int	store_user_set_pin(struct store *, int64_t id, const char *pin_hash);

/*
 * The carrier saw an MO from msisdn: its account (if any, not blocked)
 * is verified, and a pending sign-up's one-time code and PIN are void
 * (whoever signed up need not be the number's owner). Returns 1
 * when an account became verified, 0 when none did, -1 on error.
 */
int	store_user_proved(struct store *, const char *msisdn);
/* Mark user verified (the address or number is proved); its links go. */
int	store_user_verify(struct store *, int64_t id);

/*
 * Links that prove an e-mail address (livemail-wapd(8)): add writes a
 * fresh token for user (at least STORE_TOKEN_MAX bytes) valid ttl
 * seconds, kept hashed, beside the user's other live ones, with the
 * password hash its sign-up chose (NULL or "": the account's own); get
 * reads a live link's user and password hash without using it; take
 * uses one up: its password hash (if any) becomes the user's, the user
 * is verified, its other links go and *user is set. STORE_NOTFOUND
 * when the token is unknown, used or expired.
 */
int	store_email_link_add(struct store *, int64_t user, const char *pw_hash,
	    int ttl, char *token, size_t len);
int	store_email_link_get(struct store *, const char *token,
	    int64_t *user, char *pw_hash, size_t len);
int	store_email_link_take(struct store *, const char *token,
	    int64_t *user);
/*
 * Delete the e-mail accounts (without a number) not proved within age
 * seconds of their sign-up that have no live link left: an address
 * nobody proved is free again. The number deleted, or -1.
 */
int	store_user_unproved_purge(struct store *, int age);

/*
 * Check the database: SQLite's integrity and foreign-key checks, and the
 * invariants of accepted work (every message has exactly one job and
 * every delivery its submit gave it, and no job or delivery is without
 * its message). Returns the number of problems (0: sound) with the
 * first one in err, or -1 on error.
 */
int	store_check(struct store *, char *err, size_t errlen);

/* Testing: call fn every n virtual machine steps (crash tests). */
void	store_debug_progress(struct store *, int n, int (*fn)(void *),
	    void *arg);

/*
 * Transactions across calls (livemail-gateway: an MO, the message it
 * sends and its reply commit together). Calls made inside join it;
 * store_message_submit() then neither begins nor commits.
 */
int	store_tx_begin(struct store *);
int	store_tx_commit(struct store *);
void	store_tx_rollback(struct store *);
/*
 * Inside that transaction, a mark to undo back to: unmark keeps what was
 * done since (keep 1) or undoes it (keep 0). Marks nest.
 */
int	store_tx_mark(struct store *);
int	store_tx_unmark(struct store *, int keep);

/* Carrier: MOs, MTs, the block list, receipts (livemail-gateway(8)). */

struct store_mo {
	int64_t	id;
	char	dup_key[STORE_TOKEN_MAX];	/* smpp_mo_key() or Kannel's */
	char	source[STORE_MSISDN_MAX];	/* E.164 where it could be */
	char	dest[STORE_MSISDN_MAX];
	char	via[16];			/* smpp kannel */
	char	text[STORE_TEXT_MAX];
	char	state[16];			/* new done */
	int64_t	received;
};

/*
 * Record an MO, durable when this returns 0, unless one with the same
 * dup_key arrived within window seconds: then STORE_CONFLICT and mo->id
 * is the earlier one's (the SMSC delivered it again).
 */
int	store_mo_add(struct store *, struct store_mo *mo, int window);
/* The MO was answered (its reply is queued). */
int	store_mo_done(struct store *, int64_t id);
/* MOs from source received at or after since, or -1. */
int	store_mo_count(struct store *, const char *source, int64_t since);
/* MOs still "new" (the gateway stopped before answering), oldest first. */
int	store_mo_pending(struct store *, int limit,
	    int (*cb)(void *, const struct store_mo *), void *arg);

struct store_mt {
	int64_t	id;
	char	kind[16];			/* reply otp notice */
	char	source[STORE_MSISDN_MAX];	/* "": the short code */
	char	dest[STORE_ADDR_MAX];	/* MSISDN; an "otp" link: e-mail */
	char	text[STORE_TEXT_MAX];
	int64_t	mo;				/* the MO answered, or 0 */
	char	state[16];	/* waiting sending sent delivered failed */
	int	attempts;
	int64_t	next_try;
	char	smsc_id[STORE_NAME_MAX];
	char	reason[STORE_REASON_MAX];
	int64_t	created;
};

/* Queue an SMS to send; mt->id is filled in. Durable when it returns 0. */
int	store_mt_add(struct store *, struct store_mt *mt);
int	store_mt_get(struct store *, int64_t id, struct store_mt *);

/*
 * The outbound queues (deliveries of ready messages, MTs): due are the
 * waiting ones whose next_try has come and the sending ones whose lease
 * (next_try) ran out, a sender having died mid-attempt; deliveries only
 * once their message is ready, and never those of channel "link" (the
 * sender has the page: nothing to send; they stay "waiting"). attempt
 * marks one sending for lease seconds and counts the attempt,
 * committed before the attempt is made
 * (STORE_CONFLICT when it is no longer due: someone else has it);
 * channel, when not NULL, records the channel chosen for the device.
 * result records the outcome: state "sent", "delivered", "failed" or
 * "waiting" (again at next_try), the SMSC's id and the reason.
 */
int	store_delivery_due(struct store *, int64_t now, int limit,
	    int (*cb)(void *, const struct store_delivery *), void *arg);
int	store_delivery_attempt(struct store *, int64_t id,
	    const char *channel, int lease);
int	store_delivery_result(struct store *, int64_t id, const char *state,
	    int64_t next_try, const char *smsc_id, const char *reason);
int	store_delivery_get(struct store *, int64_t id,
	    struct store_delivery *);
/* Deliveries of messages that failed to render fail too; how many. */
int	store_delivery_expire(struct store *);
int	store_mt_due(struct store *, int64_t now, int limit,
	    int (*cb)(void *, const struct store_mt *), void *arg);
int	store_mt_attempt(struct store *, int64_t id, int lease);
int	store_mt_result(struct store *, int64_t id, const char *state,
	    int64_t next_try, const char *smsc_id, const char *reason);

/*
 * The SMSC's message id of one SMS of a delivery or an MT (one of the
 * two is 0), so that receipts find their way back.
 */
int	store_part_add(struct store *, const char *smsc_id, int64_t delivery,
	    int64_t mt);

/*
 * The link (smpp, kannel, mm7, mm1, smtp) the attempt of a delivery or
 * an MT (one of the two is 0) goes out by, before it is made.
 */
int	store_attempt_via(struct store *, int64_t delivery, int64_t mt,
	    const char *via);

/*
 * Store a delivery receipt that came from the link via: found by
 * smsc_id through the parts, or for the delivery or MT given (Kannel's
 * dlr-url carries our own id), and only when that row went out by via
 * (store_attempt_via()); by our own id it must also have been attempted
 * and not be waiting again. A final failed one (delivered 0) moves its
 * delivery or MT to "failed". A final delivered one (delivered 1) moves
 * one without parts to "delivered"; one sent as parts becomes
 * "delivered" only once every part has such a receipt and its result
 * "sent" is recorded, whichever comes last. STORE_NOTFOUND, with
 * nothing stored, when it matches nothing so.
 */
int	store_receipt_add(struct store *, const char *via,
	    const char *smsc_id, int64_t delivery, int64_t mt,
	    const char *status, int final, int delivered, const char *text);

/* The block list (STOP): set or clear; get is 1 when blocked, 0, -1. */
int	store_block_set(struct store *, const char *msisdn, int blocked,
	    const char *via);
int	store_block_get(struct store *, const char *msisdn);

/*
 * Wake-ups across hosts (PostgreSQL's LISTEN/NOTIFY): a new or requeued
 * job notifies STORE_CHAN_JOB, a message ready or failed
 * STORE_CHAN_MESSAGE with its token. store_listen() returns the socket
 * to wait on, or -1 when the back end has none (SQLite: the programs
 * keep core/base/notify.c); store_notified() consumes what came, the
 * number of notifications (the last payload in buf), or -1.
 */
#define STORE_CHAN_JOB		"lm_job"
#define STORE_CHAN_MESSAGE	"lm_message"
#define STORE_CHAN_MT		"lm_mt"		/* an MT queued, its id */
#define STORE_CHAN_PROGRESS	"lm_progress"	/* not final, its token */
#define STORE_CHAN_GENERATION	"lm_generation"	/* store_generation() */
int	store_listen(struct store *, const char *channel);
int	store_notified(struct store *, char *buf, size_t len);
/*
 * One notification at a time: its channel and payload (cut to their
 * sizes); 1 when one came, 0 when none is pending, -1 when the
 * connection is lost (close the store and listen again).
 */
int	store_notify_next(struct store *, char *chan, size_t chanlen,
	    char *payload, size_t len);
/*
 * The earliest time (store_now() seconds) a running job's lease runs
 * out, for a worker to sleep until; STORE_NOTFOUND when none runs.
 */
int	store_job_next_lease(struct store *, int64_t *when);
/*
 * The earliest time (store_now() seconds) a delivery of a ready message
 * or an MT is due again, waiting or leased (1 at least: a row due at
 * once says 1); 0 when none is, -1.
 */
int64_t	store_due_next(struct store *);

/*
 * Moving up (livemail db copy): every row of an embedded store, media
 * included, into an empty PostgreSQL one at the same schema version, in
 * one transaction of the destination; ids are kept. 0, or -1 with the
 * reason in err.
 */
int	store_transfer(struct store *from, struct store *to, char *err,
	    size_t errlen);

#endif
