# PDUs through tshark's dissectors without a network: a synthetic
# capture with the PDU as the body of an HTTP POST (the MMSE dissector)
# or as a WDP datagram from 9200 to 2948 (WSP, WBXML). Used by
# mms_tshark.sh (as a program), wapd_mms.py and gateway_mm1.py.
#   python3 tshark_lib.py pcap http|wdp IN OUT
import os
import struct
import subprocess
import sys

MMS = "application/vnd.wap.mms-message"


def _csum(b):
    if len(b) % 2:
        b += b"\0"
    s = sum(struct.unpack("!%dH" % (len(b) // 2), b))
    s = (s >> 16) + (s & 0xFFFF)
    s += s >> 16
    return (~s) & 0xFFFF


def _ip(proto, src, dst, payload):
    h = struct.pack("!BBHHHBBH4s4s", 0x45, 0, 20 + len(payload), 1,
                    0x4000, 64, proto, 0, bytes(src), bytes(dst))
    h = h[:10] + struct.pack("!H", _csum(h)) + h[12:]
    return b"\x02\0\0\0\0\x02\x02\0\0\0\0\x01\x08\x00" + h + payload


def _tcp(sport, dport, seq, ack, flags, payload):
    return struct.pack("!HHIIBBHHH", sport, dport, seq, ack, 5 << 4,
                       flags, 65535, 0, 0) + payload


def pcap(kind, body, out):
    """body as an HTTP POST (kind "http") or a WDP datagram ("wdp")."""
    C, S = [127, 0, 0, 1], [127, 0, 0, 2]
    if kind == "http":
        req = (b"POST /mms HTTP/1.1\r\nHost: mmsc.invalid\r\n"
               b"Content-Type: " + MMS.encode() + b"\r\n"
               b"Content-Length: %d\r\n\r\n" % len(body)) + body
        fr = [_ip(6, C, S, _tcp(40000, 80, 1000, 0, 0x02, b"")),
              _ip(6, S, C, _tcp(80, 40000, 5000, 1001, 0x12, b"")),
              _ip(6, C, S, _tcp(40000, 80, 1001, 5001, 0x10, b""))]
        seq = 1001
        for i in range(0, len(req), 1400):
            seg = req[i:i + 1400]
            last = i + 1400 >= len(req)
            fr.append(_ip(6, C, S, _tcp(40000, 80, seq, 5001,
                                        0x18 if last else 0x10, seg)))
            seq += len(seg)
    else:
        fr = [_ip(17, C, S, struct.pack("!HHHH", 9200, 2948, 8 + len(body),
                                        0) + body)]
    with open(out, "wb") as f:
        f.write(struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 65535, 1))
        for n, x in enumerate(fr):
            f.write(struct.pack("<IIII", 1700000000, n * 1000, len(x),
                                len(x)))
            f.write(x)


def dissect(tmp, name, body, kind="http"):
    """tshark's tree of body, and what it found malformed or warned of."""
    cap = os.path.join(tmp, name + ".pcap")
    pcap(kind, body, cap)
    opts = ["-n", "-r", cap, "-o", "tcp.desegment_tcp_streams:TRUE",
            "-o", "http.desegment_body:TRUE"]
    env = dict(os.environ, HOME=tmp)	# no user Wireshark profile
    tree = subprocess.run(["tshark"] + opts + ["-V"], capture_output=True,
                          text=True, errors="replace", env=env).stdout
    bad = subprocess.run(["tshark"] + opts + [
        "-Y", '_ws.malformed || _ws.expert.severity >= "Warning"',
        "-T", "fields", "-e", "_ws.expert.message"], capture_output=True,
        text=True, errors="replace", env=env).stdout.strip()
    if "Malformed" in tree:
        bad += " Malformed"
    return tree, bad


if __name__ == "__main__":
    if len(sys.argv) != 5 or sys.argv[1] != "pcap":
        sys.exit("usage: tshark_lib.py pcap http|wdp IN OUT")
    with open(sys.argv[3], "rb") as f:
        pcap(sys.argv[2], f.read(), sys.argv[4])
