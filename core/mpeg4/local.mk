# core/mpeg4/: the MPEG-4 face definitions (ISO/IEC 14496-2 Annex C):
# feature points (FDP), animation parameters and the .fap file, visemes.
# Includes base only.
noinst_LIBRARIES += core/mpeg4/libmpeg4.a
core_mpeg4_libmpeg4_a_CPPFLAGS = $(LM_CPPFLAGS)
core_mpeg4_libmpeg4_a_SOURCES = \
	core/mpeg4/fap.c core/mpeg4/fap.h core/mpeg4/fba.c core/mpeg4/fba.h \
	core/mpeg4/fdp.c core/mpeg4/fdp.h \
	core/mpeg4/viseme.c core/mpeg4/viseme.h
