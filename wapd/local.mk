# wapd/: livemail-wapd(8), the WAP, XHTML-MP and web front end.
sbin_PROGRAMS += livemail-wapd
livemail_wapd_SOURCES = wapd/wapd.c wapd/wapd.h wapd/page.c wapd/action.c \
	wapd/create.c wapd/longpoll.c wapd/asset.c \
	wapd/media.c wapd/mmsget.c wapd/pcache.c wapd/limit.c \
	wapd/workers.c

