#!/usr/bin/env python3
"""Lists the GPU code a binary carries: the SM of every cubin embedded in it, with counts.
CUDA 11.8's cuobjdump stops at an sm_90 image, so this reads the fat binaries itself: their
entries' headers name each image's kind and SM, whether the image is stored compressed (as
scripts/cuda/nvcc.sh asks) or not. A binary without fat-binary containers (a bare cubin) is read
as CUDA ELF.

Usage: scripts/cuda/cubin_archs.py FILE...   (exit 1 if a file holds no cubin)
"""
import struct
import sys
from collections import Counter

FATBIN_MAGIC = struct.pack("<I", 0xBA55ED50)
ENTRY_PTX, ENTRY_ELF = 1, 2
ELF_MAGIC = b"\x7fELF"
EM_CUDA = 190


def fatbin_archs(data):
    """Cubins by SM from the entries of every fat-binary container: a 16-byte header (magic,
    version, header size, size of the entries), then each entry's header (kind u16, header size
    u32 at 4, padded payload size u32 at 8, SM u32 at 28) followed by its payload."""
    archs = Counter()
    at = data.find(FATBIN_MAGIC)
    while at >= 0:
        header_size = struct.unpack_from("<H", data, at + 6)[0]
        size = struct.unpack_from("<Q", data, at + 8)[0]
        entry, end = at + header_size, min(at + header_size + size, len(data))
        while entry + 32 <= end:
            kind = struct.unpack_from("<H", data, entry)[0]
            entry_size = struct.unpack_from("<I", data, entry + 4)[0]
            payload = struct.unpack_from("<I", data, entry + 8)[0]
            if entry_size < 32:
                break
            if kind == ENTRY_ELF:
                archs["sm_%d" % struct.unpack_from("<I", data, entry + 28)[0]] += 1
            entry += entry_size + payload
        at = data.find(FATBIN_MAGIC, max(at + 1, end))
    return archs


def elf_archs(data):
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


def cubin_archs(data):
    return fatbin_archs(data) if data.find(FATBIN_MAGIC) >= 0 else elf_archs(data)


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
