#!/usr/bin/env python3
"""The prefetches hgl asks for are in the library (x86-64).

A function made of prefetches alone passes with GCC for one without
effects, and its calls that were not inlined early are deleted: for a
while the library held no prefetch instruction at all, and nothing but a
benchmark could tell.  This reads the library's code (objdump) and checks
that each function that asks the cache ahead holds prefetch instructions:
the pixel loop (raster_body), the gather of glDrawElements' elements
(gather_job), the set-up's request for indexed vertices (prepare), and
the threads' requests for the set-ups they draw and, as PREFETCHW, for the
slots they write (raster_job, setup_chunk).  (A small box's rows are not
asked for: that was slower.)  Elsewhere (another CPU, no objdump) it is
skipped.
Usage: test_prefetches.py LIBHGL.so
"""
import platform
import re
import shutil
import subprocess
import sys

# Each site, by the functions it may end up in (unoptimized, setup_chunk is
# not inlined into raster_job), and the instructions that it asks with.
ANY, WRITE = r"\bprefetch", r"\bprefetchw\b"
WANTED = [(("raster_body",), ANY),
          (("gather_job",), ANY), (("prepare",), ANY), (("raster_job",), ANY),
          (("raster_job", "setup_chunk"), WRITE)]


def main():
    if platform.machine() not in ("x86_64", "AMD64") or not shutil.which("objdump"):
        print("skipped: not x86-64, or no objdump")
        return 77
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", sys.argv[1]], check=True,
                         capture_output=True, text=True).stdout
    found, fn = {}, None  # (function, instruction): count
    for line in out.splitlines():
        m = re.match(r"^[0-9a-f]+ <([^>]+)>:$", line)
        if m:
            fn = m.group(1).split(".")[0]  # (GCC's clones: raster_body.constprop.0)
            continue
        m = re.search(r"\b(prefetch[a-z0-9]*)\b", line)
        if fn and m:
            found[(fn, m.group(1))] = found.get((fn, m.group(1)), 0) + 1
    print("prefetch instructions by function: %s" % sorted(found.items()))
    missing = [" or ".join(fns) + (" (PREFETCHW)" if insn == WRITE else "")
               for fns, insn in WANTED
               if not any(f == fn and re.search(insn, i) for (fn, i) in found for f in fns)]
    if missing:
        print("no prefetch left in: %s" % ", ".join(missing))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
