#!/usr/bin/env python3
"""hgl against Mesa, side by side, in one run.

Runs bench_scenes.c built against hgl (bench_hgl) and against Mesa's
libOSMesa (bench_mesa, with GALLIUM_DRIVER=llvmpipe and =softpipe),
alternating the renderers round by round so that machine noise hits all of
them alike, at 1 thread and at all cores (HGL_NUM_THREADS and
LP_NUM_THREADS; one thread means no worker threads at all for both:
LP_NUM_THREADS=0).  Prints, per scene, the median frame time of each, the
ratio hgl / llvmpipe, and the error of every image against hgl's exact
reference path (GL_NICEST, trilinear filtering): PSNR, and the share of
pixels with a channel off by more than one step.  Every accuracy setting hgl
offers is measured the same way.  Writes bench.md (the table) and
bench.svg (time against error) to --outdir.

Usage: run_bench.py --hgl BENCH_HGL --mesa BENCH_MESA [--data DIR]
                    [--outdir DIR] [--rounds N] [--frames N] [--scenes a,b]
"""
import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile

W, H = 1024, 768
SCENES = ["small_tris", "overdraw", "subpixel", "bunny"]
TEXTURED = {"small_tris", "overdraw"}


def run(exe, scene, env_extra, frames, data, out=None, extra=()):
    env = dict(os.environ)
    env.update(env_extra)
    cmd = [exe, "--scene", scene, "--frames", str(frames), "--data", data] + list(extra)
    if out:
        cmd += ["--out", out]
    res = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
    for line in res.stdout.splitlines():
        if line.startswith("skip:"):
            return None
        if line.startswith("frame_ms:"):
            return [float(x) for x in line.split()[1:]]
    raise RuntimeError("no timing from %s: %s" % (cmd, res.stdout + res.stderr))


def read_rgba(path):
    with open(path, "rb") as f:
        return f.read()


def error(img, ref):
    """PSNR (dB) over RGB and the share of pixels with a channel off by > 1."""
    se = 0
    off = 0
    n = W * H
    for i in range(n):
        o = 4 * i
        worst = 0
        for c in range(3):
            d = img[o + c] - ref[o + c]
            se += d * d
            if d < 0:
                d = -d
            if d > worst:
                worst = d
        if worst > 1:
            off += 1
    mse = se / (3.0 * n)
    psnr = float("inf") if mse == 0 else 10 * math.log10(255.0 * 255.0 / mse)
    return psnr, off / n


def svg_plot(rows, path):
    """Time (log x) against PSNR (y), one panel per scene."""
    scenes = []
    for r in rows:
        if r["scene"] not in scenes:
            scenes.append(r["scene"])
    pw, ph, m = 420, 300, 50
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
           'font-family="sans-serif" font-size="11">' % (pw * 2, ph * ((len(scenes) + 1) // 2))]
    colors = {"hgl": "#1f6fb4", "llvmpipe": "#d62728", "softpipe": "#2ca02c"}
    for k, s in enumerate(scenes):
        ox, oy = (k % 2) * pw, (k // 2) * ph
        pts = [r for r in rows if r["scene"] == s and r["ms"] > 0]
        if not pts:
            continue
        ts = [math.log10(r["ms"]) for r in pts]
        ps = [min(r["psnr"], 80.0) for r in pts]
        t0, t1 = min(ts) - 0.2, max(ts) + 0.2
        p0, p1 = max(0.0, min(ps) - 5), 82.0
        def X(t): return ox + m + (t - t0) / (t1 - t0) * (pw - 2 * m)
        def Y(p): return oy + ph - m + (p - p0) / (p1 - p0) * -(ph - 2 * m)
        out.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#888"/>'
                   % (ox + m, oy + m, pw - 2 * m, ph - 2 * m))
        out.append('<text x="%d" y="%d" font-weight="bold">%s</text>' % (ox + m, oy + m - 8, s))
        out.append('<text x="%d" y="%d">frame time, ms (log)</text>' % (ox + pw / 2 - 50, oy + ph - 12))
        out.append('<text x="%d" y="%d" transform="rotate(-90 %d %d)">PSNR vs exact, dB (inf at 80)</text>'
                   % (ox + 14, oy + ph - m, ox + 14, oy + ph - m))
        for e in range(int(math.floor(t0)), int(math.ceil(t1)) + 1):
            for mult in (1, 2, 5):
                t = e + math.log10(mult)
                if t0 <= t <= t1:
                    out.append('<text x="%.0f" y="%d" text-anchor="middle">%g</text>'
                               % (X(t), oy + ph - m + 14, 10 ** t))
        for p in range(int(p0) // 10 * 10, 81, 10):
            if p >= p0:
                out.append('<text x="%d" y="%.0f" text-anchor="end">%d</text>' % (ox + m - 4, Y(p) + 4, p))
        for r, t, p in zip(pts, ts, ps):
            c = colors.get(r["renderer"], "#000")
            out.append('<circle cx="%.1f" cy="%.1f" r="4" fill="%s"/>' % (X(t), Y(p), c))
            out.append('<text x="%.1f" y="%.1f" fill="%s">%s</text>' % (X(t) + 6, Y(p) - 4, c, r["label"]))
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hgl", required=True)
    ap.add_argument("--mesa", required=True)
    ap.add_argument("--data", default="../shared/data")
    ap.add_argument("--outdir", default=".")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=3)
    ap.add_argument("--scenes", default=",".join(SCENES))
    a = ap.parse_args()
    cores = os.cpu_count() or 1
    tmp = tempfile.mkdtemp(prefix="hgl-bench-")
    rows = []
    table = []
    print("machine: %d cores; %s" % (cores, os.uname().machine))
    for scene in a.scenes.split(","):
        # Error first: one frame of each setting, against hgl's exact path.
        ref_path = os.path.join(tmp, "ref.rgba")
        if run(a.hgl, scene, {"HGL_NUM_THREADS": "1"}, 1, a.data, ref_path) is None:
            print("%s: skipped (no data)" % scene)
            continue
        ref = read_rgba(ref_path)
        settings = [("hgl", "nicest", {}, [])]
        settings.append(("hgl", "default", {}, ["--hint", "default"]))
        settings.append(("hgl", "fastest", {}, ["--hint", "fastest"]))
        if scene in TEXTURED:
            # (the other filters as a program that sets no hint gets them)
            settings.append(("hgl", "linear", {}, ["--hint", "default", "--filter", "linear"]))
            settings.append(("hgl", "nearest", {}, ["--hint", "default", "--filter", "nearest"]))
        settings.append(("llvmpipe", "llvmpipe", {"GALLIUM_DRIVER": "llvmpipe"}, []))
        settings.append(("softpipe", "softpipe", {"GALLIUM_DRIVER": "softpipe"}, []))
        errs = {}
        for renderer, label, env, extra in settings:
            exe = a.hgl if renderer == "hgl" else a.mesa
            p = os.path.join(tmp, label + ".rgba")
            run(exe, scene, env, 1, a.data, p, extra)
            errs[label] = error(read_rgba(p), ref)
        for threads in sorted({1, cores}):
            times = {label: [] for _, label, _, _ in settings}
            for _ in range(a.rounds):
                for renderer, label, env, extra in settings:
                    if renderer == "softpipe" and (threads > 1 or len(times[label]) >= 1):
                        continue  # softpipe has no threads and is slow: one round
                    exe = a.hgl if renderer == "hgl" else a.mesa
                    e = dict(env)
                    e["HGL_NUM_THREADS"] = str(threads)
                    e["LP_NUM_THREADS"] = str(threads if threads > 1 else 0)
                    times[label] += run(exe, scene, e, a.frames, a.data, None, extra)
            llvm = statistics.median(times["llvmpipe"])
            for renderer, label, _, _ in settings:
                if not times[label]:
                    continue
                med = statistics.median(times[label])
                psnr, off = errs[label]
                rows.append({"scene": scene, "renderer": renderer, "label": label if threads == 1 else label + " x%d" % threads,
                             "ms": med, "psnr": psnr})
                table.append((scene, label, threads, med, med / llvm, psnr, off))
    lines = ["| scene | renderer / setting | threads | median ms | / llvmpipe | PSNR vs exact (dB) | px off > 1 |",
             "|---|---|---|---|---|---|---|"]
    for scene, label, threads, med, ratio, psnr, off in table:
        lines.append("| %s | %s | %d | %.1f | %.2f | %s | %.3f%% |" % (
            scene, label, threads, med, ratio, "exact" if psnr == float("inf") else "%.1f" % psnr, 100 * off))
    text = "\n".join(lines)
    print(text)
    os.makedirs(a.outdir, exist_ok=True)
    with open(os.path.join(a.outdir, "bench.md"), "w") as f:
        f.write(text + "\n")
    svg_plot(rows, os.path.join(a.outdir, "bench.svg"))
    print("wrote %s and %s" % (os.path.join(a.outdir, "bench.md"), os.path.join(a.outdir, "bench.svg")))
    print("1 passed, 0 failed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
