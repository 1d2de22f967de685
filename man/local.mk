# man/: mdoc pages; tests/integ/man_lint.sh runs mandoc -Tlint on each.
dist_man_MANS += \
	man/livemail.1 \
	man/livemail.conf.5 \
	man/livemail-mask.5 \
	man/livemail-fap.5 \
	man/livemail-fba.5 \
	man/livemail-model.5 \
	man/livemail-character.5 \
	man/livemail-glb.5 \
	man/livemail-gateway.8 \
	man/livemail-protocol.7 \
	man/livemail-renderd.8 \
	man/livemail-wapd.8
