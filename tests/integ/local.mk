# tests/integ/: the real programs on loopback against real peers.

# Small programs the scripts below drive: encoders, a line-protocol
# client, the Kannel hook, WAP/MMS and MM7 samples, an SMTP sender.
check_PROGRAMS += tests/integ/encode_sample tests/integ/linep_helper \
	tests/integ/kannel_hook tests/integ/wap_sample tests/integ/mm7_sample \
	tests/integ/smtp_send

TESTS += tests/integ/man_lint.sh
EXTRA_DIST += tests/integ/man_lint.sh

TESTS += tests/integ/cli.sh
EXTRA_DIST += tests/integ/lib.sh tests/integ/cli.sh
TESTS += tests/integ/daemons.sh
EXTRA_DIST += tests/integ/daemons.sh

# Integration: real readers of what the writers produce. mkmesh and
# mkstill write the files; the scripts run tovrmlx3d (view3dscene), the
# Khronos glTF validator (npm, tests/package.json) and ImageMagick.
TESTS += tests/integ/vrml_view3dscene.sh tests/integ/gltf_validator.sh \
	tests/integ/stills_imagemagick.sh
EXTRA_DIST += tests/integ/vrml_lib.sh
EXTRA_DIST += tests/integ/vrml_view3dscene.sh tests/integ/gltf_validator.sh \
	tests/integ/gltf-validate.mjs tests/integ/stills_imagemagick.sh \
	tests/package.json tests/package-lock.json

TESTS += tests/integ/encoders_ffprobe.sh
EXTRA_DIST += tests/integ/encoders_ffprobe.sh

LM_LINEP_TESTS = tests/integ/linep_tcp.sh tests/integ/linep_http.sh \
	tests/integ/linep_load.sh tests/integ/linep_render.sh
TESTS += $(LM_LINEP_TESTS)
EXTRA_DIST += $(LM_LINEP_TESTS) tests/integ/linep_lib.py \
	tests/integ/linep_tcp.py tests/integ/linep_http.py \
	tests/integ/linep_load.py tests/integ/linep_render.py

# The media pipeline end to end: say, play, render (tests/integ/say.sh),
# with lip sync measured from the rendered pixels (tests/integ/lipsync).
check_PROGRAMS += tests/integ/lipsync
TESTS += tests/integ/say.sh
EXTRA_DIST += tests/integ/say.sh

# The web's photo upload: multipart/form-data (core/base/multipart).
# Character creation, deleting and the long poll against the real wapd;
# the whole web client in headless Chromium with wapd and renderd.
TESTS += tests/integ/wapd_create.sh tests/integ/web_chromium.sh
EXTRA_DIST += tests/integ/wapd_lib.py tests/integ/wait_lib.py
EXTRA_DIST += tests/integ/db_lib.py
EXTRA_DIST += tests/integ/wapd_create.sh tests/integ/wapd_create.py \
	tests/integ/web_chromium.sh tests/integ/web_chromium.mjs
# Characters from an XHTML-MP phone: upload, the mask image, nudges.
TESTS += tests/integ/wapd_phone.sh
EXTRA_DIST += tests/integ/wapd_phone.sh tests/integ/wapd_phone.py
TESTS += tests/integ/preload.sh
EXTRA_DIST += tests/integ/preload.sh
# The look of every HTML5 page (wml/livemail.css) in headless Chromium.
TESTS += tests/integ/web_look.sh
EXTRA_DIST += tests/integ/web_look.sh tests/integ/web_look.mjs
# The 3D player in headless Chromium against livemail render --mode 3d,
# and its deformation in node against face_model_deform().
TESTS += tests/integ/web_player.sh tests/integ/player_deform.sh
# The page without WebGL: the MP4/GIF shows, the 3D player stays shut, no
# JavaScript error (tests/integ/web_fallback.sh, Chromium --disable-webgl).
TESTS += tests/integ/web_fallback.sh
EXTRA_DIST += tests/integ/web_fallback.sh tests/integ/web_fallback.mjs
# What those four Chromium tests share: daemons, browser, TAP.
EXTRA_DIST += tests/integ/chromium_lib.sh tests/integ/chromium_lib.mjs
check_PROGRAMS += tests/integ/deform_dump
EXTRA_DIST += tests/integ/web_player.sh tests/integ/web_player.mjs \
	tests/integ/player_deform.sh tests/integ/player_deform.mjs

# The SMPP session against npm smpp as the SMSC.
# The carrier wired into livemail-gateway (-S, -K, -M, the delivery
# queue) against real peers.
check_PROGRAMS += tests/integ/smpp_esme
tests_integ_smpp_esme_SOURCES = tests/integ/smpp_esme.c \
	tests/integ/smsc_peer.h
TESTS += tests/integ/smpp_npm.sh
EXTRA_DIST += tests/integ/smpp_npm.sh tests/integ/smsc.mjs
TESTS += tests/integ/gateway_smpp.sh tests/integ/gateway_kannel.sh \
	tests/integ/gateway_deliver.sh tests/integ/gateway_mm1.sh
EXTRA_DIST += tests/integ/gateway_smpp.sh tests/integ/gateway_smpp.py \
	tests/integ/gateway_kannel.sh tests/integ/gateway_deliver.sh \
	tests/integ/gateway_deliver.py tests/integ/gateway_mm1.sh \
	tests/integ/gateway_mm1.py tests/integ/tshark_lib.py \
	tests/integ/carrier_lib.py tests/integ/node_lib.sh
# Characters from phones' MMS: MM7 DeliverReq, the SMS reply.
TESTS += tests/integ/gateway_mmsmo.sh
EXTRA_DIST += tests/integ/gateway_mmsmo.sh tests/integ/gateway_mmsmo.py
TESTS += tests/integ/renderd.sh
EXTRA_DIST += tests/integ/renderd.sh

# The face from real portraits (issue 3, acceptance): livemail adapt,
# render and mask on the astronaut and its variants, measured by
# adapt_measure; the files go through tovrmlx3d and gltf-validator.
check_PROGRAMS += tests/integ/adapt_measure

# Issue 13: the talking face judged by dlib's 68-point landmarks
# (lipjudge over core/face/landmark68.cc, built only with dlib) on the
# test portraits: lip sync, lips shut on p/b/m, eyes still, the seams.
if HAVE_DLIB
check_PROGRAMS += tests/integ/lipjudge
tests_integ_lipjudge_SOURCES = tests/integ/lipjudge.c \
	core/face/landmark68.cc core/face/landmark68.h
tests_integ_lipjudge_CXXFLAGS = $(DLIB_CFLAGS)
tests_integ_lipjudge_LDADD = $(LDADD) $(DLIB_LIBS)
endif
EXTRA_DIST += tests/integ/lipjudge.c core/face/landmark68.cc \
	core/face/landmark68.h
TESTS += tests/integ/face_judge.sh
EXTRA_DIST += tests/integ/face_judge.sh tests/integ/face_sheets.sh
# make sheets: the contact sheets of tests/integ/face_sheets.sh in sheets/.
sheets: tests/integ/lipjudge livemail
	top_srcdir='$(abs_top_srcdir)' top_builddir='$(abs_top_builddir)' \
	    $(SHELL) $(top_srcdir)/tests/integ/face_sheets.sh
.PHONY: sheets
# make turn-sheet: the head turned -35..35 degrees yaw, +/-15 pitch, on two
# faces (tests/integ/turn_sheet.sh) in sheets/turn.png.
turn-sheet: livemail
	top_srcdir='$(abs_top_srcdir)' top_builddir='$(abs_top_builddir)' \
	    $(SHELL) $(top_srcdir)/tests/integ/turn_sheet.sh
.PHONY: turn-sheet
EXTRA_DIST += tests/integ/turn_sheet.sh
TESTS += tests/integ/adapt.sh
EXTRA_DIST += tests/integ/adapt.sh tests/golden/adapt.ref
# livemail mask from the landmark model: confidence, exit 3 (issue 17).
TESTS += tests/integ/mask_cli.sh
EXTRA_DIST += tests/integ/mask_cli.sh

# The Kannel hooks against Debian's Kannel (bearerbox, smsbox, fakesmsc).
TESTS += tests/integ/kannel_sms.sh
EXTRA_DIST += tests/integ/kannel_sms.sh tests/integ/kannel_lib.sh

# WAP Push SI and MMS PDUs (core/msg/wsp.c, core/msg/mms.c) through tshark's
# WSP and MMSE dissectors and libwbxml.
# wapd's GET /mms/TOKEN of a message renderd rendered, through tshark.
TESTS += tests/integ/mms_tshark.sh
EXTRA_DIST += tests/integ/mms_tshark.sh
TESTS += tests/integ/wapd_mms.sh
EXTRA_DIST += tests/integ/wapd_mms.sh tests/integ/wapd_mms.py

# Our SubmitReq with a real GIF and 3GP against a test MMSC (python3
# stdlib) that checks its SOAP and MIME structure and decodes the media.
TESTS += tests/integ/mm7_mmsc.sh
EXTRA_DIST += tests/integ/mm7_mmsc.sh tests/integ/mmsc.py

# E-mail delivery (core/msg/mail.c, gateway/smtp.c).
# The e-mail to Debian's aiosmtpd: relay down and back, 550, timeout, HELO.
TESTS += tests/integ/smtp_aiosmtpd.sh
EXTRA_DIST += tests/integ/smtp_aiosmtpd.sh tests/integ/smtp_server.py \
	tests/integ/smtp_check.py

# Every bench of bench/ (built by make check too) run once, briefly.
TESTS += tests/integ/bench_smoke.sh
EXTRA_DIST += tests/integ/bench_smoke.sh

# The layering rule, circles and function lengths (docs/ARCHITECTURE.md).
TESTS += tests/integ/layers.sh
EXTRA_DIST += tests/integ/layers.sh tests/integ/layers.py

# Request smuggling: two Content-Length, or one with Transfer-Encoding,
# refused by wapd and both gateway listeners (core/base/hdrcheck.c).
TESTS += tests/integ/http_framing.sh
EXTRA_DIST += tests/integ/http_framing.sh

# Acting for a number or address that is not yours: wapd and the
# gateway on one store, attacked (livemail-protocol(7), livemail-wapd(8)).
TESTS += tests/integ/accounts.sh
TESTS += tests/integ/email_link.sh
TESTS += tests/integ/wapd_attack.sh
EXTRA_DIST += tests/integ/wapd_attack.sh tests/integ/wapd_attack.py
EXTRA_DIST += tests/integ/email_link.sh tests/integ/email_link.py
EXTRA_DIST += tests/integ/accounts.sh tests/integ/accounts.py

# The 3D message's files: .fba, .ogg, .m4a from say; play/render/fap read
# .fba; wml/fba.js against the C decoder under node (tests/integ/fba.sh).
TESTS += tests/integ/fba.sh
EXTRA_DIST += tests/integ/fba.sh tests/integ/fba_js.js

# livemail-wapd serves the 3D message: /m/TOKEN.fba .ogg .m4a, /g/HASH.glb,
# /fba.js and the view's <model>, <fba>, <speech> (tests/integ/wapd_3d.sh).
TESTS += tests/integ/wapd_3d.sh
EXTRA_DIST += tests/integ/wapd_3d.sh tests/integ/wapd_3d.py

# The store on PostgreSQL (issue 15): the store's unit tests against a
# throwaway cluster (pg_lib.sh); skipped without PostgreSQL, not in CI.
TESTS += tests/integ/store_pg.sh
EXTRA_DIST += tests/integ/store_pg.sh tests/integ/pg_lib.sh
# Previews: their sender's only, Send without a second render, purged
# after an hour (tests/integ/wapd_preview.sh).
TESTS += tests/integ/wapd_preview.sh
EXTRA_DIST += tests/integ/wapd_preview.sh tests/integ/wapd_preview.py
# A fleet in network namespaces: PostgreSQL, a front end and two render
# hosts; one killed, the server restarted (root; skipped without, not in CI).
TESTS += tests/integ/fleet.sh
EXTRA_DIST += tests/integ/fleet.sh tests/integ/fleet_send.py \
	tests/integ/netns_lib.sh
# No polling on PostgreSQL: gateway, wapd and renderd idle 10 s with no
# statement; LISTEN still wakes a long poll, renderd and the page cache.
TESTS += tests/integ/idle_pg.sh
EXTRA_DIST += tests/integ/idle_pg.sh
