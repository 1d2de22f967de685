# core/pipeline/: a message from text to media files: speech, animation,
# frames, encoders. On top of face and talk.
noinst_LIBRARIES += core/pipeline/libpipeline.a
core_pipeline_libpipeline_a_CPPFLAGS = $(LM_CPPFLAGS)
core_pipeline_libpipeline_a_SOURCES = \
	core/pipeline/pipeline.c core/pipeline/pipeline.h
