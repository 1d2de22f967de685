#!/bin/sh
# MM7 SubmitReq (core/msg/mm7.c, written by tests/integ/mm7_sample with a
# real animated GIF and a real 3GP) posted over HTTP on loopback to
# tests/integ/mmsc.py, a test MMSC that checks the SOAP envelope and the
# MIME structure strictly and decodes the media; its answers are read
# back with mm7_submit_rsp_parse(). Broken requests show that the MMSC
# refuses what is wrong; --status and --down show the failure classes;
# --report-url has it post DeliveryReportReqs (mm7_report_parse/_rsp).
. "$top_srcdir/tests/integ/lib.sh"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-mm7.XXXXXX") || exit 1
pids=
trap 'for p in $pids; do kill "$p" 2>/dev/null; done; rm -rf "$tmp"' EXIT
sample="$top_builddir/tests/integ/mm7_sample"
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3

# mmsc NAME ARGS: start a test MMSC on a port of its choosing, logging to
# $tmp/NAME.log, its pid in $tmp/NAME.pid (not lib.sh's python3
# function: $! must be python's own pid). mmsc_port NAME waits for it
# to listen and puts its port into $port.
mmsc() {
	name=$1
	shift
	"$py" "$top_srcdir/tests/integ/mmsc.py" --port 0 \
	    --port-file "$tmp/$name.port" --log "$tmp/$name.log" "$@" \
	    2>"$tmp/$name.err" &
	echo $! >"$tmp/$name.pid"
	pids="$pids $!"
}
mmsc_port() {
	wait_log "$tmp/$1.port" "[0-9]" 10 || return 1
	port=$(cat "$tmp/$1.port")
}

# post PORT DIR OUT MUTATION...: POST DIR/body as a VASP would (SOAPAction
# and the Content-Type of DIR/ctype), once per MUTATION ("none" for the
# request as it is); each answer's body goes to OUT-MUTATION and a line
# "MUTATION HTTP-STATUS" to stdout.
post() {
	python3 - "$@" <<'PY'
import base64, re, sys, urllib.error, urllib.request
port, d, out = sys.argv[1:4]
for mut in sys.argv[4:]:
    body = open(d + "/body", "rb").read()
    ctype = open(d + "/ctype").read()
    headers = {"SOAPAction": '""'}
    if mut == "href":
        body = body.replace(b'href="cid:mm7-content"', b'href="cid:nope"')
    elif mut == "start":
        ctype = ctype.replace('start="<soap-start>"', 'start="<nope>"')
    elif mut == "must-understand":
        body = body.replace(b' env:mustUnderstand="1"', b"")
    elif mut == "smil-src":
        body = body.replace(b'src="face.gif"', b'src="missing.gif"')
    elif mut == "soapaction":
        headers = {}
    elif mut == "gif":
        # Cut the GIF's LZW data short, re-encode it as base64.
        m = re.search(rb"Content-Type: image/gif\r\n(?:[^\r\n]+\r\n)*\r\n"
                      rb"([A-Za-z0-9+/=\r\n]+?)\r\n--", body)
        gif = base64.b64decode(m.group(1).replace(b"\r\n", b""))
        cut = base64.encodebytes(gif[:len(gif) // 2] + b"\0;")
        body = (body[:m.start(1)] + cut.replace(b"\n", b"\r\n").rstrip()
                + body[m.end(1):])
    headers["Content-Type"] = ctype
    req = urllib.request.Request("http://127.0.0.1:%s/mm7" % port,
                                 data=body, headers=headers)
    try:
        r = urllib.request.urlopen(req, timeout=5)
        code, data = r.status, r.read()
    except urllib.error.HTTPError as e:
        code, data = e.code, e.read()
    open("%s-%s" % (out, mut), "wb").write(data)
    print(mut, code)
PY
}

# checks LOG: the MMSC's log as lines "N check ok|FAIL detail" and "N
# verdict VERDICT PROBLEM MESSAGE-ID", N counting the requests from 1.
checks() {
	python3 - "$1" <<'PY'
import json, sys
k = 0
for line in open(sys.argv[1]):
    r = json.loads(line)
    if "request" in r:
        k += 1
    elif "check" in r:
        print(k, r["check"], "ok" if r["ok"] else "FAIL",
              r.get("detail", ""))
    elif "verdict" in r:
        print(k, "verdict", r["verdict"], r.get("problem", "-"),
              r.get("message_id", "-"))
PY
}

# rsp FILE: mm7_submit_rsp_parse() on an answer, as one line.
rsp() {
	"$sample" rsp "$1" | tr '\n' ' '
}

# is TEXT PATTERN NAME: a test that TEXT matches the shell PATTERN.
is() {
	case $1 in
	$2) ok 0 "$3" ;;
	*) ok 1 "$3"; diag "got: $1" ;;
	esac
}

mkdir "$tmp/gif" "$tmp/3gp"
"$sample" req gif "$tmp/gif" >"$tmp/gif.out" &&
    "$sample" req 3gp "$tmp/3gp" >"$tmp/3gp.out"
ok $? "mm7_sample writes SubmitReqs with a GIF ($(cat "$tmp/gif.out")) \
and a 3GP ($(cat "$tmp/3gp.out"))"

# Python takes a while to start: all three MMSCs at once.
mmsc main
mmsc busy --status 3000
mmsc down --down
mmsc_port main
ok $? "the test MMSC listens on $port"
main=$port

# Request 1: the GIF, 2: the 3GP, 3-8: the GIF broken in six ways.
post "$main" "$tmp/gif" "$tmp/gif" none >"$tmp/codes"
post "$main" "$tmp/3gp" "$tmp/3gp" none >>"$tmp/codes"
broken="href:content-href start:start-part must-understand:must-understand
smil-src:smil-refs soapaction:soapaction gif:gif-decodes"
post "$main" "$tmp/gif" "$tmp/bad" $(for m in $broken; do
	echo "${m%%:*}"; done) >>"$tmp/codes"
checks "$tmp/main.log" >"$tmp/checks"

[ "$(sed -n 1p "$tmp/codes")" = "none 200" ]
ok $? "the MMSC accepts the GIF SubmitReq ($(sed -n 1p "$tmp/codes"))"
for c in soapaction content-type type-text-xml start-param mime-parse \
    start-part soap-xml envelope header-transaction-id must-understand \
    submitreq mm7-version element-order sender-identification \
    recipient-number delivery-report content-href content-multipart \
    smil-start part-encoding smil-xml smil-refs gif-decodes text-decodes; do
	line=$(grep "^1 $c " "$tmp/checks")
	case $line in
	"1 $c ok"*) ok 0 "GIF: check ${line#1 }" ;;
	*) ok 1 "GIF: check $c passed (${line:-not run})" ;;
	esac
done
grep -q "^1 verdict accepted - mmsc-1$" "$tmp/checks"
ok $? "GIF: accepted as mmsc-1"
r=$(rsp "$tmp/gif-none")
is "$r" "status=1000 class=ok fault=0 message_id=mmsc-1 \
transaction_id=lm-mm7-gif text=Success " \
    "mm7_submit_rsp_parse reads the MMSC's SubmitRsp: $r"

[ "$(sed -n 2p "$tmp/codes")" = "none 200" ] &&
    ! grep -q "^2 .* FAIL " "$tmp/checks" &&
    grep -q "^2 3gp-boxes ok tracks vide soun" "$tmp/checks" &&
    grep -q "^2 smil-refs ok" "$tmp/checks"
ok $? "the MMSC accepts the 3GP SubmitReq: \
$(grep -c '^2 .* ok' "$tmp/checks") checks passed, \
$(grep '^2 3gp-boxes' "$tmp/checks" | cut -d' ' -f2-)"
is "$(rsp "$tmp/3gp-none")" "status=1000 class=ok fault=0 \
message_id=mmsc-2 transaction_id=lm-mm7-3gp *" \
    "and its SubmitRsp reads back (mmsc-2)"

# The MMSC can fail: each broken request is refused at its problem.
k=2
for m in $broken; do
	mut=${m%%:*}
	want=${m#*:}
	k=$((k + 1))
	code=$(grep "^$mut " "$tmp/codes" | tail -1)
	v=$(grep "^$k verdict" "$tmp/checks")
	r=$(rsp "$tmp/bad-$mut")
	is "$code|$v|$r" "$mut 500|$k verdict refused $want -|status=4004 \
class=permfail fault=1 *text=Validation error: $want: *" \
	    "broken ($mut): refused with 4004 at $want"
done
diag "the broken GIF's fault as parsed: $(rsp "$tmp/bad-gif")"

mmsc_port busy
code=$(post "$port" "$tmp/gif" "$tmp/busy" none)
is "$code $(rsp "$tmp/busy-none")" "none 500 status=3000 class=tempfail \
fault=1 *transaction_id=lm-mm7-gif*" \
    "--status 3000: a Fault with 3000, read as a temporary failure"

mmsc_port down
code=$(post "$port" "$tmp/gif" "$tmp/down" none)
is "$code $(rsp "$tmp/down-none")" \
    "none 503 status=4006 class=tempfail fault=1 *" \
    "--down: HTTP 503 and 4006, a temporary failure"
kill -USR1 "$(cat "$tmp/down.pid")"
i=0
while :; do
	code=$(post "$port" "$tmp/gif" "$tmp/up" none)
	[ "$code" = "none 200" ] || [ $i -ge 20 ] && break
	i=$((i + 1))
	sleep 0.05
done
is "$code $(rsp "$tmp/up-none")" "none 200 status=1000 class=ok *" \
    "after SIGUSR1 the MMSC is up again and accepts it"

# Delivery reports: with --report-url the MMSC posts a DeliveryReportReq
# for each message it took to a small VASP, which reads it with
# mm7_report_parse() and answers with mm7_report_rsp() (mm7_sample
# parse-report and report-rsp), as the gateway's POST /mm7 does. Its
# paths: /mm7 answers right, /bad-tid with another TransactionID,
# /reject with 4004; each request is kept as N.body, N.ctype, N.action.
mkdir "$tmp/dr"
"$py" - "$tmp/dr" "$sample" 2>"$tmp/vasp.err" <<'PY' &
import os, subprocess, sys
from http.server import BaseHTTPRequestHandler, HTTPServer
d, sample = sys.argv[1:3]
seen = [0]


class H(BaseHTTPRequestHandler):
    def log_message(self, *a):
        pass

    def do_POST(self):
        body = self.rfile.read(int(self.headers.get("Content-Length", 0)))
        seen[0] += 1
        k = "%s/%d" % (d, seen[0])
        ctype = self.headers.get("Content-Type", "")
        open(k + ".body", "wb").write(body)
        open(k + ".ctype", "w").write(ctype)
        open(k + ".action", "w").write(self.headers.get("SOAPAction", "-"))
        p = subprocess.run([sample, "parse-report", ctype], input=body,
                           capture_output=True)
        kv = dict(x.split("=", 1) for x in p.stdout.decode().splitlines()
                  if "=" in x)
        tid, ns = kv.get("transaction_id", ""), kv.get("mm7_ns", "")
        code = "1000" if p.returncode == 0 and self.path != "/reject" \
            else "4004"
        if self.path == "/bad-tid":
            tid = "not-" + tid
        rsp = subprocess.run([sample, "report-rsp", tid, code] +
                             ([ns] if ns else []), capture_output=True,
                             check=True).stdout
        self.send_response(200)
        self.send_header("Content-Type", 'text/xml; charset="utf-8"')
        self.send_header("Content-Length", str(len(rsp)))
        self.end_headers()
        self.wfile.write(rsp)


srv = HTTPServer(("127.0.0.1", 0), H)
with open(d + "/port.tmp", "w") as f:
    f.write("%d\n" % srv.server_address[1])
os.rename(d + "/port.tmp", d + "/port")
srv.serve_forever()
PY
pids="$pids $!"
wait_log "$tmp/dr/port" "[0-9]" 10
ok $? "a VASP for delivery reports listens on $(cat "$tmp/dr/port")"
vasp=http://127.0.0.1:$(cat "$tmp/dr/port")
mmsc rep --report-url "$vasp/mm7"
mmsc rep2 --report-url "$vasp/bad-tid" --report-status Deferred
mmsc rep3 --report-url "$vasp/reject" --report-status Expired

# report NAME N: post the GIF to MMSC NAME, wait for its report (the
# VASP's request N), and print the MMSC's check line and the report as
# mm7_report_parse() reads it.
report() {
	mmsc_port "$1" || return 1
	post "$port" "$tmp/gif" "$tmp/$1-sub" none >/dev/null
	wait_log "$tmp/$1.log" '"report-answered"' 10
	grep '"report-answered"' "$tmp/$1.log" | tr '\n' ' '
	echo "|$(cat "$tmp/dr/$2.ctype")|$(cat "$tmp/dr/$2.action")"
	"$sample" parse-report "$(cat "$tmp/dr/$2.ctype")" \
	    <"$tmp/dr/$2.body" | tr '\n' ' '
}
ns5="http://www.3gpp.org/ftp/Specs/archive/23_series/23.140/schema/\
REL-5-MM7-1-0"
now=$(date +%s)
out=$(report rep 1)
is "$(echo "$out" | head -1)" "*\"detail\": \"DeliveryReportRsp 1000 for \
mmsc-dr-1 (mmsc-1 Retrieved)\"*\"ok\": true*|text/xml; charset=\"utf-8\"|\"\"" \
    "--report-url: the MMSC posts a DeliveryReportReq (text/xml, \
SOAPAction \"\") and takes our DeliveryReportRsp 1000"
r=$(echo "$out" | tail -1)
is "$r" "transaction_id=mmsc-dr-1 message_id=mmsc-1 \
recipient=447700900999 sender=84444 status=Retrieved final=1 delivered=1 \
date=* text=as asked by --report-status mm7_ns=$ns5 mm7_version=5.3.0 " \
    "mm7_report_parse reads the MMSC's report: for mmsc-1 and the \
SubmitReq's recipient, Retrieved, final and delivered"
d=${r#*date=}
d=${d%% *}
[ "$d" -ge $((now - 60)) ] && [ "$d" -le $((now + 60)) ]
ok $? "its Date is now, in UTC ($d, now $now)"

out=$(report rep2 2)
is "$out" "*\"detail\": \"TransactionID *not-mmsc-dr-1*, not *mmsc-dr-1*\"*\
\"ok\": false*status=Deferred final=0 delivered=0 *" \
    "--report-status Deferred: not final; an answer with another \
TransactionID is caught"
out=$(report rep3 3)
is "$out" "*\"detail\": \"StatusCode *4004* (Validation error)\"*\
\"ok\": false*status=Expired final=1 delivered=0 *" \
    "--report-status Expired: final, not delivered; an answer of 4004 is \
caught"

for f in main busy down rep rep2 rep3 vasp; do
	if [ -s "$tmp/$f.err" ]; then
		diag "mmsc $f stderr:" "$(cat "$tmp/$f.err")"
	fi
done
done_testing
