# core/talk/: speech (espeak-ng) and the animation it drives (visemes to
# FAPs). Includes base and mpeg4.
noinst_LIBRARIES += core/talk/libtalk.a
core_talk_libtalk_a_CPPFLAGS = $(LM_CPPFLAGS) $(ESPEAK_CFLAGS)
core_talk_libtalk_a_SOURCES = \
	core/talk/anim.c core/talk/anim.h core/talk/speech.c \
	core/talk/speech.h
core_talk_libtalk_a_SOURCES += core/talk/voice_menu.c core/talk/voice_menu.h
