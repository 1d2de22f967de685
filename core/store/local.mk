# core/store/: the store (SQLite): users, characters, messages, media, jobs,
# deliveries, the carrier's tables. Includes base only.
noinst_LIBRARIES += core/store/libstore.a
core_store_libstore_a_CPPFLAGS = $(LM_CPPFLAGS) $(SQLITE_CFLAGS)
core_store_libstore_a_SOURCES = \
	core/store/store.c core/store/store.h
