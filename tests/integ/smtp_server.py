#!/usr/bin/env python3
# The relay for tests/integ/smtp_aiosmtpd.sh: Debian's aiosmtpd on
# 127.0.0.1 saving each message as SPOOL/N.eml with its envelope in
# SPOOL/N.json. RCPT refuse@... gets a 550, slow@... a reply 2 s late.
# With a second port, a relay there refuses EHLO (502) so HELO is used.
# Prints "ready" when both listen; SIGTERM stops it.
# Usage: smtp_server.py PORT SPOOL [HELO-ONLY-PORT]
import asyncio
import json
import os
import signal
import sys
import threading

from aiosmtpd.controller import Controller


class Handler:
    def __init__(self, spool, tag):
        self.spool = spool
        self.tag = tag

    async def handle_RCPT(self, server, session, envelope, address,
                          rcpt_options):
        if address.startswith("refuse@"):
            return "550 5.1.1 <%s>: Recipient address rejected" % address
        if address.startswith("slow@"):
            await asyncio.sleep(2)
        envelope.rcpt_tos.append(address)
        return "250 OK"

    async def handle_DATA(self, server, session, envelope):
        n = len([f for f in os.listdir(self.spool) if f.endswith(".eml")])
        n += 1
        base = os.path.join(self.spool, "%d" % n)
        with open(base + ".eml.tmp", "wb") as f:
            f.write(envelope.original_content)
        with open(base + ".json", "w") as f:
            json.dump({"mail_from": envelope.mail_from,
                       "rcpt_tos": envelope.rcpt_tos,
                       "mail_options": envelope.mail_options,
                       "helo": session.host_name,
                       "relay": self.tag}, f)
        os.rename(base + ".eml.tmp", base + ".eml")
        return "250 2.0.0 Ok: queued as %d" % n


class HeloOnly(Handler):
    async def handle_EHLO(self, server, session, envelope, hostname,
                          responses):
        return ["502 5.5.2 Error: command not recognized"]


def main():
    port, spool = int(sys.argv[1]), sys.argv[2]
    os.makedirs(spool, exist_ok=True)
    relays = [Controller(Handler(spool, "esmtp"), hostname="127.0.0.1",
                         port=port)]
    if len(sys.argv) > 3:
        relays.append(Controller(HeloOnly(spool, "helo"),
                                 hostname="127.0.0.1",
                                 port=int(sys.argv[3])))
    for r in relays:
        r.start()
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *a: stop.set())
    signal.signal(signal.SIGINT, lambda *a: stop.set())
    print("ready", flush=True)
    while not stop.wait(0.2):
        pass
    for r in relays:
        r.stop()


main()
