# core/: liblivemail, everything that is not an I/O loop.
noinst_LIBRARIES += core/liblivemail.a
core_liblivemail_a_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS)
core_liblivemail_a_SOURCES = \
	core/conf.c core/conf.h \
	core/file.c core/file.h \
	core/exif.c core/exif.h \
	core/daemon.c core/daemon.h \
	core/image.c core/image.h \
	core/log.c core/log.h \
	core/mask.c core/mask.h \
	core/mask_detect.c core/mask_detect.h \
	core/mesh.c core/mesh.h \
	core/fdp.c core/fdp.h \
	core/face_model.c core/face_model.h \
	core/face_adapt.c core/face_adapt.h \
	core/raster.c core/raster.h \
	core/face_render.c core/face_render.h \
	core/photo.c core/photo.h \
	core/photo_probe.c core/photo_probe.h \
	core/gltf.c core/gltf.h \
	core/png.c core/png.h \
	core/vrml.c core/vrml.h \
	core/wbmp.c core/wbmp.h \
	core/wbuf.c core/wbuf.h \
	core/auth.c core/auth.h \
	core/cmdline.c core/cmdline.h \
	core/priv.c core/priv.h \
	core/valid.c core/valid.h \
	core/rand.c core/rand.h \
	core/store.c core/store.h \
	core/negotiate.c core/negotiate.h \
	core/view.c core/view.h \
	core/notify.c core/notify.h \
	core/multipart.c core/multipart.h \
	core/gif_enc.c core/gif_enc.h \
	core/video_enc.c core/video_enc.h \
	core/wav.c core/wav.h \
	core/gsm.c core/gsm.h \
	core/wsp.c core/wsp.h \
	core/mms.c core/mms.h \
	core/mail.c core/mail.h \
	core/mm7.c core/mm7.h \
	core/fap.c core/fap.h \
	core/viseme.c core/viseme.h \
	core/speech.c core/speech.h \
	core/anim.c core/anim.h \
	core/character.c core/character.h \
	core/pipeline.c core/pipeline.h

LM_LIBS = core/liblivemail.a $(LM_DEPS_LIBS)
