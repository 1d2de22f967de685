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
 * The MPEG-4 feature point and FAP tables (ISO/IEC 14496-2 Annex C,
 * Figure C-1 and Table C-1), shared by the model, the adaptation and
 * the animation.
 */

#include <stdio.h>
#include <stdlib.h>

#include "fdp.h"

#define M	FDP_SIDE_MID
#define L	FDP_SIDE_LEFT
#define R	FDP_SIDE_RIGHT

/* Figure C-1; the mirror column pairs each left point with its right. */
static const struct fdp_point fdp_points[FDP_COUNT] = {
	{ 2, 1, "bottom of the chin", M, 1, 1 },
	{ 2, 2, "middle point of inner upper lip contour", M, 2, 1 },
	{ 2, 3, "middle point of inner lower lip contour", M, 3, 1 },
	{ 2, 4, "left corner of inner lip contour", L, 5, 1 },
	{ 2, 5, "right corner of inner lip contour", R, 4, 1 },
	{ 2, 6, "midpoint between 2.2 and 2.4 (inner upper lip)", L, 7, 1 },
	{ 2, 7, "midpoint between 2.2 and 2.5 (inner upper lip)", R, 6, 1 },
	{ 2, 8, "midpoint between 2.3 and 2.4 (inner lower lip)", L, 9, 1 },
	{ 2, 9, "midpoint between 2.3 and 2.5 (inner lower lip)", R, 8, 1 },
	{ 2, 10, "chin boss", M, 10, 1 },
	{ 2, 11, "chin left corner", L, 12, 1 },
	{ 2, 12, "chin right corner", R, 11, 1 },
	{ 2, 13, "left corner of jaw bone", L, 14, 1 },
	{ 2, 14, "right corner of jaw bone", R, 13, 1 },
	{ 3, 1, "center of upper inner left eyelid", L, 2, 1 },
	{ 3, 2, "center of upper inner right eyelid", R, 1, 1 },
	{ 3, 3, "center of lower inner left eyelid", L, 4, 1 },
	{ 3, 4, "center of lower inner right eyelid", R, 3, 1 },
	{ 3, 5, "center of the pupil of left eye", L, 6, 1 },
	{ 3, 6, "center of the pupil of right eye", R, 5, 1 },
	{ 3, 7, "left corner of left eye", L, 12, 1 },
	{ 3, 8, "left corner of right eye", R, 11, 1 },
	{ 3, 9, "center of lower outer left eyelid", L, 10, 1 },
	{ 3, 10, "center of lower outer right eyelid", R, 9, 1 },
	{ 3, 11, "right corner of left eye", L, 8, 1 },
	{ 3, 12, "right corner of right eye", R, 7, 1 },
	{ 3, 13, "center of upper outer left eyelid", L, 14, 1 },
	{ 3, 14, "center of upper outer right eyelid", R, 13, 1 },
	{ 4, 1, "right corner of left eyebrow", L, 2, 1 },
	{ 4, 2, "left corner of right eyebrow", R, 1, 1 },
	{ 4, 3, "uppermost point of the left eyebrow", L, 4, 1 },
	{ 4, 4, "uppermost point of the right eyebrow", R, 3, 1 },
	{ 4, 5, "left corner of left eyebrow", L, 6, 1 },
	{ 4, 6, "right corner of right eyebrow", R, 5, 1 },
	{ 5, 1, "center of the left cheek", L, 2, 1 },
	{ 5, 2, "center of the right cheek", R, 1, 1 },
	{ 5, 3, "left cheek bone", L, 4, 1 },
	{ 5, 4, "right cheek bone", R, 3, 1 },
	{ 6, 1, "tip of the tongue", M, 1, 0 },
	{ 6, 2, "center of the tongue body", M, 2, 0 },
	{ 6, 3, "left border of the tongue", L, 4, 0 },
	{ 6, 4, "right border of the tongue", R, 3, 0 },
	{ 7, 1, "top of spine (center of head rotation)", M, 1, 0 },
	{ 8, 1, "middle point of outer upper lip contour", M, 1, 1 },
	{ 8, 2, "middle point of outer lower lip contour", M, 2, 1 },
	{ 8, 3, "left corner of outer lip contour", L, 4, 1 },
	{ 8, 4, "right corner of outer lip contour", R, 3, 1 },
	{ 8, 5, "midpoint between 8.3 and 8.1 (outer upper lip)", L, 6, 1 },
	{ 8, 6, "midpoint between 8.4 and 8.1 (outer upper lip)", R, 5, 1 },
	{ 8, 7, "midpoint between 8.3 and 8.2 (outer lower lip)", L, 8, 1 },
	{ 8, 8, "midpoint between 8.4 and 8.2 (outer lower lip)", R, 7, 1 },
	{ 8, 9, "right high point of Cupid's bow", R, 10, 1 },
	{ 8, 10, "left high point of Cupid's bow", L, 9, 1 },
	{ 9, 1, "left nostril border", L, 2, 1 },
	{ 9, 2, "right nostril border", R, 1, 1 },
	{ 9, 3, "nose tip", M, 3, 1 },
	{ 9, 4, "bottom right edge of nose", R, 5, 1 },
	{ 9, 5, "bottom left edge of nose", L, 4, 1 },
	{ 9, 6, "right upper edge of nose bone", R, 7, 1 },
	{ 9, 7, "left upper edge of nose bone", L, 6, 1 },
	{ 9, 8, "top of the upper teeth", M, 8, 1 },
	{ 9, 9, "bottom of the lower teeth", M, 9, 1 },
	{ 9, 10, "bottom of the upper teeth", M, 10, 1 },
	{ 9, 11, "top of the lower teeth", M, 11, 1 },
	{ 9, 12, "middle lower edge of nose bone", M, 12, 1 },
	{ 9, 13, "left lower edge of nose bone", L, 14, 1 },
	{ 9, 14, "right lower edge of nose bone", R, 13, 1 },
	{ 9, 15, "bottom middle edge of nose", M, 15, 1 },
	{ 10, 1, "top of left ear", L, 2, 1 },
	{ 10, 2, "top of right ear", R, 1, 1 },
	{ 10, 3, "back of left ear", L, 4, 1 },
	{ 10, 4, "back of right ear", R, 3, 1 },
	{ 10, 5, "bottom of left ear lobe", L, 6, 1 },
	{ 10, 6, "bottom of right ear lobe", R, 5, 1 },
	{ 10, 7, "lower contact point between left lobe and face", L, 8, 1 },
	{ 10, 8, "lower contact point between right lobe and face", R, 7, 1 },
	{ 10, 9, "upper contact point between left ear and face", L, 10, 1 },
	{ 10, 10, "upper contact point between right ear and face", R, 9, 1 },
	{ 11, 1, "middle border between hair and forehead", M, 1, 1 },
	{ 11, 2, "right border between hair and forehead", R, 3, 1 },
	{ 11, 3, "left border between hair and forehead", L, 2, 1 },
	{ 11, 4, "top of skull", M, 4, 1 },
	{ 11, 5, "hair thickness over 11.4", M, 5, 1 },
	{ 11, 6, "back of skull", M, 6, 1 }
};

#define B	1
#define U	0

/* Table C-1: name, unit, uni/bidirectional, positive motion, FDP. */
static const struct fdp_fap fdp_faps[FDP_FAP_COUNT] = {
	{ "viseme", FDP_UNIT_NONE, U, "", 0, 0 },
	{ "expression", FDP_UNIT_NONE, U, "", 0, 0 },
	{ "open_jaw", FDP_UNIT_MNS, U, "down", 2, 1 },
	{ "lower_t_midlip", FDP_UNIT_MNS, B, "down", 2, 2 },
	{ "raise_b_midlip", FDP_UNIT_MNS, B, "up", 2, 3 },
	{ "stretch_l_cornerlip", FDP_UNIT_MW, B, "left", 2, 4 },
	{ "stretch_r_cornerlip", FDP_UNIT_MW, B, "right", 2, 5 },
	{ "lower_t_lip_lm", FDP_UNIT_MNS, B, "down", 2, 6 },
	{ "lower_t_lip_rm", FDP_UNIT_MNS, B, "down", 2, 7 },
	{ "raise_b_lip_lm", FDP_UNIT_MNS, B, "up", 2, 8 },
	{ "raise_b_lip_rm", FDP_UNIT_MNS, B, "up", 2, 9 },
	{ "raise_l_cornerlip", FDP_UNIT_MNS, B, "up", 2, 4 },
	{ "raise_r_cornerlip", FDP_UNIT_MNS, B, "up", 2, 5 },
	{ "thrust_jaw", FDP_UNIT_MNS, U, "forward", 2, 1 },
	{ "shift_jaw", FDP_UNIT_MW, B, "right", 2, 1 },
	{ "push_b_lip", FDP_UNIT_MNS, B, "forward", 2, 3 },
	{ "push_t_lip", FDP_UNIT_MNS, B, "forward", 2, 2 },
	{ "depress_chin", FDP_UNIT_MNS, B, "up", 2, 10 },
	{ "close_t_l_eyelid", FDP_UNIT_IRISD, B, "down", 3, 1 },
	{ "close_t_r_eyelid", FDP_UNIT_IRISD, B, "down", 3, 2 },
	{ "close_b_l_eyelid", FDP_UNIT_IRISD, B, "up", 3, 3 },
	{ "close_b_r_eyelid", FDP_UNIT_IRISD, B, "up", 3, 4 },
	{ "yaw_l_eyeball", FDP_UNIT_AU, B, "left", 0, 0 },
	{ "yaw_r_eyeball", FDP_UNIT_AU, B, "left", 0, 0 },
	{ "pitch_l_eyeball", FDP_UNIT_AU, B, "down", 0, 0 },
	{ "pitch_r_eyeball", FDP_UNIT_AU, B, "down", 0, 0 },
	{ "thrust_l_eyeball", FDP_UNIT_ES, B, "forward", 0, 0 },
	{ "thrust_r_eyeball", FDP_UNIT_ES, B, "forward", 0, 0 },
	{ "dilate_l_pupil", FDP_UNIT_IRISD, B, "growing", 3, 5 },
	{ "dilate_r_pupil", FDP_UNIT_IRISD, B, "growing", 3, 6 },
	{ "raise_l_i_eyebrow", FDP_UNIT_ENS, B, "up", 4, 1 },
	{ "raise_r_i_eyebrow", FDP_UNIT_ENS, B, "up", 4, 2 },
	{ "raise_l_m_eyebrow", FDP_UNIT_ENS, B, "up", 4, 3 },
	{ "raise_r_m_eyebrow", FDP_UNIT_ENS, B, "up", 4, 4 },
	{ "raise_l_o_eyebrow", FDP_UNIT_ENS, B, "up", 4, 5 },
	{ "raise_r_o_eyebrow", FDP_UNIT_ENS, B, "up", 4, 6 },
	{ "squeeze_l_eyebrow", FDP_UNIT_ES, B, "right", 4, 1 },
	{ "squeeze_r_eyebrow", FDP_UNIT_ES, B, "left", 4, 2 },
	{ "puff_l_cheek", FDP_UNIT_ES, B, "left", 5, 1 },
	{ "puff_r_cheek", FDP_UNIT_ES, B, "right", 5, 2 },
	{ "lift_l_cheek", FDP_UNIT_ENS, U, "up", 5, 3 },
	{ "lift_r_cheek", FDP_UNIT_ENS, U, "up", 5, 4 },
	{ "shift_tongue_tip", FDP_UNIT_MW, B, "right", 6, 1 },
	{ "raise_tongue_tip", FDP_UNIT_MNS, B, "up", 6, 1 },
	{ "thrust_tongue_tip", FDP_UNIT_MW, B, "forward", 6, 1 },
	{ "raise_tongue", FDP_UNIT_MNS, B, "up", 6, 2 },
	{ "tongue_roll", FDP_UNIT_AU, U, "concave upward", 6, 3 },
	{ "head_pitch", FDP_UNIT_AU, B, "down", 7, 1 },
	{ "head_yaw", FDP_UNIT_AU, B, "left", 7, 1 },
	{ "head_roll", FDP_UNIT_AU, B, "right", 7, 1 },
	{ "lower_t_midlip_o", FDP_UNIT_MNS, B, "down", 8, 1 },
	{ "raise_b_midlip_o", FDP_UNIT_MNS, B, "up", 8, 2 },
	{ "stretch_l_cornerlip_o", FDP_UNIT_MW, B, "left", 8, 3 },
	{ "stretch_r_cornerlip_o", FDP_UNIT_MW, B, "right", 8, 4 },
	{ "lower_t_lip_lm_o", FDP_UNIT_MNS, B, "down", 8, 5 },
	{ "lower_t_lip_rm_o", FDP_UNIT_MNS, B, "down", 8, 6 },
	{ "raise_b_lip_lm_o", FDP_UNIT_MNS, B, "up", 8, 7 },
	{ "raise_b_lip_rm_o", FDP_UNIT_MNS, B, "up", 8, 8 },
	{ "raise_l_cornerlip_o", FDP_UNIT_MNS, B, "up", 8, 3 },
	{ "raise_r_cornerlip_o", FDP_UNIT_MNS, B, "up", 8, 4 },
	{ "stretch_l_nose", FDP_UNIT_ENS, B, "left", 9, 1 },
	{ "stretch_r_nose", FDP_UNIT_ENS, B, "right", 9, 2 },
	{ "raise_nose", FDP_UNIT_ENS, B, "up", 9, 3 },
	{ "bend_nose", FDP_UNIT_ENS, B, "right", 9, 3 },
	{ "raise_l_ear", FDP_UNIT_ENS, B, "up", 10, 1 },
	{ "raise_r_ear", FDP_UNIT_ENS, B, "up", 10, 2 },
	{ "pull_l_ear", FDP_UNIT_ENS, B, "left", 10, 3 },
	{ "pull_r_ear", FDP_UNIT_ENS, B, "right", 10, 4 }
};

static const char *fdp_unit_names[FDP_UNIT_COUNT] = {
	"none", "IRISD", "ES", "ENS", "MNS", "MW", "AU"
};

const struct fdp_point *
fdp_get(int i)
{
	if (i < 0 || i >= FDP_COUNT)
		return NULL;
	return &fdp_points[i];
}

int
fdp_find(int group, int index)
{
	int	i;

	for (i = 0; i < FDP_COUNT; i++)
		if (fdp_points[i].group == group &&
		    fdp_points[i].index == index)
			return i;
	return -1;
}

int
fdp_parse(const char *s, size_t len)
{
	int	 part[2] = { 0, 0 }, k = 0, digits = 0;
	size_t	 i;

	if (len == 0 || len > 5)
		return -1;
	for (i = 0; i < len; i++) {
		if (s[i] == '.' && k == 0 && digits > 0) {
			k = 1;
			digits = 0;
		} else if (s[i] >= '0' && s[i] <= '9' && digits < 2) {
			/* No leading zeros: "02.1" is not a name. */
			if (digits == 1 && part[k] == 0)
				return -1;
			part[k] = part[k] * 10 + (s[i] - '0');
			digits++;
		} else
			return -1;
	}
	if (k != 1 || digits == 0)
		return -1;
	return fdp_find(part[0], part[1]);
}

int
fdp_mirror(int i)
{
	if (i < 0 || i >= FDP_COUNT)
		return -1;
	return fdp_find(fdp_points[i].group, fdp_points[i].mirror_index);
}

const char *
fdp_label(int i, char *buf, size_t len)
{
	if (i < 0 || i >= FDP_COUNT)
		snprintf(buf, len, "?");
	else
		snprintf(buf, len, "%d.%d", fdp_points[i].group,
		    fdp_points[i].index);
	return buf;
}

const struct fdp_fap *
fdp_fap_get(int n)
{
	if (n < 1 || n > FDP_FAP_COUNT)
		return NULL;
	return &fdp_faps[n - 1];
}

const char *
fdp_unit_name(enum fdp_unit u)
{
	if ((int)u < 0 || u >= FDP_UNIT_COUNT)
		return "?";
	return fdp_unit_names[u];
}
