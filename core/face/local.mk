# core/face/: the 3D face: mesh, masks, the generic model and its adaptation
# to a photo, the rasteriser and renderer, VRML97 and glTF, characters.
# Includes base, mpeg4 and media.
noinst_LIBRARIES += core/face/libface.a
core_face_libface_a_CPPFLAGS = $(LM_CPPFLAGS)
core_face_libface_a_SOURCES = \
	core/face/character.c core/face/character.h core/face/face_adapt.c \
	core/face/face_adapt.h core/face/face_model.c core/face/face_model.h \
	core/face/face_render.c core/face/face_render.h \
	core/face/face_lips.c core/face/face_lips.h \
	core/face/face_mouth.c core/face/face_mouth.h core/face/face_warp.c \
	core/face/face_warp.h \
	core/face/mask.c core/face/mask.h \
	core/face/mask_detect.c core/face/mask_detect.h core/face/mesh.c \
	core/face/mesh.h core/face/raster.c core/face/raster.h \
	core/face/vrml.c core/face/vrml.h \
	core/face/face_tex.c core/face/face_tex.h core/face/gltf_model.c \
	core/face/gltf_model.h \
	core/face/mask_landmark.c core/face/mask_landmark.h
# The automatic mask's landmarks (issue 17): dlib through one C++ file,
# when configure finds it; programs then link dlib and libstdc++.
if HAVE_DLIB
core_face_libface_a_SOURCES += core/face/landmark68.cc \
	core/face/landmark68.h
core_face_libface_a_CXXFLAGS = $(DLIB_CFLAGS)
LM_DEPS_LIBS += $(DLIB_LIBS) -lstdc++
endif
