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
 * livemail user, character and db: the store's administration from the
 * command line.
 */

#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "file.h"
#include "auth.h"
#include "character.h"
#include "notify.h"
#include "cli.h"
#include "cmdline.h"
#include "store.h"
#include "valid.h"
#include "voice_menu.h"

#define CMD_MASK_MAX	(64 * 1024)

#define CMD_USER_ADD	"livemail user add --msisdn MSISDN --pin PIN " \
	"[--email ADDR --password PW]"
#define CMD_USER_VERIFY	"livemail user verify --email ADDR | --msisdn MSISDN"
#define CMD_CHARACTER_ADD "livemail character add --owner MSISDN " \
	"--name NAME --photo FILE --mask FILE [--public]"

/* A stored thing's two verbs: add, with its own flags, and list. */
struct cmd_noun {
	const char	*name;
	const char	*add_usage;
	int		(*add)(struct cli *, int, char *[]);
	int		(*list)(struct store *);
};

static struct store *
cmd_store_open(struct cli *cli)
{
	struct store	*s;
	char		 path[CONF_PATH + 32], err[1024];
	int		 fresh;

	if (cmdline_data_dir(&cli->conf, err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: %s\n", err);
		return NULL;
	}
	cmdline_db_path(&cli->conf, path, sizeof(path));
	/* A server's store is no file (and its URI may hold a password). */
	fresh = strncmp(path, "postgres", 8) != 0 && access(path, F_OK) == -1 &&
	    errno == ENOENT;
	if ((s = store_open(path, err, sizeof(err))) == NULL)
		fprintf(stderr, "livemail: %s\n", err);
	else if (fresh)
		/* A -D typo, or no -D, must not pass for an empty service. */
		fprintf(stderr, "livemail: created a new, empty store %s\n",
		    path);
	return s;
}

/* Open the store, run one listing of it (saying why it failed), close. */
static int
cmd_store_list(struct cli *cli, int (*list)(struct store *))
{
	struct store	*s;
	int		 rv;

	if ((s = cmd_store_open(cli)) == NULL)
		return CLI_FAIL;
	if ((rv = list(s)) != 0)
		fprintf(stderr, "livemail: %s\n", store_errmsg(s));
	store_close(s);
	return rv == 0 ? CLI_OK : CLI_FAIL;
}

static int
cmd_noun(struct cli *cli, const struct cmd_noun *n, int argc, char *argv[])
{
	if (argc >= 2 && strcmp(argv[1], "add") == 0)
		return n->add(cli, argc - 1, argv + 1);
	if (argc == 2 && strcmp(argv[1], "list") == 0)
		return cmd_store_list(cli, n->list);
	fprintf(stderr, "usage: %s\n       livemail %s list\n", n->add_usage,
	    n->name);
	return CLI_USAGE;
}

static int
cmd_user_add(struct cli *cli, int argc, char *argv[])
{
	const char	*msisdn = NULL, *pin = NULL, *email = NULL, *pw = NULL;
	const char	*why;
	char		 pin_hash[AUTH_HASH_MAX] = "", pw_hash[AUTH_HASH_MAX] = "";
	struct store	*s;
	int64_t		 id;
	int		 rv;
	const struct cli_opt	 opts[] = {
		{ "msisdn", &msisdn, NULL },
		{ "pin", &pin, NULL },
		{ "email", &email, NULL },
		{ "password", &pw, NULL },
		{ NULL, NULL, NULL }
	};

	if (cli_opts(argc, argv, opts) == -1 || optind != argc || msisdn == NULL || pin == NULL ||
	    (email == NULL) != (pw == NULL))
		goto usage;
	if (!valid_msisdn(msisdn, &why)) {
		fprintf(stderr, "livemail: --msisdn %s: %s\n", msisdn, why);
		return CLI_USAGE;
	}
	if (!valid_pin(pin, &why)) {
		fprintf(stderr, "livemail: --pin: %s\n", why);
		return CLI_USAGE;
	}
	if (email != NULL && !valid_email(email, &why)) {
		fprintf(stderr, "livemail: --email %s: %s\n", email, why);
		return CLI_USAGE;
	}
	if (pw != NULL && !valid_password(pw, &why)) {
		fprintf(stderr, "livemail: --password: %s\n", why);
		return CLI_USAGE;
	}
	if (auth_init() == -1 ||
	    auth_hash(pin, AUTH_COST_INTERACTIVE, pin_hash,
	    sizeof(pin_hash)) == -1 ||
	    (pw != NULL && auth_hash(pw, AUTH_COST_INTERACTIVE, pw_hash,
	    sizeof(pw_hash)) == -1)) {
		fprintf(stderr, "livemail: password hashing failed\n");
		return CLI_FAIL;
	}
	if ((s = cmd_store_open(cli)) == NULL)
		return CLI_FAIL;
	rv = store_user_add(s, msisdn, email, pin_hash, pw_hash, &id);
	if (rv == STORE_CONFLICT) {
		fprintf(stderr, "livemail: user %s%s%s exists already\n",
		    msisdn, email ? " or " : "", email ? email : "");
		store_close(s);
		return CLI_USAGE;
	}
	if (rv != 0) {
		fprintf(stderr, "livemail: %s\n", store_errmsg(s));
		store_close(s);
		return CLI_FAIL;
	}
	/* Added by the operator: the number is trusted. */
	store_user_set_flags(s, id, 1, 0);
	printf("%" PRId64 "\n", id);
	store_close(s);
	return CLI_OK;
usage:
	fprintf(stderr, "usage: " CMD_USER_ADD "\n");
	return CLI_USAGE;
}

static int
cmd_user_print(void *arg, const struct store_user *u)
{
	(void)arg;
	printf("%" PRId64 "\t%s\t%s\t%s%s\n", u->id,
	    u->msisdn[0] ? u->msisdn : "-", u->email[0] ? u->email : "-",
	    u->verified ? "verified" : "unverified",
	    u->blocked ? ",blocked" : "");
	return 0;
}

static int
cmd_user_list(struct store *s)
{
	return store_user_list(s, cmd_user_print, NULL);
}

/*
 * livemail user verify --email ADDR | --msisdn MSISDN: the operator
 * proves an address or number by hand (no mail relay, or a call).
 */
static int
cmd_user_verify(struct cli *cli, int argc, char *argv[])
{
	const char		*email = NULL, *msisdn = NULL;
	struct store_user	 u;
	struct store		*s;
	int			 rv;
	const struct cli_opt	 opts[] = {
		{ "email", &email, NULL },
		{ "msisdn", &msisdn, NULL },
		{ NULL, NULL, NULL }
	};

	if (cli_opts(argc, argv, opts) == -1 || optind != argc ||
	    (email == NULL) == (msisdn == NULL)) {
		fprintf(stderr, "usage: " CMD_USER_VERIFY "\n");
		return CLI_USAGE;
	}
	if ((s = cmd_store_open(cli)) == NULL)
		return CLI_FAIL;
	rv = email != NULL ? store_user_by_email(s, email, &u) :
	    store_user_by_msisdn(s, msisdn, &u);
	if (rv == 0)
		rv = store_user_verify(s, u.id);
	if (rv == STORE_NOTFOUND)
		fprintf(stderr, "livemail: no user %s\n", email ? email :
		    msisdn);
	else if (rv != 0)
		fprintf(stderr, "livemail: %s\n", store_errmsg(s));
	store_close(s);
	return rv == 0 ? CLI_OK : rv == STORE_NOTFOUND ? CLI_USAGE : CLI_FAIL;
}

int
cmd_user(struct cli *cli, int argc, char *argv[])
{
	static const struct cmd_noun	user = { "user", CMD_USER_ADD,
	    cmd_user_add, cmd_user_list };

	if (argc >= 2 && strcmp(argv[1], "verify") == 0)
		return cmd_user_verify(cli, argc - 1, argv + 1);
	return cmd_noun(cli, &user, argc, argv);
}

/* The stored copies a page needs: the preview for lists. */
static int
cmd_character_media(struct store *s, int64_t id, const char *dir)
{
	char	path[4096], err[512], *buf;
	size_t	len;
	int	rv;

	snprintf(path, sizeof(path), "%s/preview.gif", dir);
	if (file_read(path, 1024 * 1024, &buf, &len, err,
	    sizeof(err)) == -1)
		return -1;
	rv = store_media_put(s, 0, id, "preview", "image/gif", buf, len);
	free(buf);
	return rv == 0 ? 0 : -1;
}

static int
cmd_character_add(struct cli *cli, int argc, char *argv[])
{
	const char		*owner = NULL, *name = NULL, *photo = NULL;
	const char		*maskf = NULL, *why, *voice = NULL;
	struct store_character	 c;
	struct store_user	 u;
	struct store		*s = NULL;
	char			*photo_buf = NULL, *mask_buf = NULL;
	char			 err[1024], model[STORE_PATH_MAX];
	char			 dir[CONF_PATH + STORE_PATH_MAX + 2];
	char			 generic[4096];
	int			 r;
	size_t			 photo_len, mask_len;
	int			 pub = 0, rv = CLI_FAIL;
	const struct cli_opt	 opts[] = {
		{ "owner", &owner, NULL },
		{ "name", &name, NULL },
		{ "photo", &photo, NULL },
		{ "mask", &maskf, NULL },
		{ "public", NULL, &pub },
		{ "voice", &voice, NULL },
		{ NULL, NULL, NULL }
	};

	if (cli_opts(argc, argv, opts) == -1 || optind != argc || owner == NULL || name == NULL ||
	    photo == NULL || maskf == NULL)
		goto usage;
	/* A character's voice is one the compose pages show by name. */
	if (voice != NULL && voice_menu_find(voice) == NULL) {
		fprintf(stderr, "livemail: --voice %s: unknown voice (one of "
		    "livemail-protocol(7) VOICES)\n", voice);
		return CLI_USAGE;
	}
	if (!valid_name(name, &why)) {
		fprintf(stderr, "livemail: --name: %s\n", why);
		return CLI_USAGE;
	}
	if (file_read(photo, 10 * 1024 * 1024, &photo_buf, &photo_len,
	    err, sizeof(err)) == -1 ||
	    file_read(maskf, CMD_MASK_MAX, &mask_buf, &mask_len, err,
	    sizeof(err)) == -1) {
		fprintf(stderr, "livemail: %s\n", err);
		rv = CLI_USAGE;
		goto done;
	}
	if (mask_len >= STORE_MASK_MAX) {
		fprintf(stderr, "livemail: %s: mask larger than %d bytes\n",
		    maskf, STORE_MASK_MAX - 1);
		rv = CLI_USAGE;
		goto done;
	}
	if ((s = cmd_store_open(cli)) == NULL)
		goto done;
	if (store_user_by_msisdn(s, owner, &u) != 0) {
		fprintf(stderr, "livemail: --owner %s: no such user\n", owner);
		rv = CLI_USAGE;
		goto done;
	}
	memset(&c, 0, sizeof(c));
	c.owner = u.id;
	c.public = pub;
	snprintf(c.name, sizeof(c.name), "%s", name);
	snprintf(c.mask, sizeof(c.mask), "%s", mask_buf);
	if (store_character_add(s, &c) != 0 || (voice != NULL &&
	    store_character_set_voice(s, c.id, voice) != 0)) {
		fprintf(stderr, "livemail: %s\n", store_errmsg(s));
		goto done;
	}
	/* Adapt the face into DATA/characters/<id>. */
	snprintf(model, sizeof(model), "characters/%" PRId64, c.id);
	snprintf(dir, sizeof(dir), "%s/characters", cli->conf.data_dir);
	mkdir(dir, 0750);
	snprintf(dir, sizeof(dir), "%s/%s", cli->conf.data_dir, model);
	character_generic_path(generic, sizeof(generic));
	cli_av_log(cli->verbose ? AV_LOG_WARNING : AV_LOG_QUIET);
	r = character_build(photo_buf, photo_len, mask_buf, mask_len, generic,
	    dir, NULL, err, sizeof(err));
	if (r != 0) {
		if (r == -1)
			fprintf(stderr, "livemail: %s\n", err);
		else
			fprintf(stderr, "livemail: %s: %s\n",
			    r == CHARACTER_EPHOTO ? photo : maskf, err);
		store_character_delete(s, c.id, u.id);
		rv = r == -1 ? CLI_FAIL : CLI_USAGE;
		goto done;
	}
	if (cmd_character_media(s, c.id, dir) == -1 ||
	    store_media_put_files(s, c.id, dir, character_files) != 0 ||
	    store_character_set_model(s, c.id, model, c.mask) != 0) {
		fprintf(stderr, "livemail: %s\n", store_errmsg(s));
		store_character_delete(s, c.id, u.id);
		goto done;
	}
	printf("%" PRId64 "\n", c.id);
	rv = CLI_OK;
done:
	if (s != NULL)
		store_close(s);
	free(photo_buf);
	free(mask_buf);
	return rv;
usage:
	fprintf(stderr, "usage: " CMD_CHARACTER_ADD "\n");
	return CLI_USAGE;
}

/* One character: the owner by the MSISDN character add takes. */
static int
cmd_character_print(void *arg, const struct store_character *c)
{
	struct store_user	u;
	char			owner[STORE_MSISDN_MAX + 32];

	if (store_user_get(arg, c->owner, &u) == 0 && u.msisdn[0] != '\0')
		snprintf(owner, sizeof(owner), "%s", u.msisdn);
	else
		snprintf(owner, sizeof(owner), "user:%" PRId64, c->owner);
	printf("%" PRId64 "\t%s\t%s\t%s\n", c->id, owner,
	    c->public ? "public" : "private", c->name);
	return 0;
}

/* The operator sees every character: a list per owner. */
static int
cmd_character_list(struct store *s)
{
	printf("ID\tOWNER\tVISIBILITY\tNAME\n");
	return store_character_list_all(s, cmd_character_print, s);
}

int
cmd_character(struct cli *cli, int argc, char *argv[])
{
	static const struct cmd_noun	character = { "character",
	    CMD_CHARACTER_ADD, cmd_character_add, cmd_character_list };

	return cmd_noun(cli, &character, argc, argv);
}

int
cmd_db(struct cli *cli, int argc, char *argv[])
{
	struct store	*s;
	char		 err[1024];
	int		 n;

	if (argc >= 2 && strcmp(argv[1], "copy") == 0)
		return cmd_db_copy(cli, argc - 1, argv + 1);
	if (argc != 2 || (strcmp(argv[1], "migrate") != 0 &&
	    strcmp(argv[1], "check") != 0)) {
		fprintf(stderr, "usage: livemail db migrate | db check | "
		    "db copy --to postgresql://...\n");
		return CLI_USAGE;
	}
	if ((s = cmd_store_open(cli)) == NULL)
		return CLI_FAIL;
	if (strcmp(argv[1], "migrate") == 0) {
		printf("schema version %d\n", store_schema_version(s));
		store_close(s);
		return CLI_OK;
	}
	n = store_check(s, err, sizeof(err));
	store_close(s);
	if (n == 0) {
		printf("ok\n");
		return CLI_OK;
	}
	fprintf(stderr, "livemail: %d problem%s: %s\n", n, n == 1 ? "" : "s",
	    err);
	return CLI_FAIL;
}

/*
 * livemail send: accept a message as the front ends do (committed with
 * its render job and deliveries), and print its id (the capability
 * token of its page).
 */
int
cmd_send(struct cli *cli, int argc, char *argv[])
{
	static const struct option opts[] = {
		{ "from", required_argument, NULL, 'f' },
		{ "character", required_argument, NULL, 'c' },
		{ "to", required_argument, NULL, 't' },
		{ "text", required_argument, NULL, 'x' },
		{ "voice", required_argument, NULL, 'v' },
		{ NULL, 0, NULL, 0 }
	};
	struct store_message	*m;
	struct store_character	 c;
	struct store_user	 u;
	struct store_delivery	 d;
	struct store		*s;
	const char		*from = NULL, *to = "-", *text = NULL;
	const char		*voice = NULL, *why;
	char			*end;
	long			 id = -1, n;
	size_t			 nd = 0;
	int			 ch, rv = CLI_FAIL;

	while ((ch = getopt_long(argc, argv, "", opts, NULL)) != -1) {
		switch (ch) {
		case 'f': from = optarg; break;
		case 'c':
			id = strtol(optarg, &end, 10);
			if (*optarg == '\0' || *end != '\0' || id < 1)
				goto usage;
			break;
		case 't': to = optarg; break;
		case 'x': text = optarg; break;
		case 'v': voice = optarg; break;
		default:
			goto usage;
		}
	}
	if (optind != argc || from == NULL || id < 1 || text == NULL)
		goto usage;
	if (voice != NULL && cli_voice(voice) == -1)
		return CLI_USAGE;
	n = valid_utf8(text, strlen(text));
	if (n < 1 || n > cli->conf.limits.max_text ||
	    strlen(text) >= STORE_TEXT_MAX) {
		fprintf(stderr, "livemail: --text: 1 to %d characters of "
		    "UTF-8\n", cli->conf.limits.max_text);
		return CLI_USAGE;
	}
	memset(&d, 0, sizeof(d));
	if (strcmp(to, "-") == 0)
		snprintf(d.channel, sizeof(d.channel), "link");
	else if (valid_msisdn(to, &why))
		snprintf(d.channel, sizeof(d.channel), "sms");
	else if (valid_email(to, &why))
		snprintf(d.channel, sizeof(d.channel), "email");
	else {
		fprintf(stderr, "livemail: --to %s: an MSISDN, an e-mail "
		    "address or -\n", to);
		return CLI_USAGE;
	}
	/* A link only has a delivery too, as on the line protocol. */
	if (strcmp(to, "-") != 0)
		snprintf(d.address, sizeof(d.address), "%s", to);
	nd = 1;
	if ((s = cmd_store_open(cli)) == NULL)
		return CLI_FAIL;
	if (store_user_by_msisdn(s, from, &u) != 0) {
		fprintf(stderr, "livemail: --from %s: no such user\n", from);
		rv = CLI_USAGE;
		goto out;
	}
	if (store_character_get(s, id, &c) != 0 ||
	    (!c.public && c.owner != u.id)) {
		/* Another's private character looks like none at all. */
		fprintf(stderr, "livemail: --character %ld: no such "
		    "character\n", id);
		rv = CLI_USAGE;
		goto out;
	}
	if ((m = calloc(1, sizeof(*m))) == NULL)
		goto out;
	m->sender = u.id;
	m->character = c.id;
	snprintf(m->recipient, sizeof(m->recipient), "%s", to);
	snprintf(m->text, sizeof(m->text), "%s", text);
	snprintf(m->voice, sizeof(m->voice), "%s", voice ? voice :
	    c.voice[0] != '\0' ? c.voice : cli->conf.render.default_voice);
	if (store_message_submit(s, m, &d, nd) != 0)
		fprintf(stderr, "livemail: %s\n", store_errmsg(s));
	else {
		char	dir[CONF_PATH + 16], err[256];

		printf("%s\n", m->token);
		/* Wake the render pool now rather than at its next poll. */
		notify_dir(cli->conf.data_dir, dir, sizeof(dir));
		(void)notify_post(dir, m->token, err, sizeof(err));
		rv = CLI_OK;
	}
	free(m);
out:
	store_close(s);
	return rv;
usage:
	fprintf(stderr, "usage: livemail send --from MSISDN --character ID "
	    "--text TEXT [--to RECIPIENT] [--voice V]\n");
	return CLI_USAGE;
}

static int
cmd_status_dlv(void *arg, const struct store_delivery *d)
{
	(void)arg;
	printf(" delivery=%s:%s", d->channel, d->state);
	return 0;
}

/* livemail status: the state of a message, as STATUS tells a client. */
int
cmd_status(struct cli *cli, int argc, char *argv[])
{
	static const char	*states[] = { "queued", "rendering", "ready",
	    "failed" };
	struct store_message	*m;
	struct store		*s;
	const char		*why;
	int			 rv = CLI_FAIL;

	if (argc != 2 || !valid_id(argv[1], &why)) {
		fprintf(stderr, "usage: livemail status MESSAGE-ID\n");
		return CLI_USAGE;
	}
	if ((s = cmd_store_open(cli)) == NULL)
		return CLI_FAIL;
	if ((m = malloc(sizeof(*m))) == NULL)
		goto out;
	if (store_message_get(s, argv[1], m) != 0) {
		fprintf(stderr, "livemail: %s: no such message\n", argv[1]);
		rv = CLI_USAGE;
	} else {
		printf("%s %d %s/m/%s", states[m->state], m->progress,
		    cli->conf.base_url, m->token);
		if (m->state == STORE_MSG_FAILED)
			printf(" reason=\"%s\"", m->reason);
		store_delivery_list(s, m->id, cmd_status_dlv, NULL);
		printf("\n");
		rv = CLI_OK;
	}
	free(m);
out:
	store_close(s);
	return rv;
}
