#!/bin/sh
# The Kannel hooks (gateway/kannel.c) against Debian's Kannel 1.4.5:
# bearerbox and smsbox on loopback, fakesmsc as the carrier's SMSC, and
# tests/integ/kannel_hook standing in for the gateway's /kannel/mo and
# /kannel/dlr. An MO goes through Kannel to our get-url (7-bit and
# UCS-2) and post-url, our reply comes back to the handset, and an MT
# goes out through sendsms with its delivery reports. Needs the kannel
# and kannel-extras packages: skip without them, fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

. "$top_srcdir/tests/integ/kannel_lib.sh"

mkfifo "$tmp/hook.in"
"$top_builddir/tests/integ/kannel_hook" "$hook" \
    "http://lm:secret@127.0.0.1:$sendsms/cgi-bin/sendsms" \
    <"$tmp/hook.in" >"$tmp/hook.out" 2>"$tmp/hook.err" &
pids="$!"
exec 3>"$tmp/hook.in"
wait_log "$tmp/hook.out" '"listening"' 5
ok $? "the hook listens on 127.0.0.1:$hook"

up "get-url = \"http://127.0.0.1:$hook/kannel/mo?$moq\""
ok $? "bearerbox, smsbox and fakesmsc are up"

# 1. A 7-bit MO to get-url, the reply back to the handset.
mo "+447700900123" 1234 text "LIST all"
wait_log "$tmp/hook.out" '"event":"mo"' 10
grep '"event":"mo"' "$tmp/hook.out" | head -1 | grep -q \
    '"from":"+447700900123","to":"1234","smsc":"carrier","coding":0,"charset":"UTF-8","method":"get","text":"LIST all"'
ok $? "get-url: from %p, to %P, text %b, smsc %i, coding 0, UTF-8"
wait_log "$tmp/fakesmsc.out" "You said: LIST" 10
grep -q "1234 +447700900123 text You said: LIST all" "$tmp/fakesmsc.out"
ok $? "the reply reaches the handset as 7-bit text"

# 2. A UCS-2 MO: charset=UTF-16BE, coding=2, raw octets (%b).
mo "+447700900123" 1234 ucs2 \
    "%00S%00E%00N%00D%00%20%00%E7%00a%00%20%20%AC%D8%3D%DE%00"
wait_log "$tmp/hook.out" 'SEND' 10
grep '"event":"mo"' "$tmp/hook.out" | grep -q \
    '"coding":2,"charset":"UTF-16BE","method":"get","text":"SEND ça €😀"'
ok $? "a UCS-2 MO arrives as UTF-16BE octets and decodes to UTF-8"

# 3. A reply that needs UCS-2: X-Kannel-Coding: 2.
mo "+447700900123" 1234 text "UCS"
wait_log "$tmp/fakesmsc.out" "ucs-2 %00R%00%E9" 10
grep -q "1234 +447700900123 ucs-2 %00R%00%E9%00p%00o%00n%00s%00e%00+%00%E7%00a%00+%00v%00a%00+%D8%3D%DE%00>" \
    "$tmp/fakesmsc.out"
ok $? "a reply with é ç 😀 goes back as UCS-2 (X-Kannel-Coding: 2)"
grep -q "1234 +447700900123 ucs-2 %00Y%00o%00u.*%00%E7%00a%00++%AC%D8%3D%DE%00>" \
    "$tmp/fakesmsc.out"
ok $? "so does the echo of the UCS-2 MO, surrogate pair and all"

# 4. An empty reply sends nothing (omit-empty).
sent0=$(count "$tmp/access.log" "Sent SMS")
mo "+447700900123" 1234 text "EMPTY"
wait_log "$tmp/hook.out" '"text":"EMPTY"' 10
mo "+447700900123" 1234 text "after empty"
wait_log "$tmp/fakesmsc.out" "You said: after empty" 10
[ "$(count "$tmp/access.log" "Sent SMS")" -eq $((sent0 + 1)) ]
ok $? "an empty reply sends no SMS (omit-empty = true)"

# 5. An MT through sendsms, and its delivery reports to our dlr-url.
echo "send +447700900999 Your message is ready: http://lm.example/m/7" >&3
wait_log "$tmp/hook.out" '"event":"sent"' 10
grep -q '"event":"sent","id":"d1","status":202' "$tmp/hook.out"
ok $? "sendsms accepts the MT (202)"
wait_log "$tmp/fakesmsc.out" "lm.example" 10
grep -q "1234 +447700900999 text Your message is ready: http://lm.example/m/7" \
    "$tmp/fakesmsc.out"
ok $? "the MT reaches the SMSC"
wait_log "$tmp/hook.out" '"event":"dlr"' 10
grep -q '"event":"dlr","id":"d1","type":8' "$tmp/hook.out"
ok $? "its smsc-ack report reaches /kannel/dlr with our delivery id"
wait_log "$tmp/hook.out" '"id":"d1","type":1' 10
grep -q '"event":"dlr","id":"d1","type":1,"name":"delivered","final":1,"to":"+447700900999"' \
    "$tmp/hook.out"
ok $? "then the delivered report, final, for +447700900999"
grep '"event":"dlr","id":"d1"' "$tmp/hook.out" | grep -vq '"secret":"hook-s3cret"'
[ $? -ne 0 ]
ok $? "each report keeps the dlr-url's secret= (livemail-gateway(8))"
printf 'send +447700900999 Tr\303\250s bien \303\247a\n' >&3
wait_log "$tmp/hook.out" '"id":"d2","status":202' 10
wait_log "$tmp/fakesmsc.out" "ucs-2 %00T%00r%00%E8%00s" 10
ok $? "a UCS-2 MT (charset=UTF-8&coding=2) reaches the SMSC as UCS-2"

# 6. A WAP Push SI as binary SMS through sendsms: coding=1, udh=.
echo "push +447700900999 http://lm.example/m/7" >&3
wait_log "$tmp/hook.out" '"id":"d3","status":202' 10
wait_log "$tmp/fakesmsc.out" "udh %06%05%04%0B%84%23%F0" 10
grep "udh %06%05%04%0B%84%23%F0" "$tmp/fakesmsc.out" | grep -q \
    "1234 +447700900999 udh %06%05%04%0B%84%23%F0 data %01%06%03%AE%AF%82%02%05j%00E%C6%0C%03lm.example%2Fm%2F7%00"
ok $? "a WAP Push SI goes out as 8-bit data under UDH 06 05 04 0B 84 23 F0"

# 7. post-url with X-Kannel headers.
# Stop all but the hook (the last pid), newest first.
kannel_again "$(echo $pids | awk '{ print $NF }')" \
    "http://127.0.0.1:$hook/kannel/mo"
mo "+447700900123" 1234 ucs2 "%00H%00E%00L%00P%00%20%00%E7"
wait_log "$tmp/hook.out" '"method":"post"' 10
grep '"method":"post"' "$tmp/hook.out" | grep -q \
    '"from":"+447700900123","to":"1234","smsc":"carrier","coding":2,"charset":"UTF-16BE","method":"post","text":"HELP ç"'
ok $? "post-url: X-Kannel-From/To/SMSC/Coding and a UTF-16BE body"
wait_log "$tmp/fakesmsc.out" "ucs-2 %00Y%00o%00u" 10
ok $? "and the reply goes back (UCS-2, for the ç)"

if [ $failures -gt 0 ]; then
	diag "hook:" "$(cat "$tmp/hook.out")"
	diag "fakesmsc:" "$(cat "$tmp/fakesmsc-get.out" "$tmp/fakesmsc.out" 2>/dev/null | tail -20)"
fi
echo quit >&3
done_testing
