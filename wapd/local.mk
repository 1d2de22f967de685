# wapd/: livemail-wapd(8), the WAP, XHTML-MP and web front end: the
# daemon (wapd.c) over libwapd.a, which the tests link too.
noinst_LIBRARIES += wapd/libwapd.a
wapd_libwapd_a_SOURCES = wapd/server.c wapd/server.h \
	wapd/action.c wapd/action.h wapd/asset.c wapd/asset.h \
	wapd/create.c wapd/create.h wapd/longpoll.c wapd/longpoll.h \
	wapd/media.c wapd/media.h wapd/mmsget.c wapd/mmsget.h \
	wapd/pageget.c wapd/pageget.h wapd/viewer.c wapd/viewer.h \
	wapd/route.c wapd/route.h wapd/reply.c wapd/reply.h \
	wapd/http.c wapd/http.h wapd/page.c wapd/page.h \
	wapd/pcache.c wapd/pcache.h \
	wapd/phonecreate.c wapd/phonecreate.h \
	wapd/workers.c wapd/workers.h

sbin_PROGRAMS += livemail-wapd
livemail_wapd_SOURCES = wapd/wapd.c
