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
 * What the commands share beyond their flags (cli/cli.h): FFmpeg's log
 * routed through core/log.c, a voice checked against espeak-ng's list.
 */

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include <libavutil/log.h>

#include "cli.h"
#include "log.h"
#include "speech.h"

static int	cli_av_level = AV_LOG_QUIET;

/*
 * swscale's "deprecated pixel format used, make sure you did set range
 * correctly" is said for every JPEG (yuvj420p, the range set): noise.
 */
static void
cli_av_callback(void *avcl, int level, const char *fmt, va_list ap)
{
	char	buf[512];
	size_t	len;

	(void)avcl;
	if (level > cli_av_level)
		return;
	vsnprintf(buf, sizeof(buf), fmt, ap);
	len = strlen(buf);
	while (len > 0 && (buf[len - 1] == '\n' || buf[len - 1] == '\r'))
		buf[--len] = '\0';
	if (len == 0 || strstr(buf, "deprecated pixel format") != NULL)
		return;
	log_log(level <= AV_LOG_WARNING ? LOG_LEVEL_WARN : LOG_LEVEL_DEBUG,
	    "ffmpeg: %s", buf);
}

void
cli_av_log(int level)
{
	cli_av_level = level;
	av_log_set_level(level);
	av_log_set_callback(cli_av_callback);
}

int
cli_voice(const char *voice)
{
	char	err[1024];
	int	known;

	if (speech_init(voice, err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: --voice %s: %s\n", voice, err);
		return -1;
	}
	if ((known = speech_voice_known(voice)) != 1) {
		fprintf(stderr, "livemail: --voice %s: %s\n", voice, known == 0 ?
		    "unknown voice (see espeak-ng --voices)" :
		    "espeak-ng lists no voices");
		return -1;
	}
	return 0;
}
