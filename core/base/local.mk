# core/base/: what every program needs and no format owns: errors, UTF-8,
# the clock, MIME, logs, configuration, daemons, privileges, files,
# randomness, buffers, validation, wake-ups, passwords. Includes nothing
# else of core.
noinst_LIBRARIES += core/base/libbase.a
core_base_libbase_a_CPPFLAGS = $(LM_CPPFLAGS) $(EVENT_CFLAGS) $(SODIUM_CFLAGS)
core_base_libbase_a_SOURCES = \
	core/base/auth.c core/base/auth.h core/base/bucket.c \
	core/base/bucket.h core/base/clock.c core/base/clock.h \
	core/base/cmdline.c core/base/cmdline.h core/base/conf.c \
	core/base/conf.h core/base/daemon.c core/base/daemon.h core/base/err.c \
	core/base/err.h core/base/file.c core/base/file.h core/base/log.c \
	core/base/log.h core/base/mime.c core/base/mime.h \
	core/base/multipart.c core/base/multipart.h core/base/notify.c \
	core/base/notify.h core/base/pool.c core/base/pool.h core/base/priv.c \
	core/base/priv.h core/base/rand.c core/base/rand.h core/base/url.c \
	core/base/url.h core/base/utf8.c core/base/utf8.h core/base/valid.c \
	core/base/valid.h core/base/wbuf.c core/base/wbuf.h
# Who may reach a door (allow lists, shared secrets); HTTP framing.
core_base_libbase_a_SOURCES += core/base/allow.c core/base/allow.h \
	core/base/hdrcheck.c core/base/hdrcheck.h
# Wake-up sources made again after a loss (LISTEN on PostgreSQL).
core_base_libbase_a_SOURCES += core/base/relisten.c core/base/relisten.h
