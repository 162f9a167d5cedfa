#!/usr/bin/env python3
"""Error against wall time, Huygens (plt) beside Blender Cycles, on the same glTF file.

Each renderer renders the scene at a ladder of samples per pixel and once at many samples
(its own reference); every ladder image is scored against its own renderer's reference
with `huygens compare` (RMAE, PSNR, SSIM). The equal-time ratio at each Huygens point is
its RMAE over Cycles' RMAE at the same render time (Cycles' curve interpolated in log
time and log error). Run through scripts/bench-vs-cycles.sh, which installs Blender when
asked; docs/performance.md "Huygens beside Cycles" says how to read the output.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def ladder(text):
    values = [int(v) for v in text.split(",") if v]
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError("a ladder is a comma-separated list of positive spp")
    return values


def run(command):
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit("bench-vs-cycles: failed (exit %d): %s\n%s" % (done.returncode, " ".join(command),
                                                                 (done.stderr or done.stdout)[-2000:]))
    return done, wall


class Renderers:
    def __init__(self, args):
        self.args = args

    def huygens(self, spp, output):
        a = self.args
        done, wall = run([a.huygens, "render", a.scene, "--mode", "plt", "--width", str(a.width), "--height",
                          str(a.height), "--spp", str(spp), "--max-depth", str(a.bounces), "--seed", str(a.seed),
                          "--no-default-light", "-o", output])
        found = re.search(r" in ([0-9.]+)s -> ", done.stderr + done.stdout)
        if not found:
            sys.exit("bench-vs-cycles: no render time in huygens' summary:\n" + done.stderr[-2000:])
        return float(found.group(1)), wall

    def cycles(self, spp, output):
        a = self.args
        done, wall = run([a.blender, "-b", "--factory-startup", "--python", os.path.join(HERE, "cycles_render.py"),
                          "--", a.scene, output, str(a.width), str(a.height), str(spp), str(a.threads),
                          str(a.bounces), str(a.seed)])
        found = re.search(r"^cycles-render: (.*)$", done.stdout, re.M)
        if not found or not os.path.exists(output):
            sys.exit("bench-vs-cycles: Blender wrote no image:\n" + (done.stdout + done.stderr)[-3000:])
        return json.loads(found.group(1))["render_s"], wall


def score(huygens, image, reference):
    done, _ = run([huygens, "compare", "--json", image, reference])
    return json.loads(done.stdout)


def interpolate_log(points, t):
    """RMAE at time t on the piecewise log-log line through (time, rmae) points; None outside."""
    points = sorted(points)
    for (t0, e0), (t1, e1) in zip(points, points[1:]):
        if t0 <= t <= t1 and t1 > t0 and e0 > 0 and e1 > 0:
            f = (math.log(t) - math.log(t0)) / (math.log(t1) - math.log(t0))
            return math.exp(math.log(e0) + f * (math.log(e1) - math.log(e0)))
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scene", help="glTF file (the same file goes to both renderers)")
    parser.add_argument("--huygens", default=os.path.join(HERE, "..", "build", "apps", "huygens"))
    parser.add_argument("--blender", default="blender")
    parser.add_argument("--width", type=int, default=128)
    parser.add_argument("--height", type=int, default=128)
    parser.add_argument("--bounces", type=int, default=5,
                        help="Huygens --max-depth and Cycles' max bounces (vertices after the visible one)")
    parser.add_argument("--threads", type=int, default=os.cpu_count(),
                        help="Cycles' threads (lavapipe uses every core by itself)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--huygens-spp", type=ladder, default=ladder("1,2,4,8,16,32,64"))
    parser.add_argument("--cycles-spp", type=ladder, default=ladder("1,2,4,8,16,32,64,128,256"))
    parser.add_argument("--reference-spp", type=int, default=4096,
                        help="samples of each renderer's own reference (kept in --work and reused)")
    parser.add_argument("--work", default="bench-vs-cycles", help="folder for the images")
    args = parser.parse_args()
    if not os.path.isfile(args.scene):
        sys.exit("bench-vs-cycles: %s: no such file" % args.scene)
    if not os.access(args.huygens, os.X_OK):
        sys.exit("bench-vs-cycles: %s: no huygens binary (build it, or pass --huygens)" % args.huygens)
    os.makedirs(args.work, exist_ok=True)
    render = Renderers(args)
    stem = "%s-%dx%d-b%d" % (os.path.splitext(os.path.basename(args.scene))[0], args.width, args.height,
                             args.bounces)

    rows = []
    for name, draw, spps in (("huygens", render.huygens, args.huygens_spp), ("cycles", render.cycles,
                                                                                 args.cycles_spp)):
        reference = os.path.join(args.work, "%s-%s-reference-%d.exr" % (stem, name, args.reference_spp))
        if os.path.exists(reference):
            print("%s reference: %s (kept from an earlier run)" % (name, reference), flush=True)
        else:
            seconds, _ = draw(args.reference_spp, reference)
            print("%s reference: %d spp in %.1f s -> %s" % (name, args.reference_spp, seconds, reference), flush=True)
        draw(1, os.path.join(args.work, "%s-%s-warmup.exr" % (stem, name)))  # caches warm, first-run costs out
        for spp in spps:
            image = os.path.join(args.work, "%s-%s-%d.exr" % (stem, name, spp))
            seconds, wall = draw(spp, image)
            metrics = score(args.huygens, image, reference)
            rows.append({"renderer": name, "spp": spp, "render_s": seconds, "wall_s": wall, **metrics})
            print("%-8s %5d spp  render %8.3f s  (process %7.2f s)  RMAE %.4f  PSNR %6.2f dB  SSIM %.4f" %
                  (name, spp, seconds, wall, metrics["rmae"], metrics["psnr"], metrics["ssim"]), flush=True)

    cycles_curve = [(r["render_s"], r["rmae"]) for r in rows if r["renderer"] == "cycles"]
    print("\nEqual time (%s, %dx%d, %d bounces, %d Cycles threads): Huygens RMAE / Cycles RMAE at Huygens' "
          "render time" % (os.path.basename(args.scene), args.width, args.height, args.bounces, args.threads))
    print("%8s %10s %12s %12s %8s" % ("spp", "render s", "huygens", "cycles", "ratio"))
    for r in rows:
        if r["renderer"] != "huygens":
            continue
        other = interpolate_log(cycles_curve, r["render_s"])
        print("%8d %10.3f %12.4f %12s %8s" % (r["spp"], r["render_s"], r["rmae"],
                                              "%.4f" % other if other else "outside",
                                              "%.2f" % (r["rmae"] / other) if other else "-"))
    with open(os.path.join(args.work, stem + ".json"), "w", encoding="utf-8") as f:
        json.dump(rows, f, indent=1)


main()
