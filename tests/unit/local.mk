# tests/unit/: a program per core module or parser, each speaking TAP.

check_PROGRAMS += tests/unit/t_conf
TESTS += tests/unit/t_conf
EXTRA_DIST += tests/unit/t_conf_bad.def

check_PROGRAMS += tests/unit/t_pipeline
TESTS += tests/unit/t_pipeline

check_PROGRAMS += tests/unit/t_raster tests/unit/t_face_render
tests_unit_t_face_render_SOURCES = tests/unit/t_face_render.c \
	tests/unit/synth_face.h
TESTS += tests/unit/t_raster tests/unit/t_face_render

check_PROGRAMS += tests/unit/t_store
TESTS += tests/unit/t_store

check_PROGRAMS += tests/unit/t_store_crash
TESTS += tests/unit/t_store_crash

# Writers killed mid-transaction; PostgreSQL's retries (store_pg.c).
check_PROGRAMS += tests/unit/t_store_kill
TESTS += tests/unit/t_store_kill

# The carrier tables of migration 6 and store_tx_*() (core/store/store.c).
check_PROGRAMS += tests/unit/t_store_carrier
TESTS += tests/unit/t_store_carrier

# The limiter and the proofs of numbers and addresses (store_limit.c).
check_PROGRAMS += tests/unit/t_store_limit
TESTS += tests/unit/t_store_limit

# Writers: VRML97, glTF 2.0, PNG, WBMP (core/face/vrml, gltf, png, wbmp, wbuf).
EXTRA_DIST += tests/unit/testmesh.h
check_PROGRAMS += tests/unit/t_wbuf tests/unit/t_vrml tests/unit/t_gltf \
	tests/unit/t_png tests/unit/t_wbmp
TESTS += tests/unit/t_wbuf tests/unit/t_vrml tests/unit/t_gltf \
	tests/unit/t_png tests/unit/t_wbmp

# Integration: real readers of what the writers produce. mkmesh and
# mkstill write the files; the scripts run tovrmlx3d (view3dscene), the
# Khronos glTF validator (npm, tests/package.json) and ImageMagick.
check_PROGRAMS += tests/unit/mkmesh tests/unit/mkstill

check_PROGRAMS += tests/unit/t_valid
TESTS += tests/unit/t_valid
EXTRA_DIST += tests/unit/t_valid_cases.def

# Encoders (core/media/gif_enc.c, video_enc.c, wav.c): unit tests
# read back with giflib and libavformat; encoders_ffprobe.sh asks ffprobe
# about the files encode_sample writes.
check_PROGRAMS += tests/unit/t_gif_enc tests/unit/t_video_enc \
	tests/unit/t_wav
TESTS += tests/unit/t_gif_enc tests/unit/t_video_enc \
	tests/unit/t_wav
EXTRA_DIST += tests/unit/media_synth.h

# Photos and masks (core/media/photo_probe, exif, photo, mask, mask_detect):
# test photos in tests/data/photo (make-photos.sh made them).
check_PROGRAMS += tests/unit/t_exif tests/unit/t_photo tests/unit/t_mask
TESTS += tests/unit/t_exif tests/unit/t_photo tests/unit/t_mask
EXTRA_DIST += tests/unit/t_mask_bad.def tests/unit/t_photo_decodes.def
# The automatic mask from dlib's landmarks (issue 17) against hand masks.
check_PROGRAMS += tests/unit/t_mask_landmark
TESTS += tests/unit/t_mask_landmark

# Speech and animation (core/mpeg4/fap.c, viseme.c, speech.c, anim.c). t_speech
# and t_anim run the real espeak-ng; t_anim compares with `espeak-ng -x`.
check_PROGRAMS += tests/unit/t_fap tests/unit/t_viseme tests/unit/t_speech \
	tests/unit/t_anim
TESTS += tests/unit/t_fap tests/unit/t_viseme tests/unit/t_speech \
	tests/unit/t_anim
EXTRA_DIST += tests/unit/t_fap_bad.def
# speech_voice_known() against the installed espeak-ng's voice list.
check_PROGRAMS += tests/unit/t_voice
TESTS += tests/unit/t_voice

# The .fba stream (core/mpeg4/fba.c): round trips, bad input; t_fba_psnr
# renders the 25-word message in 3D from the decoded and the exact FAPs.
check_PROGRAMS += tests/unit/t_fba tests/unit/t_fba_psnr
tests_unit_t_fba_psnr_SOURCES = tests/unit/t_fba_psnr.c tests/unit/fba_psnr.h
TESTS += tests/unit/t_fba tests/unit/t_fba_psnr

# Line protocol (gateway/linep, rate limits; core/base/notify; store login
# tokens): unit tests, the fuzz target, and the integration tests that
# drive the real livemail-gateway over TCP and HTTP; linep_helper plays
# the renderer through the store API.
check_PROGRAMS += tests/unit/t_linep tests/unit/t_ratelimit \
	tests/unit/t_notify tests/unit/t_store_login
TESTS += tests/unit/t_linep tests/unit/t_ratelimit tests/unit/t_notify \
	tests/unit/t_store_login

# Face model and adaptation (core/face/face_model.c, core/face/face_adapt.c).
check_PROGRAMS += tests/unit/t_face_model tests/unit/t_face_adapt
TESTS += tests/unit/t_face_model tests/unit/t_face_adapt \
	tests/unit/t_headgen.sh
EXTRA_DIST += tests/unit/t_headgen.sh tests/unit/t_face_model_bad.def \
	tests/unit/t_face_model_dirs.def
# face.glb and its texture (core/face/gltf_model.c, core/face/face_tex.c).
check_PROGRAMS += tests/unit/t_gltf_model
TESTS += tests/unit/t_gltf_model

# Carrier links (gateway/libcarrier.a: SMPP PDUs and session, Kannel).
check_PROGRAMS += tests/unit/t_smpp_pdu
TESTS += tests/unit/t_smpp_pdu

check_PROGRAMS += tests/unit/t_gsm
TESTS += tests/unit/t_gsm

check_PROGRAMS += tests/unit/t_smpp
TESTS += tests/unit/t_smpp

# livemail-wapd: negotiation and views (core), its cache and limits, the
# golden pages of every markup (tests/golden/wapd/*.ref, checked by
# Kannel's WML compiler, libwbxml and the XHTML Basic 1.1 DTD), HTTP
# against the real daemon, and a WML fetch through Kannel's WAP stack.
check_PROGRAMS += tests/unit/t_negotiate tests/unit/t_view tests/unit/t_wapd \
	tests/unit/t_store_wapd tests/unit/t_wapd_routes
tests_unit_t_wapd_SOURCES = tests/unit/t_wapd.c
TESTS += tests/unit/t_negotiate tests/unit/t_view tests/unit/t_wapd \
	tests/unit/t_store_wapd tests/unit/t_wapd_routes

# The web's photo upload: multipart/form-data (core/base/multipart).
# Character creation, deleting and the long poll against the real wapd;
# the whole web client in headless Chromium with wapd and renderd.
check_PROGRAMS += tests/unit/t_multipart
TESTS += tests/unit/t_multipart

check_PROGRAMS += tests/unit/t_kannel
TESTS += tests/unit/t_kannel

check_PROGRAMS += tests/unit/t_wsp
TESTS += tests/unit/t_wsp

# MM7 SubmitReq and its answer (core/msg/mm7.c).
check_PROGRAMS += tests/unit/t_mm7
TESTS += tests/unit/t_mm7

# The phone editor's nudges and the image of its mask (wapd/phonecreate.c).
check_PROGRAMS += tests/unit/t_phonecreate
TESTS += tests/unit/t_phonecreate

# The carrier's I/O-free parts: channels, link SMS, backoff, charging.
check_PROGRAMS += tests/unit/t_carrier
TESTS += tests/unit/t_carrier

# The SMS command language (gateway/smscmd.c) over the line parser,
# both in libcarrier.a.
check_PROGRAMS += tests/unit/t_smscmd
TESTS += tests/unit/t_smscmd
EXTRA_DIST += tests/unit/t_smscmd_cases.def tests/unit/t_smscmd_keywords.def \
	tests/unit/t_smscmd_lineonly.def

# E-mail delivery (core/msg/mail.c, gateway/smtp.c).
# The e-mail to Debian's aiosmtpd: relay down and back, 550, timeout, HELO.
check_PROGRAMS += tests/unit/t_mail tests/unit/t_smtp
TESTS += tests/unit/t_mail tests/unit/t_smtp
EXTRA_DIST += tests/unit/testfile.h
EXTRA_DIST += tests/unit/testmms.h
EXTRA_DIST += tests/unit/teststore.h tests/unit/testraw.h

# core/base helpers the gateway and wapd share: URLs, the thread pool, the
# in-memory rate-limit buckets.
check_PROGRAMS += tests/unit/t_url tests/unit/t_pool
TESTS += tests/unit/t_url tests/unit/t_pool
check_PROGRAMS += tests/unit/t_bucket
TESTS += tests/unit/t_bucket

# The shared helpers of core/base: err.h, utf8.h, clock.h, mime.h.
check_PROGRAMS += tests/unit/t_base
TESTS += tests/unit/t_base

# Who may reach the carrier listener, and HTTP framing (core/base/allow.c,
# hdrcheck.c).
check_PROGRAMS += tests/unit/t_allow
TESTS += tests/unit/t_allow
