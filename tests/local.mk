# tests/: unit (tests/unit), golden and integration (tests/integ), fuzz.
# Every test speaks TAP, so each case counts in the summary.
TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
AM_TESTS_ENVIRONMENT = \
	top_srcdir='$(abs_top_srcdir)'; export top_srcdir; \
	top_builddir='$(abs_top_builddir)'; export top_builddir; \
	LM_DATADIR='$(abs_top_srcdir)/data'; export LM_DATADIR;

TEST_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS) -I$(top_srcdir)/tests/unit
EXTRA_DIST += tests/unit/tap.h build-aux/tap-driver.sh

check_PROGRAMS += tests/unit/t_conf
tests_unit_t_conf_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_conf_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_conf

check_PROGRAMS += tests/unit/t_pipeline
tests_unit_t_pipeline_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_pipeline_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_pipeline

check_PROGRAMS += tests/unit/t_raster tests/unit/t_face_render
tests_unit_t_raster_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_raster_LDADD = $(LM_LIBS)
tests_unit_t_face_render_SOURCES = tests/unit/t_face_render.c \
	tests/unit/synth_face.h
tests_unit_t_face_render_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_face_render_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_raster tests/unit/t_face_render

# Fuzz targets (tests/fuzz/fuzz_NAME.c, corpus in tests/fuzz/corpus/NAME,
# dictionary tests/fuzz/NAME.dict). With --enable-fuzzing they link
# libFuzzer; otherwise a small main() replays the corpus in `make check`.
# To add one: append NAME to FUZZ_TARGETS and add the three lines below.
FUZZ_TARGETS = conf wbmp wav photo_probe exif mask photo fap
if FUZZING
FUZZ_MAIN =
FUZZ_LINK = $(FUZZ_LDFLAGS)
else
FUZZ_MAIN = tests/fuzz/standalone.c
FUZZ_LINK =
endif
FUZZ_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS)
EXTRA_DIST += tests/fuzz/corpus tests/fuzz/replay.sh tests/fuzz/standalone.c

check_PROGRAMS += tests/fuzz/fuzz_conf
tests_fuzz_fuzz_conf_SOURCES = tests/fuzz/fuzz_conf.c $(FUZZ_MAIN)
tests_fuzz_fuzz_conf_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_conf_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_conf_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/conf.dict

TESTS += tests/fuzz/replay.sh
AM_TESTS_ENVIRONMENT += FUZZ_TARGETS='$(FUZZ_TARGETS)'; export FUZZ_TARGETS;

check_PROGRAMS += tests/unit/t_store
tests_unit_t_store_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_store_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_store

check_PROGRAMS += tests/unit/t_store_crash
tests_unit_t_store_crash_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_store_crash_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_store_crash

# The carrier tables of migration 6 and store_tx_*() (core/store.c).
check_PROGRAMS += tests/unit/t_store_carrier
tests_unit_t_store_carrier_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_store_carrier_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_store_carrier

TESTS += tests/integ/man_lint.sh
EXTRA_DIST += tests/integ/man_lint.sh

TESTS += tests/integ/cli.sh
EXTRA_DIST += tests/integ/lib.sh tests/integ/cli.sh
TESTS += tests/integ/daemons.sh
EXTRA_DIST += tests/integ/daemons.sh

# Writers: VRML97, glTF 2.0, PNG, WBMP (core/vrml, gltf, png, wbmp, wbuf).
EXTRA_DIST += tests/unit/testmesh.h
check_PROGRAMS += tests/unit/t_wbuf tests/unit/t_vrml tests/unit/t_gltf \
	tests/unit/t_png tests/unit/t_wbmp
tests_unit_t_wbuf_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_wbuf_LDADD = $(LM_LIBS)
tests_unit_t_vrml_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_vrml_LDADD = $(LM_LIBS)
tests_unit_t_gltf_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_gltf_LDADD = $(LM_LIBS)
tests_unit_t_png_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_png_LDADD = $(LM_LIBS)
tests_unit_t_wbmp_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_wbmp_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_wbuf tests/unit/t_vrml tests/unit/t_gltf \
	tests/unit/t_png tests/unit/t_wbmp

check_PROGRAMS += tests/fuzz/fuzz_wbmp
tests_fuzz_fuzz_wbmp_SOURCES = tests/fuzz/fuzz_wbmp.c $(FUZZ_MAIN)
tests_fuzz_fuzz_wbmp_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_wbmp_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_wbmp_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/wbmp.dict

# Integration: real readers of what the writers produce. mkmesh and
# mkstill write the files; the scripts run tovrmlx3d (view3dscene), the
# Khronos glTF validator (npm, tests/package.json) and ImageMagick.
check_PROGRAMS += tests/unit/mkmesh tests/unit/mkstill
tests_unit_mkmesh_CFLAGS = $(TEST_CFLAGS)
tests_unit_mkmesh_LDADD = $(LM_LIBS)
tests_unit_mkstill_CFLAGS = $(TEST_CFLAGS)
tests_unit_mkstill_LDADD = $(LM_LIBS)
TESTS += tests/integ/vrml_view3dscene.sh tests/integ/gltf_validator.sh \
	tests/integ/stills_imagemagick.sh
EXTRA_DIST += tests/integ/vrml_view3dscene.sh tests/integ/gltf_validator.sh \
	tests/integ/gltf-validate.mjs tests/integ/stills_imagemagick.sh \
	tests/package.json tests/package-lock.json

check_PROGRAMS += tests/unit/t_valid
tests_unit_t_valid_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_valid_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_valid

# Encoders (core/gif_enc.c, core/video_enc.c, core/wav.c): unit tests
# read back with giflib and libavformat; encoders_ffprobe.sh asks ffprobe
# about the files encode_sample writes.
check_PROGRAMS += tests/unit/t_gif_enc tests/unit/t_video_enc \
	tests/unit/t_wav
tests_unit_t_gif_enc_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_gif_enc_LDADD = $(LM_LIBS)
tests_unit_t_video_enc_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_video_enc_LDADD = $(LM_LIBS)
tests_unit_t_wav_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_wav_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_gif_enc tests/unit/t_video_enc \
	tests/unit/t_wav
EXTRA_DIST += tests/unit/media_synth.h

check_PROGRAMS += tests/integ/encode_sample
tests_integ_encode_sample_CFLAGS = $(TEST_CFLAGS)
tests_integ_encode_sample_LDADD = $(LM_LIBS)
TESTS += tests/integ/encoders_ffprobe.sh
EXTRA_DIST += tests/integ/encoders_ffprobe.sh

check_PROGRAMS += tests/fuzz/fuzz_wav
tests_fuzz_fuzz_wav_SOURCES = tests/fuzz/fuzz_wav.c $(FUZZ_MAIN)
tests_fuzz_fuzz_wav_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_wav_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_wav_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/wav.dict

# Photos and masks (core/photo_probe, exif, photo, mask, mask_detect):
# test photos in tests/data/photo (make-photos.sh made them).
check_PROGRAMS += tests/unit/t_exif tests/unit/t_photo tests/unit/t_mask
tests_unit_t_exif_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_exif_LDADD = $(LM_LIBS)
tests_unit_t_photo_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_photo_LDADD = $(LM_LIBS)
tests_unit_t_mask_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_mask_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_exif tests/unit/t_photo tests/unit/t_mask
EXTRA_DIST += tests/data/photo

check_PROGRAMS += tests/fuzz/fuzz_photo_probe tests/fuzz/fuzz_exif \
	tests/fuzz/fuzz_mask tests/fuzz/fuzz_photo
tests_fuzz_fuzz_photo_probe_SOURCES = tests/fuzz/fuzz_photo_probe.c \
	$(FUZZ_MAIN)
tests_fuzz_fuzz_photo_probe_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_photo_probe_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_photo_probe_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
tests_fuzz_fuzz_exif_SOURCES = tests/fuzz/fuzz_exif.c $(FUZZ_MAIN)
tests_fuzz_fuzz_exif_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_exif_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_exif_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
tests_fuzz_fuzz_mask_SOURCES = tests/fuzz/fuzz_mask.c $(FUZZ_MAIN)
tests_fuzz_fuzz_mask_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_mask_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_mask_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
tests_fuzz_fuzz_photo_SOURCES = tests/fuzz/fuzz_photo.c $(FUZZ_MAIN)
tests_fuzz_fuzz_photo_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_photo_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_photo_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/photo_probe.dict tests/fuzz/exif.dict \
	tests/fuzz/mask.dict tests/fuzz/photo.dict

# Speech and animation (core/fap.c, viseme.c, speech.c, anim.c). t_speech
# and t_anim run the real espeak-ng; t_anim compares with `espeak-ng -x`.
check_PROGRAMS += tests/unit/t_fap tests/unit/t_viseme tests/unit/t_speech \
	tests/unit/t_anim
tests_unit_t_fap_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_fap_LDADD = $(LM_LIBS)
tests_unit_t_viseme_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_viseme_LDADD = $(LM_LIBS)
tests_unit_t_speech_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_speech_LDADD = $(LM_LIBS)
tests_unit_t_anim_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_anim_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_fap tests/unit/t_viseme tests/unit/t_speech \
	tests/unit/t_anim
EXTRA_DIST += tests/data/fap/hand.fap
check_PROGRAMS += tests/fuzz/fuzz_fap
tests_fuzz_fuzz_fap_SOURCES = tests/fuzz/fuzz_fap.c $(FUZZ_MAIN)
tests_fuzz_fuzz_fap_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_fap_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_fap_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/fap.dict

# Line protocol (gateway/linep, ratelimit; core/notify; store login
# tokens): unit tests, the fuzz target, and the integration tests that
# drive the real livemail-gateway over TCP and HTTP; linep_helper plays
# the renderer through the store API.
check_PROGRAMS += tests/unit/t_linep tests/unit/t_ratelimit \
	tests/unit/t_notify tests/unit/t_store_login
tests_unit_t_linep_SOURCES = tests/unit/t_linep.c gateway/linep.c
tests_unit_t_linep_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_linep_LDADD = $(LM_LIBS)
tests_unit_t_ratelimit_SOURCES = tests/unit/t_ratelimit.c \
	gateway/ratelimit.c
tests_unit_t_ratelimit_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_ratelimit_LDADD = $(LM_LIBS)
tests_unit_t_notify_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_notify_LDADD = $(LM_LIBS)
tests_unit_t_store_login_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_store_login_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_linep tests/unit/t_ratelimit tests/unit/t_notify \
	tests/unit/t_store_login

FUZZ_TARGETS += linep
check_PROGRAMS += tests/fuzz/fuzz_linep
tests_fuzz_fuzz_linep_SOURCES = tests/fuzz/fuzz_linep.c gateway/linep.c \
	$(FUZZ_MAIN)
tests_fuzz_fuzz_linep_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_linep_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_linep_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/linep.dict

check_PROGRAMS += tests/integ/linep_helper
tests_integ_linep_helper_CFLAGS = $(TEST_CFLAGS)
tests_integ_linep_helper_LDADD = $(LM_LIBS)
TESTS += tests/integ/linep_tcp.sh tests/integ/linep_http.sh \
	tests/integ/linep_load.sh tests/integ/linep_render.sh
EXTRA_DIST += tests/integ/linep_tcp.sh tests/integ/linep_http.sh \
	tests/integ/linep_load.sh tests/integ/linep_render.sh \
	tests/integ/linep_lib.py tests/integ/linep_tcp.py \
	tests/integ/linep_http.py tests/integ/linep_load.py \
	tests/integ/linep_render.py

# Face model and adaptation (core/face_model.c, core/face_adapt.c).
check_PROGRAMS += tests/unit/t_face_model tests/unit/t_face_adapt
tests_unit_t_face_model_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_face_model_LDADD = $(LM_LIBS)
tests_unit_t_face_adapt_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_face_adapt_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_face_model tests/unit/t_face_adapt \
	tests/unit/t_headgen.sh
EXTRA_DIST += tests/unit/t_headgen.sh

FUZZ_TARGETS += model
check_PROGRAMS += tests/fuzz/fuzz_model
tests_fuzz_fuzz_model_SOURCES = tests/fuzz/fuzz_model.c $(FUZZ_MAIN)
tests_fuzz_fuzz_model_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_model_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_model_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/model.dict

# Carrier links (gateway/libcarrier.a: SMPP PDUs and session, Kannel).
check_PROGRAMS += tests/unit/t_smpp_pdu
tests_unit_t_smpp_pdu_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/gateway
tests_unit_t_smpp_pdu_LDADD = $(CARRIER_LIBS)
TESTS += tests/unit/t_smpp_pdu

check_PROGRAMS += tests/unit/t_gsm
tests_unit_t_gsm_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_gsm_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_gsm

FUZZ_TARGETS += gsm
check_PROGRAMS += tests/fuzz/fuzz_gsm
tests_fuzz_fuzz_gsm_SOURCES = tests/fuzz/fuzz_gsm.c $(FUZZ_MAIN)
tests_fuzz_fuzz_gsm_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_gsm_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_gsm_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/gsm.dict

# The media pipeline end to end: say, play, render (tests/integ/say.sh),
# with lip sync measured from the rendered pixels (tests/integ/lipsync).
check_PROGRAMS += tests/integ/lipsync
tests_integ_lipsync_CFLAGS = $(TEST_CFLAGS)
tests_integ_lipsync_LDADD = $(LM_LIBS)
TESTS += tests/integ/say.sh
EXTRA_DIST += tests/integ/say.sh

check_PROGRAMS += tests/unit/t_smpp
tests_unit_t_smpp_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/gateway
tests_unit_t_smpp_LDADD = $(CARRIER_LIBS)
TESTS += tests/unit/t_smpp

FUZZ_TARGETS += smpp
check_PROGRAMS += tests/fuzz/fuzz_smpp
tests_fuzz_fuzz_smpp_SOURCES = tests/fuzz/fuzz_smpp.c $(FUZZ_MAIN)
tests_fuzz_fuzz_smpp_CFLAGS = $(FUZZ_CFLAGS) -I$(top_srcdir)/gateway
tests_fuzz_fuzz_smpp_LDADD = $(CARRIER_LIBS)
tests_fuzz_fuzz_smpp_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/smpp.dict

# livemail-wapd: negotiation and views (core), its cache and limits, the
# golden pages of every markup (tests/golden/wapd/*.ref, checked by
# Kannel's WML compiler, libwbxml and the XHTML Basic 1.1 DTD), HTTP
# against the real daemon, and a WML fetch through Kannel's WAP stack.
AM_TESTS_ENVIRONMENT += LIVEMAIL_WML_DIR='$(abs_top_srcdir)/wml'; \
	export LIVEMAIL_WML_DIR;
check_PROGRAMS += tests/unit/t_negotiate tests/unit/t_view tests/unit/t_wapd \
	tests/unit/t_store_wapd
tests_unit_t_store_wapd_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_store_wapd_LDADD = $(LM_LIBS)
tests_unit_t_negotiate_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_negotiate_LDADD = $(LM_LIBS)
tests_unit_t_view_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_view_LDADD = $(LM_LIBS)
tests_unit_t_wapd_SOURCES = tests/unit/t_wapd.c wapd/pcache.c wapd/limit.c
tests_unit_t_wapd_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_wapd_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_negotiate tests/unit/t_view tests/unit/t_wapd \
	tests/unit/t_store_wapd

FUZZ_TARGETS += accept
check_PROGRAMS += tests/fuzz/fuzz_accept
tests_fuzz_fuzz_accept_SOURCES = tests/fuzz/fuzz_accept.c $(FUZZ_MAIN)
tests_fuzz_fuzz_accept_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_accept_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_accept_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/accept.dict

# The web's photo upload: multipart/form-data (core/multipart).
check_PROGRAMS += tests/unit/t_multipart
tests_unit_t_multipart_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_multipart_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_multipart
FUZZ_TARGETS += multipart
check_PROGRAMS += tests/fuzz/fuzz_multipart
tests_fuzz_fuzz_multipart_SOURCES = tests/fuzz/fuzz_multipart.c $(FUZZ_MAIN)
tests_fuzz_fuzz_multipart_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_multipart_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_multipart_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/multipart.dict
# Character creation, deleting and the long poll against the real wapd;
# the whole web client in headless Chromium with wapd and renderd.
TESTS += tests/integ/wapd_create.sh tests/integ/web_chromium.sh
EXTRA_DIST += tests/integ/wapd_lib.py
EXTRA_DIST += tests/integ/wapd_create.sh tests/integ/wapd_create.py \
	tests/integ/web_chromium.sh tests/integ/web_chromium.mjs

check_PROGRAMS += tests/golden/wapd_pages
tests_golden_wapd_pages_SOURCES = tests/golden/wapd_pages.c wapd/page.c \
	wapd/wapd.h
tests_golden_wapd_pages_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/wapd
tests_golden_wapd_pages_LDADD = $(LM_LIBS)
TESTS += tests/golden/wapd.sh tests/integ/wapd_http.sh \
	tests/integ/wapd_kannel.sh
EXTRA_DIST += tests/golden/wapd.sh tests/golden/wapd tests/golden/wapd.py \
	tests/integ/wapd_http.sh tests/integ/wapd_http.py \
	tests/integ/wapd_kannel.sh

# The SMPP session against npm smpp as the SMSC.
check_PROGRAMS += tests/integ/smpp_esme
tests_integ_smpp_esme_SOURCES = tests/integ/smpp_esme.c \
	tests/integ/smsc_peer.h
tests_integ_smpp_esme_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/gateway
tests_integ_smpp_esme_LDADD = $(CARRIER_LIBS)
TESTS += tests/integ/smpp_npm.sh
EXTRA_DIST += tests/integ/smpp_npm.sh tests/integ/smsc.mjs
# The carrier wired into livemail-gateway (-S, -K, -M, the delivery
# queue) against real peers.
TESTS += tests/integ/gateway_smpp.sh tests/integ/gateway_kannel.sh \
	tests/integ/gateway_deliver.sh tests/integ/gateway_mm1.sh
EXTRA_DIST += tests/integ/gateway_smpp.sh tests/integ/gateway_smpp.py \
	tests/integ/gateway_kannel.sh tests/integ/gateway_deliver.sh \
	tests/integ/gateway_deliver.py tests/integ/gateway_mm1.sh \
	tests/integ/gateway_mm1.py tests/integ/tshark_lib.py \
	tests/integ/carrier_lib.py tests/integ/node_lib.sh
TESTS += tests/integ/renderd.sh
EXTRA_DIST += tests/integ/renderd.sh

# The face from real portraits (issue 3, acceptance): livemail adapt,
# render and mask on the astronaut and its variants, measured by
# adapt_measure; the files go through tovrmlx3d and gltf-validator.
check_PROGRAMS += tests/integ/adapt_measure
tests_integ_adapt_measure_CFLAGS = $(TEST_CFLAGS)
tests_integ_adapt_measure_LDADD = $(LM_LIBS)
TESTS += tests/integ/adapt.sh
EXTRA_DIST += tests/integ/adapt.sh tests/golden/adapt.ref

check_PROGRAMS += tests/unit/t_kannel
tests_unit_t_kannel_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/gateway
tests_unit_t_kannel_LDADD = $(CARRIER_LIBS)
TESTS += tests/unit/t_kannel

FUZZ_TARGETS += kannel
check_PROGRAMS += tests/fuzz/fuzz_kannel
tests_fuzz_fuzz_kannel_SOURCES = tests/fuzz/fuzz_kannel.c $(FUZZ_MAIN)
tests_fuzz_fuzz_kannel_CFLAGS = $(FUZZ_CFLAGS) -I$(top_srcdir)/gateway
tests_fuzz_fuzz_kannel_LDADD = $(CARRIER_LIBS)
tests_fuzz_fuzz_kannel_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/kannel.dict

# The Kannel hooks against Debian's Kannel (bearerbox, smsbox, fakesmsc).
check_PROGRAMS += tests/integ/kannel_hook
tests_integ_kannel_hook_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/gateway
tests_integ_kannel_hook_LDADD = $(CARRIER_LIBS)
TESTS += tests/integ/kannel_sms.sh
EXTRA_DIST += tests/integ/kannel_sms.sh tests/integ/kannel_lib.sh

# WAP Push SI and MMS PDUs (core/wsp.c, core/mms.c) through tshark's
# WSP and MMSE dissectors and libwbxml.
check_PROGRAMS += tests/integ/wap_sample
tests_integ_wap_sample_CFLAGS = $(TEST_CFLAGS)
tests_integ_wap_sample_LDADD = $(LM_LIBS)
TESTS += tests/integ/mms_tshark.sh
EXTRA_DIST += tests/integ/mms_tshark.sh
# wapd's GET /mms/TOKEN of a message renderd rendered, through tshark.
TESTS += tests/integ/wapd_mms.sh
EXTRA_DIST += tests/integ/wapd_mms.sh tests/integ/wapd_mms.py

check_PROGRAMS += tests/unit/t_wsp
tests_unit_t_wsp_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_wsp_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_wsp

# MM7 SubmitReq and its answer (core/mm7.c).
check_PROGRAMS += tests/unit/t_mm7
tests_unit_t_mm7_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_mm7_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_mm7

FUZZ_TARGETS += mm7
check_PROGRAMS += tests/fuzz/fuzz_mm7
tests_fuzz_fuzz_mm7_SOURCES = tests/fuzz/fuzz_mm7.c $(FUZZ_MAIN)
tests_fuzz_fuzz_mm7_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_mm7_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_mm7_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/mm7.dict

# Our SubmitReq with a real GIF and 3GP against a test MMSC (python3
# stdlib) that checks its SOAP and MIME structure and decodes the media.
check_PROGRAMS += tests/integ/mm7_sample
tests_integ_mm7_sample_CFLAGS = $(TEST_CFLAGS)
tests_integ_mm7_sample_LDADD = $(LM_LIBS)
TESTS += tests/integ/mm7_mmsc.sh
EXTRA_DIST += tests/integ/mm7_mmsc.sh tests/integ/mmsc.py

FUZZ_TARGETS += wsp
check_PROGRAMS += tests/fuzz/fuzz_wsp
tests_fuzz_fuzz_wsp_SOURCES = tests/fuzz/fuzz_wsp.c $(FUZZ_MAIN)
tests_fuzz_fuzz_wsp_CFLAGS = $(FUZZ_CFLAGS)
tests_fuzz_fuzz_wsp_LDADD = $(LM_LIBS)
tests_fuzz_fuzz_wsp_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/wsp.dict

# The carrier's I/O-free parts: channels, link SMS, backoff, charging.
check_PROGRAMS += tests/unit/t_carrier
tests_unit_t_carrier_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/gateway
tests_unit_t_carrier_LDADD = $(CARRIER_LIBS)
TESTS += tests/unit/t_carrier
FUZZ_TARGETS += outmsg
check_PROGRAMS += tests/fuzz/fuzz_outmsg
tests_fuzz_fuzz_outmsg_SOURCES = tests/fuzz/fuzz_outmsg.c $(FUZZ_MAIN)
tests_fuzz_fuzz_outmsg_CFLAGS = $(FUZZ_CFLAGS) -I$(top_srcdir)/gateway
tests_fuzz_fuzz_outmsg_LDADD = $(CARRIER_LIBS)
tests_fuzz_fuzz_outmsg_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/outmsg.dict

# The SMS command language (gateway/smscmd.c, in libcarrier.a) over the
# line parser, which the library leaves to its user.
check_PROGRAMS += tests/unit/t_smscmd
tests_unit_t_smscmd_SOURCES = tests/unit/t_smscmd.c gateway/linep.c
tests_unit_t_smscmd_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/gateway
tests_unit_t_smscmd_LDADD = $(CARRIER_LIBS)
TESTS += tests/unit/t_smscmd

FUZZ_TARGETS += smscmd
check_PROGRAMS += tests/fuzz/fuzz_smscmd
tests_fuzz_fuzz_smscmd_SOURCES = tests/fuzz/fuzz_smscmd.c gateway/linep.c \
	$(FUZZ_MAIN)
tests_fuzz_fuzz_smscmd_CFLAGS = $(FUZZ_CFLAGS) -I$(top_srcdir)/gateway
tests_fuzz_fuzz_smscmd_LDADD = $(CARRIER_LIBS)
tests_fuzz_fuzz_smscmd_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/smscmd.dict

# E-mail delivery (core/mail.c, gateway/smtp.c).
check_PROGRAMS += tests/unit/t_mail
tests_unit_t_mail_CFLAGS = $(TEST_CFLAGS)
tests_unit_t_mail_LDADD = $(LM_LIBS)
TESTS += tests/unit/t_mail
check_PROGRAMS += tests/unit/t_smtp
tests_unit_t_smtp_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/gateway
tests_unit_t_smtp_LDADD = $(CARRIER_LIBS)
TESTS += tests/unit/t_smtp
FUZZ_TARGETS += smtp
check_PROGRAMS += tests/fuzz/fuzz_smtp
tests_fuzz_fuzz_smtp_SOURCES = tests/fuzz/fuzz_smtp.c $(FUZZ_MAIN)
tests_fuzz_fuzz_smtp_CFLAGS = $(FUZZ_CFLAGS) -I$(top_srcdir)/gateway
tests_fuzz_fuzz_smtp_LDADD = $(CARRIER_LIBS)
tests_fuzz_fuzz_smtp_LDFLAGS = $(AM_LDFLAGS) $(FUZZ_LINK)
EXTRA_DIST += tests/fuzz/smtp.dict
# The e-mail to Debian's aiosmtpd: relay down and back, 550, timeout, HELO.
check_PROGRAMS += tests/integ/smtp_send
tests_integ_smtp_send_CFLAGS = $(TEST_CFLAGS) -I$(top_srcdir)/gateway
tests_integ_smtp_send_LDADD = $(CARRIER_LIBS)
TESTS += tests/integ/smtp_aiosmtpd.sh
EXTRA_DIST += tests/integ/smtp_aiosmtpd.sh tests/integ/smtp_server.py \
	tests/integ/smtp_check.py
