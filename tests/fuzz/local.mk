# tests/fuzz/: one libFuzzer target per parser: tests/fuzz/fuzz_NAME.c,
# its seed corpus in tests/fuzz/corpus/NAME and dictionary NAME.dict.
# With --enable-fuzzing they link libFuzzer; otherwise a small main()
# replays the corpus in `make check` (replay.sh). To add one: append
# NAME to FUZZ_TARGETS and add its lines below.
FUZZ_TARGETS = conf wbmp wav photo_probe exif mask photo fap linep model gsm smpp accept multipart kannel mm7 wsp outmsg smscmd smtp nudge
if FUZZING
FUZZ_MAIN =
FUZZ_LINK = $(FUZZ_LDFLAGS)
else
FUZZ_MAIN = tests/fuzz/standalone.c
FUZZ_LINK =
endif
AM_TESTS_ENVIRONMENT += FUZZ_TARGETS='$(FUZZ_TARGETS)'; export FUZZ_TARGETS;

# Fuzz targets (tests/fuzz/fuzz_NAME.c, corpus in tests/fuzz/corpus/NAME,
# dictionary tests/fuzz/NAME.dict). With --enable-fuzzing they link
# libFuzzer; otherwise a small main() replays the corpus in `make check`.
# To add one: append NAME to FUZZ_TARGETS and add the three lines below.
EXTRA_DIST += tests/fuzz/corpus tests/fuzz/replay.sh tests/fuzz/standalone.c

check_PROGRAMS += tests/fuzz/fuzz_conf
tests_fuzz_fuzz_conf_SOURCES = tests/fuzz/fuzz_conf.c $(FUZZ_MAIN)
tests_fuzz_fuzz_conf_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/conf.dict

TESTS += tests/fuzz/replay.sh

check_PROGRAMS += tests/fuzz/fuzz_wbmp
tests_fuzz_fuzz_wbmp_SOURCES = tests/fuzz/fuzz_wbmp.c $(FUZZ_MAIN)
tests_fuzz_fuzz_wbmp_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/wbmp.dict

check_PROGRAMS += tests/fuzz/fuzz_wav
tests_fuzz_fuzz_wav_SOURCES = tests/fuzz/fuzz_wav.c $(FUZZ_MAIN)
tests_fuzz_fuzz_wav_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/wav.dict

check_PROGRAMS += tests/fuzz/fuzz_photo_probe tests/fuzz/fuzz_exif \
	tests/fuzz/fuzz_mask tests/fuzz/fuzz_photo
tests_fuzz_fuzz_photo_probe_SOURCES = tests/fuzz/fuzz_photo_probe.c \
	$(FUZZ_MAIN)
tests_fuzz_fuzz_photo_probe_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
tests_fuzz_fuzz_exif_SOURCES = tests/fuzz/fuzz_exif.c $(FUZZ_MAIN)
tests_fuzz_fuzz_exif_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
tests_fuzz_fuzz_mask_SOURCES = tests/fuzz/fuzz_mask.c $(FUZZ_MAIN)
tests_fuzz_fuzz_mask_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
tests_fuzz_fuzz_photo_SOURCES = tests/fuzz/fuzz_photo.c $(FUZZ_MAIN)
tests_fuzz_fuzz_photo_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/photo_probe.dict tests/fuzz/exif.dict \
	tests/fuzz/mask.dict tests/fuzz/photo.dict

# Speech and animation (core/mpeg4/fap.c, viseme.c, speech.c, anim.c). t_speech
# and t_anim run the real espeak-ng; t_anim compares with `espeak-ng -x`.
check_PROGRAMS += tests/fuzz/fuzz_fap
tests_fuzz_fuzz_fap_SOURCES = tests/fuzz/fuzz_fap.c $(FUZZ_MAIN)
tests_fuzz_fuzz_fap_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/fap.dict

check_PROGRAMS += tests/fuzz/fuzz_linep
tests_fuzz_fuzz_linep_SOURCES = tests/fuzz/fuzz_linep.c $(FUZZ_MAIN)
tests_fuzz_fuzz_linep_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/linep.dict

check_PROGRAMS += tests/fuzz/fuzz_model
tests_fuzz_fuzz_model_SOURCES = tests/fuzz/fuzz_model.c $(FUZZ_MAIN)
tests_fuzz_fuzz_model_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/model.dict

check_PROGRAMS += tests/fuzz/fuzz_gsm
tests_fuzz_fuzz_gsm_SOURCES = tests/fuzz/fuzz_gsm.c $(FUZZ_MAIN)
tests_fuzz_fuzz_gsm_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/gsm.dict

check_PROGRAMS += tests/fuzz/fuzz_smpp
tests_fuzz_fuzz_smpp_SOURCES = tests/fuzz/fuzz_smpp.c $(FUZZ_MAIN)
tests_fuzz_fuzz_smpp_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/smpp.dict

check_PROGRAMS += tests/fuzz/fuzz_accept
tests_fuzz_fuzz_accept_SOURCES = tests/fuzz/fuzz_accept.c $(FUZZ_MAIN)
tests_fuzz_fuzz_accept_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/accept.dict

# The web's photo upload: multipart/form-data (core/base/multipart).
# Character creation, deleting and the long poll against the real wapd;
# the whole web client in headless Chromium with wapd and renderd.
check_PROGRAMS += tests/fuzz/fuzz_multipart
tests_fuzz_fuzz_multipart_SOURCES = tests/fuzz/fuzz_multipart.c $(FUZZ_MAIN)
tests_fuzz_fuzz_multipart_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/multipart.dict

check_PROGRAMS += tests/fuzz/fuzz_kannel
tests_fuzz_fuzz_kannel_SOURCES = tests/fuzz/fuzz_kannel.c $(FUZZ_MAIN)
tests_fuzz_fuzz_kannel_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/kannel.dict

check_PROGRAMS += tests/fuzz/fuzz_mm7
tests_fuzz_fuzz_mm7_SOURCES = tests/fuzz/fuzz_mm7.c $(FUZZ_MAIN)
tests_fuzz_fuzz_mm7_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/mm7.dict

check_PROGRAMS += tests/fuzz/fuzz_wsp
tests_fuzz_fuzz_wsp_SOURCES = tests/fuzz/fuzz_wsp.c $(FUZZ_MAIN)
tests_fuzz_fuzz_wsp_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/wsp.dict

# The carrier's I/O-free parts: channels, link SMS, backoff, charging.
check_PROGRAMS += tests/fuzz/fuzz_outmsg
tests_fuzz_fuzz_outmsg_SOURCES = tests/fuzz/fuzz_outmsg.c $(FUZZ_MAIN)
tests_fuzz_fuzz_outmsg_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/outmsg.dict

check_PROGRAMS += tests/fuzz/fuzz_smscmd
tests_fuzz_fuzz_smscmd_SOURCES = tests/fuzz/fuzz_smscmd.c $(FUZZ_MAIN)
tests_fuzz_fuzz_smscmd_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/smscmd.dict

check_PROGRAMS += tests/fuzz/fuzz_nudge
tests_fuzz_fuzz_nudge_SOURCES = tests/fuzz/fuzz_nudge.c $(FUZZ_MAIN)
tests_fuzz_fuzz_nudge_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/nudge.dict

# E-mail delivery (core/msg/mail.c, gateway/smtp.c).
# The e-mail to Debian's aiosmtpd: relay down and back, 550, timeout, HELO.
check_PROGRAMS += tests/fuzz/fuzz_smtp
tests_fuzz_fuzz_smtp_SOURCES = tests/fuzz/fuzz_smtp.c $(FUZZ_MAIN)
tests_fuzz_fuzz_smtp_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/smtp.dict

# core/base/url.c, the one URL parser of the carrier and mail URLs.
FUZZ_TARGETS += url
check_PROGRAMS += tests/fuzz/fuzz_url
tests_fuzz_fuzz_url_SOURCES = tests/fuzz/fuzz_url.c $(FUZZ_MAIN)
tests_fuzz_fuzz_url_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/url.dict

# carrier-allow lists (core/base/allow.c).
FUZZ_TARGETS += allow
check_PROGRAMS += tests/fuzz/fuzz_allow
tests_fuzz_fuzz_allow_SOURCES = tests/fuzz/fuzz_allow.c $(FUZZ_MAIN)
tests_fuzz_fuzz_allow_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/allow.dict

FUZZ_TARGETS += fba
check_PROGRAMS += tests/fuzz/fuzz_fba
tests_fuzz_fuzz_fba_SOURCES = tests/fuzz/fuzz_fba.c $(FUZZ_MAIN)
tests_fuzz_fuzz_fba_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/fba.dict
