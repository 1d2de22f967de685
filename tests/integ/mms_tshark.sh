#!/bin/sh
# WAP Push and MMS PDUs (core/msg/wsp.c, core/msg/mms.c, written by
# tests/integ/wap_sample) through readers LiveMail did not write:
# tshark's MMSE dissector (each PDU the body of an HTTP POST in a
# synthetic capture), its WSP and WBXML dissectors (the push PDUs as
# WDP datagrams to port 2948), and libwbxml's wbxml2xml on the SI. No
# malformed packet and no expert warning allowed. Nothing is sent on a
# network. Missing tshark or wbxml2xml: skip, but fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

command -v tshark >/dev/null 2>&1 || missing "tshark is not installed"
command -v wbxml2xml >/dev/null 2>&1 ||
    missing "wbxml2xml is not installed (libwbxml2-utils)"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-mms.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
HOME=$tmp	# no user Wireshark profile
export HOME

"$top_builddir/tests/integ/wap_sample" "$tmp" >"$tmp/sample.out"
ok $? "wap_sample writes the PDUs ($(cat "$tmp/sample.out"))"

# pcap KIND IN OUT: IN as an HTTP POST body (http) or a WDP datagram
# from 9200 to 2948 (wdp), in a capture tshark reads.
pcap() {
	python3 "$top_srcdir/tests/integ/tshark_lib.py" pcap "$@"
}

# dissect NAME KIND FILE: tshark's tree in $tmp/NAME.txt; 0 when it
# reports nothing malformed and no expert error or warning.
dissect() {
	pcap "$2" "$3" "$tmp/$1.pcap" || return 1
	tshark -n -r "$tmp/$1.pcap" -o tcp.desegment_tcp_streams:TRUE \
	    -o http.desegment_body:TRUE -V >"$tmp/$1.txt" 2>/dev/null ||
	    return 1
	tshark -n -r "$tmp/$1.pcap" -o tcp.desegment_tcp_streams:TRUE \
	    -o http.desegment_body:TRUE -Y '_ws.malformed ||
	    _ws.expert.severity >= "Warning"' -T fields \
	    -e _ws.expert.message >"$tmp/$1.bad" 2>/dev/null
	if [ -s "$tmp/$1.bad" ] || grep -q "Malformed" "$tmp/$1.txt"; then
		diag "$(cat "$tmp/$1.bad")"
		return 1
	fi
	return 0
}

has() {	# has NAME TEXT: tshark's tree for NAME has the line TEXT
	grep -qF -- "$2" "$tmp/$1.txt" || { diag "$1: no \"$2\""; return 1; }
}

dissect notification http "$tmp/notification.mms" &&
    has notification "X-Mms-Message-Type: m-notification-ind (0x82)" &&
    has notification "X-Mms-Transaction-ID: lm-tx-42" &&
    has notification "From: +447700900123/TYPE=PLMN" &&
    has notification "X-Mms-Message-Class: Personal (0x80)" &&
    has notification "X-Mms-Message-Size: 24000" &&
    has notification "X-Mms-Expiry: 604800" &&
    has notification "X-Mms-Content-Location: http://lm.example/mms/42"
ok $? "m-notification-ind: tshark decodes every header, nothing malformed"
# tshark 4.0 shows an Encoded-string-value's UTF-8 as ASCII: the prefix.
has notification "Subject: A message from Alice "
ok $? "its UTF-8 Subject (Value-length, charset 106, text)"

for kind in gif 3gp; do
	dissect retrieve-$kind http "$tmp/retrieve-$kind.mms" &&
	    has retrieve-$kind "X-Mms-Message-Type: m-retrieve-conf (0x84)" &&
	    has retrieve-$kind "Message-Id: lm-42@livemail" &&
	    has retrieve-$kind "Date: Jan  1, 2026 00:00:00.000000000 UTC" &&
	    has retrieve-$kind "To: +447700900999/TYPE=PLMN" &&
	    has retrieve-$kind "Content-Type: application/vnd.wap.multipart.related; type=application/smil; Start=<smil>" &&
	    has retrieve-$kind "Part: 1, content-type: application/smil" &&
	    has retrieve-$kind 'Content-Id: "<smil>"' &&
	    has retrieve-$kind "Part: 3, content-type: text/plain" &&
	    has retrieve-$kind "Content-Type: text/plain; charset=UTF-8" &&
	    has retrieve-$kind "Alice says: ça va? 😀"
	ok $? "m-retrieve-conf with a $kind: headers, SMIL, $kind and text parts"
done
has retrieve-gif "Part: 2, content-type: image/gif" &&
    has retrieve-gif "Compuserve GIF, Version: GIF89a" &&
    has retrieve-gif 'src="face.gif"'
ok $? "the GIF part is dissected as a GIF, and the SMIL shows it"
has retrieve-gif "Part: 4, content-type: audio/amr" &&
    has retrieve-gif 'Content-Id: "<face.amr>"' &&
    has retrieve-gif '<audio' && has retrieve-gif 'src="face.amr"/>'
ok $? "the GIF's slide carries the speech: an AMR part the SMIL plays"
has retrieve-3gp "Part: 2, content-type: video/3gpp" &&
    ! grep -q "audio/amr" "$tmp/retrieve-3gp.txt"
ok $? "the 3GP has its own sound: no AMR part beside it"
has retrieve-3gp "Part: 2, content-type: video/3gpp" &&
    has retrieve-3gp '<video' && has retrieve-3gp 'src="face.3gp"'
ok $? "the 3GP part, and the SMIL plays it as video"

dissect send http "$tmp/send.mms" &&
    has send "X-Mms-Message-Type: m-send-req (0x80)" &&
    has send "X-Mms-Transaction-ID: lm-send-1" &&
    has send "To: +447700900999/TYPE=PLMN" &&
    has send "Part: 3, content-type: text/plain"
ok $? "m-send-req: tshark decodes it, nothing malformed"

dissect si-push wdp "$tmp/si.push" &&
    has si-push "PDU Type: Push (0x06)" &&
    has si-push "Content-Type: application/vnd.wap.sic" &&
    has si-push "X-Wap-Application-Id: x-wap-application:wml.ua" &&
    has si-push "-//WAPFORUM//DTD SI 1.0//EN" &&
    has si-push "'lm.example/m/42'" &&
    has si-push "%DateTime: 2026-01-01T00:00:00Z" &&
    has si-push "action='signal-high'"
ok $? "the SI push to port 2948: WSP Push, WBXML SI decoded"

dissect notification-push wdp "$tmp/notification.push" &&
    has notification-push "Content-Type: application/vnd.wap.mms-message" &&
    has notification-push "x-wap-application:mms.ua" &&
    has notification-push "X-Mms-Message-Type: m-notification-ind (0x82)"
ok $? "the MMS notification push: WSP Push carrying m-notification-ind"

wbxml2xml -o "$tmp/si.xml" "$tmp/si.wbxml" >/dev/null 2>&1 &&
    grep -qF '<indication href="http://lm.example/m/42" si-id="lm-42" created="2026-01-01T00:00:00Z" si-expires="2026-01-08T01:01:00Z" action="signal-high">Alice sent you a talking face ça va</indication>' \
    "$tmp/si.xml"
ok $? "libwbxml decodes the SI to the same indication"
[ $? -eq 0 ] || diag "$(cat "$tmp/si.xml" 2>/dev/null)"

# The push in binary SMS: UDH 06 05 04 0B 84 23 F0, then the PDU.
python3 - "$tmp/sms-1.bin" "$tmp/notification.push" <<'PY'
import sys
sms, push = open(sys.argv[1], "rb").read(), open(sys.argv[2], "rb").read()
sys.exit(0 if sms == bytes.fromhex("0605040b8423f0") + push else 1)
PY
ok $? "the push goes in one binary SMS under UDH 06 05 04 0B 84 23 F0"

# The check has teeth: a PDU cut short is malformed.
head -c 300 "$tmp/retrieve-gif.mms" >"$tmp/cut.mms"
! dissect cut http "$tmp/cut.mms" 2>/dev/null >/dev/null
ok $? "a truncated m-retrieve-conf is reported malformed"

done_testing
