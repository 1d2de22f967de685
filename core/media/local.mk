# core/media/: images and the encoders and decoders of media files: photos
# (JPEG/PNG through libavcodec, EXIF), PNG, WBMP, GIF, 3GP/MP4, WAV.
# Includes base only.
noinst_LIBRARIES += core/media/libmedia.a
core_media_libmedia_a_CPPFLAGS = $(LM_CPPFLAGS) $(AV_CFLAGS) $(GIF_CFLAGS) $(AMRNB_CFLAGS)
core_media_libmedia_a_SOURCES = \
	core/media/exif.c core/media/exif.h core/media/gif_enc.c \
	core/media/gif_enc.h core/media/image.c core/media/image.h \
	core/media/photo.c core/media/photo.h core/media/photo_probe.c \
	core/media/photo_probe.h core/media/png.c core/media/png.h \
	core/media/video_enc.c core/media/video_enc.h core/media/wav.c \
	core/media/audio_enc.c core/media/audio_enc.h \
	core/media/wav.h core/media/wbmp.c core/media/wbmp.h
