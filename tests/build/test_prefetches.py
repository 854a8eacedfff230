#!/usr/bin/env python3
"""The prefetches hgl asks for are in the library (x86-64).

A function made of prefetches alone passes with GCC for one without
effects, and its calls that were not inlined early are deleted: for a
while the library held no prefetch instruction at all, and nothing but a
benchmark could tell.  This reads the library's code (objdump) and checks
that each function that asks the cache ahead holds prefetch instructions:
the tiny stage and the pixel loop (hgl_raster_planned, raster_body), the
gather of glDrawElements' elements (gather_job) and the set-up's request
for indexed vertices (prepare).  Elsewhere (another CPU, no objdump) it is
skipped.
Usage: test_prefetches.py LIBHGL.so
"""
import platform
import re
import shutil
import subprocess
import sys

# Each site, by the functions it may end up in (unoptimized, raster_tiny is
# not inlined into hgl_raster_planned).
WANTED = [("hgl_raster_planned", "raster_tiny"), ("raster_body",), ("gather_job",), ("prepare",)]


def main():
    if platform.machine() not in ("x86_64", "AMD64") or not shutil.which("objdump"):
        print("skipped: not x86-64, or no objdump")
        return 77
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", sys.argv[1]], check=True,
                         capture_output=True, text=True).stdout
    found, fn = {}, None
    for line in out.splitlines():
        m = re.match(r"^[0-9a-f]+ <([^>]+)>:$", line)
        if m:
            fn = m.group(1).split(".")[0]  # (GCC's clones: raster_body.constprop.0)
        elif fn and re.search(r"\bprefetch", line):
            found[fn] = found.get(fn, 0) + 1
    print("prefetch instructions by function: %s" % sorted(found.items()))
    missing = [" or ".join(site) for site in WANTED if not any(f in found for f in site)]
    if missing:
        print("no prefetch left in: %s" % ", ".join(missing))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
