# core/store/: the store (SQLite): users, characters, messages, media, jobs,
# deliveries, the carrier's tables. Includes base only.
noinst_LIBRARIES += core/store/libstore.a
core_store_libstore_a_CPPFLAGS = $(LM_CPPFLAGS) $(SQLITE_CFLAGS) $(LIBPQ_CFLAGS)
core_store_libstore_a_SOURCES = \
	core/store/store.c core/store/store.h core/store/store_int.h \
	core/store/store_sql.def core/store/store_user.c \
	core/store/store_character.c core/store/store_message.c \
	core/store/store_delivery.c core/store/store_carrier.c \
	core/store/store_limit.c core/store/store_limit.h \
	core/store/store_pg.c core/store/store_pg_sql.def \
	core/store/store_pg_schema.def
