#!/bin/sh
# MM7 SubmitReq (core/mm7.c, written by tests/integ/mm7_sample with a
# real animated GIF and a real 3GP) posted over HTTP on loopback to
# tests/integ/mmsc.py, a test MMSC that checks the SOAP envelope and the
# MIME structure strictly and decodes the media; its answers are read
# back with mm7_submit_rsp_parse(). Broken requests show that the MMSC
# refuses what is wrong; --status and --down show the failure classes.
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

for f in main busy down; do
	if [ -s "$tmp/$f.err" ]; then
		diag "mmsc $f stderr:" "$(cat "$tmp/$f.err")"
	fi
done
done_testing
