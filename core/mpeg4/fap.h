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
 * MPEG-4 facial animation parameters (ISO/IEC 14496-2 Annex C): one
 * frame of the 68 FAPs, and the ASCII .fap stream format.
 */

#ifndef LM_FAP_H
#define LM_FAP_H

#include <stddef.h>
#include <stdint.h>

#define FAP_COUNT	68	/* FAPs are numbered 1..68 */
#define FAP_VISEMES	15	/* viseme_select 0 (none) .. 14 */
#define FAP_EXPRESSIONS	7	/* expression_select 0 (neutral) .. 6 */

/* FAP 1 (viseme): the 4 values of the standard, in file order. */
struct fap_viseme {
	int	select1;	/* 0..14 */
	int	select2;	/* 0..14 */
	int	blend;		/* 0..63: weight of select1 is blend/63 */
	int	def;		/* 0 or 1 */
};

/* FAP 2 (expression): the 6 values of the standard, in file order. */
struct fap_expression {
	/* 0..6: neutral joy sadness anger fear disgust surprise */
	int	select1;
	int	intensity1;	/* 0..63 */
	int	select2;
	int	intensity2;
	int	init_face;	/* 0 or 1 */
	int	def;		/* 0 or 1 */
};

struct fap_frame {
	uint8_t			set[FAP_COUNT + 1];	/* [1..68] */
	int32_t			value[FAP_COUNT + 1];	/* [3..68], FAPU */
	struct fap_viseme	viseme;			/* when set[1] */
	struct fap_expression	expression;		/* when set[2] */
};

/* FAP numbers, ISO/IEC 14496-2 Table C-1. */
enum fap_id {
	FAP_VISEME = 1, FAP_EXPRESSION, FAP_OPEN_JAW, FAP_LOWER_T_MIDLIP,
	FAP_RAISE_B_MIDLIP, FAP_STRETCH_L_CORNERLIP, FAP_STRETCH_R_CORNERLIP,
	FAP_LOWER_T_LIP_LM, FAP_LOWER_T_LIP_RM, FAP_RAISE_B_LIP_LM,
	FAP_RAISE_B_LIP_RM, FAP_RAISE_L_CORNERLIP, FAP_RAISE_R_CORNERLIP,
	FAP_THRUST_JAW, FAP_SHIFT_JAW, FAP_PUSH_B_LIP, FAP_PUSH_T_LIP,
	FAP_DEPRESS_CHIN, FAP_CLOSE_T_L_EYELID, FAP_CLOSE_T_R_EYELID,
	FAP_CLOSE_B_L_EYELID, FAP_CLOSE_B_R_EYELID, FAP_YAW_L_EYEBALL,
	FAP_YAW_R_EYEBALL, FAP_PITCH_L_EYEBALL, FAP_PITCH_R_EYEBALL,
	FAP_THRUST_L_EYEBALL, FAP_THRUST_R_EYEBALL, FAP_DILATE_L_PUPIL,
	FAP_DILATE_R_PUPIL, FAP_RAISE_L_I_EYEBROW, FAP_RAISE_R_I_EYEBROW,
	FAP_RAISE_L_M_EYEBROW, FAP_RAISE_R_M_EYEBROW, FAP_RAISE_L_O_EYEBROW,
	FAP_RAISE_R_O_EYEBROW, FAP_SQUEEZE_L_EYEBROW, FAP_SQUEEZE_R_EYEBROW,
	FAP_PUFF_L_CHEEK, FAP_PUFF_R_CHEEK, FAP_LIFT_L_CHEEK, FAP_LIFT_R_CHEEK,
	FAP_SHIFT_TONGUE_TIP, FAP_RAISE_TONGUE_TIP, FAP_THRUST_TONGUE_TIP,
	FAP_RAISE_TONGUE, FAP_TONGUE_ROLL, FAP_HEAD_PITCH, FAP_HEAD_YAW,
	FAP_HEAD_ROLL, FAP_LOWER_T_MIDLIP_O, FAP_RAISE_B_MIDLIP_O,
	FAP_STRETCH_L_CORNERLIP_O, FAP_STRETCH_R_CORNERLIP_O,
	FAP_LOWER_T_LIP_LM_O, FAP_LOWER_T_LIP_RM_O, FAP_RAISE_B_LIP_LM_O,
	FAP_RAISE_B_LIP_RM_O, FAP_RAISE_L_CORNERLIP_O, FAP_RAISE_R_CORNERLIP_O,
	FAP_STRETCH_L_NOSE, FAP_STRETCH_R_NOSE, FAP_RAISE_NOSE, FAP_BEND_NOSE,
	FAP_RAISE_L_EAR, FAP_RAISE_R_EAR, FAP_PULL_L_EAR, FAP_PULL_R_EAR
};

/* expression_select values, ISO/IEC 14496-2 Table C-3. */
enum fap_expr {
	FAP_EXPR_NEUTRAL, FAP_EXPR_JOY, FAP_EXPR_SADNESS, FAP_EXPR_ANGER,
	FAP_EXPR_FEAR, FAP_EXPR_DISGUST, FAP_EXPR_SURPRISE
};

/* Largest viseme_blend and expression_intensity. */
#define FAP_BLEND_MAX		63

/* Facial animation parameter units (Table C-2); FAPU = distance / 1024. */
enum fap_unit {
	FAP_UNIT_NA,		/* FAP 1 and 2 */
	FAP_UNIT_MNS,		/* mouth-nose separation */
	FAP_UNIT_MW,		/* mouth width */
	FAP_UNIT_ENS,		/* eye-nose separation */
	FAP_UNIT_ES,		/* eye separation */
	FAP_UNIT_IRISD,		/* iris diameter */
	FAP_UNIT_AU		/* angle unit, 1e-5 rad */
};

/*
 * One row of Table C-1. The accepted range is min..max = -qmax..qmax
 * times step, where step is the quantisation step size and qmax the
 * largest magnitude of the I-frame quantised min/max: the largest value
 * an FBA bitstream carries at fap_quant 1. For the unidirectional FAPs
 * (Table C-1 gives only a positive bound) negative values are accepted
 * too: writers overshoot slightly (Xface writes open_jaw -6) and a
 * player clamps them at the neutral face.
 */
struct fap_def {
	int		 id;		/* 1..68 */
	const char	*name;		/* "open_jaw" */
	int		 unit;		/* FAP_UNIT_* */
	int		 bidir;		/* 1 bidirectional, 0 not */
	int		 group;		/* 1..10 */
	int		 step;		/* quantisation step size */
	int32_t		 min, max;	/* accepted values, FAPU */
};

/* The row of FAP id, or NULL when id is not 1..68. */
const struct fap_def	*fap_def(int id);
/* The FAP called name ("open_jaw"), or 0. */
int	fap_lookup(const char *name);
/* "MNS", "MW", ... for a FAP_UNIT_*. */
const char	*fap_unit_name(int unit);

/* All FAPs unset, all values 0. */
void	fap_frame_clear(struct fap_frame *f);
/*
 * Every set FAP within its range, FAP 1 and 2 fields within theirs;
 * else -1 and the first offender named in err.
 */
int	fap_frame_check(const struct fap_frame *f, char *err, size_t errlen);
/* Number of values a data line carries for the FAPs set in f. */
size_t	fap_frame_nvalues(const struct fap_frame *f);

/*
 * The MPEG-4 ASCII FAP stream (.fap, see livemail-fap(5)):
 *
 *	# comment lines anywhere
 *	2.1 <name> <fps> <nframes>
 *	<mask: 68 values 0 or 1>		once per frame
 *	<frame number from 0> <value per set FAP; FAP 1 takes 4, FAP 2 6>
 *
 * Lines end in LF or CRLF. Values are FAPU integers; a fraction is
 * rounded (Xface writes floats). A mask may also be one word of 68
 * digits.
 */
#define FAP_FILE_VERSION	"2.1"
#define FAP_FILE_MAX_FRAMES	100000
#define FAP_FILE_MAX_LINE	4096	/* bytes, without the line end */
#define FAP_FILE_NAME_MAX	256	/* bytes of the name and NUL */
#define FAP_FILE_MAX_FPS	1000
/* Slower cannot be written back exactly. */
#define FAP_FILE_MIN_FPS	0.01

struct fap_stream {
	char			 name[FAP_FILE_NAME_MAX];
	double			 fps;		/* > 0 */
	size_t			 nframes;
	struct fap_frame	*frames;	/* nframes, malloc'd */
};

/*
 * Allocates nframes cleared frames (1..FAP_FILE_MAX_FRAMES); name may be
 * NULL ("livemail"). -1 with a reason on bad arguments or no memory.
 */
int	fap_stream_init(struct fap_stream *fs, const char *name, double fps,
	    size_t nframes, char *err, size_t errlen);
void	fap_stream_free(struct fap_stream *fs);

/*
 * Parses a .fap stream from memory (no I/O). On success fills fs (free
 * with fap_stream_free()) and returns 0; else -1 with "line N: ..." in
 * err, naming the FAP for a value out of range, and fs left empty.
 * Refused: a bad header, a mask that is not 68 zeros and ones, a data
 * line whose frame number or count of values does not match, a value out
 * of range, more or fewer frames than the header says, NUL bytes, lines
 * over FAP_FILE_MAX_LINE.
 */
int	fap_file_parse(const void *buf, size_t len, struct fap_stream *fs,
	    char *err, size_t errlen);

/*
 * Writes fs as a .fap stream (LF line ends) into a malloc'd buffer
 * (*out, *outlen; free() it). -1 with a reason if a frame fails
 * fap_frame_check(), the name holds white space, or memory runs out.
 */
int	fap_file_write(const struct fap_stream *fs, char **out,
	    size_t *outlen, char *err, size_t errlen);

#endif
