# gateway/: livemail-gateway(8), line protocol, SMPP, Kannel hooks, delivery.
sbin_PROGRAMS += livemail-gateway
livemail_gateway_SOURCES = gateway/gateway.c gateway/gateway_state.h

# Everything of the daemon but its main (gateway.c): sessions and verbs,
# the carrier side and the delivery queue, for the daemon and the tests.
noinst_LIBRARIES += gateway/libgateway.a
gateway_libgateway_a_SOURCES = gateway/gateway_state.h \
	gateway/session.c gateway/session.h gateway/linep_run.c \
	gateway/linep_run.h gateway/work.c gateway/work.h gateway/carrier.c \
	gateway/carrier.h gateway/mo.c gateway/mo.h gateway/deliver.c \
	gateway/deliver.h gateway/deliver_out.c gateway/deliver_out.h \
	gateway/deliver_sms.c gateway/deliver_mms.c gateway/deliver_mail.c \
	gateway/mmsmo.c gateway/mmsmo.h

# Carrier links (SMPP 3.4 ESME, Kannel hooks) and the parsers under them
# (the line protocol, SMS commands): a library that the daemon, the tests
# and the fuzzers link.
noinst_LIBRARIES += gateway/libcarrier.a
gateway_libcarrier_a_SOURCES = \
	gateway/linep.c gateway/linep.h gateway/linep_verbs.def \
	gateway/smpp_pdu.c gateway/smpp_pdu.h gateway/smpp_pdu.def \
	gateway/smpp.c gateway/smpp.h \
	gateway/kannel.c gateway/kannel.h \
	gateway/httpc.c gateway/httpc.h \
	gateway/smsc.c gateway/smsc.h \
	gateway/charging.c gateway/charging.h \
	gateway/outmsg.c gateway/outmsg.h \
	gateway/smtp.c gateway/smtp.h \
	gateway/smscmd.c gateway/smscmd.h
