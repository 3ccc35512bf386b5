"""The generated message types (lcm-gen -p, package swarmmsg), found by the
8-byte fingerprint every LCM message starts with: a log is decoded by the
types' own decode(), whatever its channel names."""
import swarmmsg

TYPES = [getattr(swarmmsg, name) for name in dir(swarmmsg) if name.endswith("_t")]
_BY_FINGERPRINT = {t._get_packed_fingerprint(): t for t in TYPES}


def type_of(data):
    """The message type whose fingerprint `data` starts with, or None."""
    return _BY_FINGERPRINT.get(bytes(data[:8]))


def decode(data):
    """The decoded message, or None when no swarmmsg type has its fingerprint."""
    t = type_of(data)
    return t.decode(data) if t else None
