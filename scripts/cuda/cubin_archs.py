#!/usr/bin/env python3
"""Lists the GPU code a binary carries: the SM of every cubin (CUDA ELF) embedded in it, with
counts. CUDA 11.8's cuobjdump stops at an sm_90 image, so this reads the fat binaries itself.

Usage: scripts/cuda/cubin_archs.py FILE...   (exit 1 if a file holds no cubin)
"""
import struct
import sys
from collections import Counter

ELF_MAGIC = b"\x7fELF"
EM_CUDA = 190


def cubin_archs(data):
    archs = Counter()
    at = data.find(ELF_MAGIC)
    while at >= 0:
        header = data[at:at + 52]
        if len(header) == 52 and header[4] == 2:  # 64-bit ELF
            machine = struct.unpack_from("<H", header, 18)[0]
            if machine == EM_CUDA:
                flags = struct.unpack_from("<I", header, 48)[0]
                # The SM sits in the flags' low byte in ABI version 7 (relocatable objects of
                # CUDA 11.8) and in the next byte in version 8 (linked images).
                abi_version = header[8]
                sm = flags & 0xFF if abi_version <= 7 else (flags >> 8) & 0xFF
                archs["sm_%d" % sm] += 1
        at = data.find(ELF_MAGIC, at + 1)
    return archs


def main(paths):
    status = 0
    for path in paths:
        with open(path, "rb") as f:
            archs = cubin_archs(f.read())
        listing = ", ".join("%s x%d" % (a, n) for a, n in sorted(archs.items())) or "no cubin"
        print("%s: %s" % (path, listing))
        if not archs:
            status = 1
    return status


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1:]))
