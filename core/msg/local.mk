# core/msg/: telecom message formats: GSM 03.38, WSP and WAP Push, MMS PDUs,
# MM7 SOAP, Internet mail. Includes base only.
noinst_LIBRARIES += core/msg/libmsg.a
core_msg_libmsg_a_CPPFLAGS = $(LM_CPPFLAGS) $(XML_CFLAGS)
core_msg_libmsg_a_SOURCES = \
	core/msg/gsm.c core/msg/gsm.h core/msg/mail.c core/msg/mail.h \
	core/msg/mm7.c core/msg/mm7.h core/msg/mms.c core/msg/mms.h \
	core/msg/wsp.c core/msg/wsp.h
