# Compares two LCM logs' payloads per channel (in order) on the flight channels.
import struct, sys, hashlib, collections
def read(path):
    out = collections.defaultdict(list)
    with open(path, 'rb') as f:
        data = f.read()
    i = 0
    while i + 28 <= len(data):
        sync, ev, ut, clen, dlen = struct.unpack('>IqqII', data[i:i+28])
        assert sync == 0xEDA1DA01
        ch = data[i+28:i+28+clen].decode()
        payload = data[i+28+clen:i+28+clen+dlen]
        out[ch].append(payload)
        i += 28 + clen + dlen
    return out
a, b = read(sys.argv[1]), read(sys.argv[2])
keep = lambda c: c.startswith('SWARM_') and 'STATUS' not in c and c not in ('SWARM_TICK', 'SWARM_RUN_INFO')
chans = sorted(c for c in set(a) | set(b) if keep(c))
bad = 0
for c in chans:
    ha = hashlib.sha256(b''.join(a.get(c, []))).hexdigest()[:12]
    hb = hashlib.sha256(b''.join(b.get(c, []))).hexdigest()[:12]
    same = ha == hb
    bad += not same
    print(f"{c:20s} {len(a.get(c,[])):6d} {len(b.get(c,[])):6d} {'identical' if same else 'DIFFERENT'} {ha}")
print("channels compared:", len(chans), "different:", bad)
sys.exit(1 if bad else 0)
