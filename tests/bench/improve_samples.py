#!/usr/bin/env python3
"""Before/after quality of each improvement on every sample, as a Markdown table.

    tests/bench/improve_samples.py [--cli build/release/app/frontmesh-cli] [--samples samples]

Each sample is meshed with `frontmesh-cli mesh --no-cleanup` (the raw advancing-front output),
then every row of IMPROVEMENTS runs `frontmesh-cli improve ... --stats` on that raw mesh.
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

IMPROVEMENTS = [
    ("light cleanup", []),
    ("smart x10", ["--smooth", "smart", "--iterations", "10"]),
    ("laplace x10", ["--smooth", "laplace", "--iterations", "10"]),
    ("weighted x10", ["--smooth", "weighted", "--iterations", "10"]),
    ("optimize x5", ["--smooth", "optimize", "--iterations", "5"]),
    ("spring x20", ["--smooth", "spring", "--iterations", "20"]),
    ("delaunay flips", ["--flips", "delaunay"]),
    ("minmax flips", ["--flips", "minmax"]),
    ("cleanup + delaunay + smart x5",
     ["--cleanup", "--flips", "delaunay", "--smooth", "smart", "--iterations", "5"]),
]


def run(args):
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {done.returncode}\n{done.stderr}")
    return done.stdout


def quality(q):
    return (f"{q['min_radius_ratio']:.3f} | {q['mean_radius_ratio']:.4f} | {q['min_angle']:.1f} | "
            f"{q['max_angle']:.1f} | {q['below_threshold']}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", default="build/release/app/frontmesh-cli")
    parser.add_argument("--samples", default="samples")
    options = parser.parse_args()

    print("| sample | improvement | triangles | min ρ | mean ρ | min ∠ | max ∠ | ρ<0.5 | "
          "inverted | moves | flips | collapses + removals | seconds |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for poly in sorted(pathlib.Path(options.samples).glob("*.poly")):
            raw = f"{work}/{poly.stem}.msh"
            run([options.cli, "mesh", str(poly), "-o", raw, "--no-cleanup"])
            first = True
            for name, args in IMPROVEMENTS:
                stats = json.loads(run([options.cli, "improve", raw, "-o", f"{work}/out.msh",
                                        "--stats"] + args))
                if first:
                    print(f"| {poly.stem} | raw | {stats['before']['triangles']} | "
                          f"{quality(stats['before'])} | {stats['before']['inverted']} | | | | |")
                    first = False
                removed = stats["collapses"] + stats["vertex_removals"]
                print(f"| | {name} | {stats['after']['triangles']} | {quality(stats['after'])} | "
                      f"{stats['after']['inverted']} | {stats['moves']} | {stats['flips']} | "
                      f"{removed} | {stats['seconds']['improve']:.3f} |")


if __name__ == "__main__":
    main()
