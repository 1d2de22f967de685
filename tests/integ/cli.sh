#!/bin/sh
# livemail(1) and the common flags of every program: usage, -n, config
# errors with file:line, user, character and db commands.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
tmp=$(mktemp -d /tmp/lm-cli.XXXXXX) || exit 1
trap 'rm -rf "$tmp"' EXIT
D="$tmp/data"

for p in livemail livemail-wapd livemail-gateway livemail-renderd; do
	"$B/$p" -Z >"$tmp/out" 2>"$tmp/err"
	rc=$?
	grep -q "^usage: $p" "$tmp/err"
	ok $(( rc != 2 || $? )) "$p: a bad flag prints usage and exits 2"
	"$B/$p" -n >"$tmp/out" 2>"$tmp/err"
	rc=$?
	grep -q "configuration OK" "$tmp/err"
	ok $(( rc != 0 || $? )) "$p -n: defaults with no file are OK"
	"$B/$p" -n -f "$top_srcdir/etc/livemail.conf" 2>"$tmp/err"
	ok $? "$p -n -f etc/livemail.conf accepts the sample"
	for h in -h --help; do
		"$B/$p" $h >"$tmp/out" 2>"$tmp/err"
		rc=$?
		grep -q "^usage: $p" "$tmp/out" && [ ! -s "$tmp/err" ]
		ok $(( rc != 0 || $? )) "$p $h: usage on stdout, exit 0"
	done
done
"$B/livemail-renderd" -w 0 -n 2>"$tmp/err"
ok $(( $? != 2 )) "livemail-renderd -w 0 is a usage error"

printf 'wapd {\n\tlisten 127.0.0.1:8080\n\tmax-body 12Q\n}\n' >"$tmp/bad.conf"
"$B/livemail-wapd" -n -f "$tmp/bad.conf" 2>"$tmp/err"
rc=$?
grep -q "$tmp/bad.conf:3: max-body: \"12Q\" is not a size" "$tmp/err"
ok $(( rc != 1 || $? )) "a broken config is refused with file:line and reason"
diag "$(cat "$tmp/err")"
"$B/livemail-wapd" -n -f "$tmp/missing.conf" 2>"$tmp/err"
rc=$?
grep -q "missing.conf" "$tmp/err"
ok $(( rc != 1 || $? )) "a missing config file is named"
"$B/livemail-wapd" -n -u "ftp://x" 2>"$tmp/err"
ok $(( $? != 1 )) "-u with a bad URL is refused"
"$B/livemail-wapd" -n -l "nonsense" 2>"$tmp/err"
grep -q -- "-l nonsense" "$tmp/err"
ok $? "-l with a bad address is refused, naming the flag"

# Help on stdout, exit 0, in every form livemail(1) gives.
for h in "--help" "-h" "help"; do
	"$B/livemail" $h >"$tmp/out" 2>"$tmp/err"
	rc=$?
	grep -q "^usage: livemail" "$tmp/out" && grep -q "livemail say " "$tmp/out"
	ok $(( rc || $? || $(wc -c <"$tmp/err") )) "livemail $h: usage on stdout, exit 0"
done
for h in "help say" "say --help" "say -h" "user add --help" "help character"; do
	"$B/livemail" -D "$tmp/none" $h >"$tmp/out" 2>"$tmp/err"
	rc=$?
	set -- $h
	[ "$1" = help ] && c=$2 || c=$1
	grep -q "^usage: livemail $c " "$tmp/out"
	ok $(( rc || $? || $(wc -c <"$tmp/err") )) "livemail $h: its usage on stdout, exit 0"
done
[ ! -e "$tmp/none" ]
ok $? "help opens no store"
"$B/livemail" help bogus >/dev/null 2>"$tmp/err"
ok $(( $? != 2 )) "help of an unknown command exits 2"

"$B/livemail" -D "$D" bogus 2>"$tmp/err"
ok $(( $? != 2 )) "unknown command exits 2"
"$B/livemail" -D "$D" db migrate >"$tmp/out" 2>"$tmp/err"
grep -q "^schema version [0-9]" "$tmp/out"
ok $? "db migrate prints the schema version"
grep -q "created a new, empty store $D/livemail.db" "$tmp/err"
ok $? "a new empty store is told on stderr"
"$B/livemail" -D "$D" db migrate >"$tmp/out" 2>"$tmp/err"
ok $(( $? || $(wc -c <"$tmp/err") )) "an existing store is opened silently"
"$B/livemail" -D "$D" db check >"$tmp/out"
ok $? "db check of a new database"

id=$("$B/livemail" -D "$D" user add --msisdn +385911234567 --pin 4321)
ok $(( $? != 0 )) "user add"
[ "$id" = 1 ]
ok $? "user add prints the new id"
"$B/livemail" -D "$D" user add --msisdn +385911234567 --pin 9999 2>"$tmp/err"
ok $(( $? != 2 )) "duplicate user is refused with 2"
"$B/livemail" -D "$D" user add --msisdn 0911234567 --pin 4321 2>"$tmp/err"
rc=$?
grep -q -- "--msisdn 0911234567" "$tmp/err"
ok $(( rc != 2 || $? )) "non-E.164 msisdn refused, naming it"
"$B/livemail" -D "$D" user add --msisdn +385911234568 --pin 12 2>"$tmp/err"
ok $(( $? != 2 )) "short PIN refused"
"$B/livemail" -D "$D" user add --msisdn +385911234569 --pin 1234 \
    --email a@example.org 2>"$tmp/err"
ok $(( $? != 2 )) "e-mail without password refused"
"$B/livemail" -D "$D" user add --msisdn +385911234569 --pin 1234 \
    --email a@example.org --password 'correct horse' >/dev/null
ok $? "user add with e-mail and password"
"$B/livemail" -D "$D" user list >"$tmp/out"
grep -q "+385911234567" "$tmp/out" && grep -q "a@example.org" "$tmp/out"
ok $? "user list shows both users"
grep -q "argon2" "$D/livemail.db" && ! grep -q "correct horse" "$D/livemail.db"
ok $? "secrets are stored as Argon2 hashes only"

printf '8.3 10 10\n' >"$tmp/mask.txt"
printf 'not really a photo' >"$tmp/photo.jpg"
"$B/livemail" -D "$D" character add --owner +385911234567 --name Ann \
    --photo "$tmp/nope.jpg" --mask "$tmp/mask.txt" 2>"$tmp/err"
rc=$?
grep -q "nope.jpg" "$tmp/err"
ok $(( rc != 2 || $? )) "character add names a missing photo"
"$B/livemail" -D "$D" character add --owner +385000000000 --name Ann \
    --photo "$tmp/photo.jpg" --mask "$tmp/mask.txt" 2>"$tmp/err"
ok $(( $? != 2 )) "character add with an unknown owner exits 2"
"$B/livemail" -D "$D" character add --owner +385911234567 --name Ann 2>/dev/null
ok $(( $? != 2 )) "character add without photo and mask is a usage error"
"$B/livemail" -D "$D" character add --owner +385911234567 --name Ann \
    --photo "$tmp/photo.jpg" --mask "$tmp/mask.txt" --voice klingon \
    2>"$tmp/err"
rc=$?
grep -q "voice klingon: unknown voice" "$tmp/err"
ok $(( rc != 2 || $? )) "character add --voice klingon exits 2 naming it"
demo=$top_srcdir/data/demo
id=$("$B/livemail" -D "$D" character add --owner +385911234567 --name Eva \
    --photo "$demo/astronaut.jpg" --mask "$demo/astronaut.mask" \
    --voice en+f3 2>"$tmp/err")
ok $? "character add --voice en+f3" "$(cat "$tmp/err")"
tok=$("$B/livemail" -D "$D" send --from +385911234567 --character "$id" \
    --text "Hello" 2>"$tmp/err")
python3 - "$D/livemail.db" "$id" "$tok" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
c = db.execute("SELECT voice FROM character WHERE id = ?", (sys.argv[2],)).fetchone()
m = db.execute("SELECT voice FROM message WHERE token = ?", (sys.argv[3],)).fetchone()
sys.exit(0 if c == ("en+f3",) and m == ("en+f3",) else 1)
PY
ok $? "the character keeps its voice, and a send without --voice uses it"
"$B/livemail" -D "$D" db check >"$tmp/out"
ok $? "db check after the commands"

done_testing
