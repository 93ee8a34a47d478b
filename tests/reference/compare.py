#!/usr/bin/env python3
"""The Cycles reference test (ctest label "reference"): renders each scene of scenes.py with
Lightscope at fixed seeds and compares it with the committed Cycles render (cycles/<name>.exr),
block by block: the median and the 90th percentile of the relative error of 16 x 16 pixel block
luminances must stay within the scene's tolerances. Prints one JSON line per scene; exits 1 if a scene fails or its
reference was rendered from another version of the scene file.

    python3 tests/reference/compare.py --lightscope build/clients/cli/lightscope [--scene NAME]
"""

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy

from block_error import relative_errors
from exr import read_rgb
from scenes import BLOCK, REFERENCES, SIZE

HERE = os.path.dirname(os.path.abspath(__file__))
SEED = 1
THREADS = 2


def render(lightscope, reference, scene_path, out_path):
    """Renders the scene with Lightscope into out_path; returns the seconds it took."""
    command = [lightscope, "render", scene_path, "-W", str(SIZE), "-H", str(SIZE),
               "-n", str(reference.iterations), "-p", str(reference.photons), "-s", str(SEED),
               "-j", str(THREADS), "--environment",
               f"{reference.environment:g}" if reference.environment > 0 else "none",
               "-o", out_path]
    start = time.monotonic()
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed:\n{result.stdout}{result.stderr}")
    return time.monotonic() - start


def compare(lightscope, reference, recorded, out_dir):
    """The JSON row of one scene; row["pass"] says whether the scene passes."""
    scene_path = os.path.join(HERE, "scenes", reference.name + ".gltf")
    with open(scene_path, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    row = {"scene": reference.name}
    if recorded.get("scene_sha256") != digest:
        row.update({"pass": False, "error": "the Cycles reference was rendered from another "
                    "version of the scene: rerun render_cycles.py for it"})
        return row
    out_path = os.path.join(out_dir, reference.name + ".exr")
    seconds = render(lightscope, reference, scene_path, out_path)
    errors, ratio = relative_errors(read_rgb(out_path),
                                    read_rgb(os.path.join(HERE, "cycles", reference.name + ".exr")),
                                    BLOCK)
    median, p90 = float(numpy.median(errors)), float(numpy.percentile(errors, 90))
    row.update({"pass": median <= reference.median and p90 <= reference.p90,
                "median": round(median, 4), "median_tolerance": reference.median,
                "p90": round(p90, 4), "p90_tolerance": reference.p90,
                "max": round(float(errors.max()), 4), "mean_ratio": round(float(ratio), 4),
                "lightscope_s": round(seconds, 1), "iterations": reference.iterations,
                "photons": reference.photons, "cycles_samples": recorded["samples"]})
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lightscope", required=True, help="the lightscope CLI to test")
    parser.add_argument("--scene", action="append", choices=[r.name for r in REFERENCES],
                        help="only this scene (repeatable; default: all)")
    parser.add_argument("--out", help="folder for Lightscope's renders (default: a temporary "
                        "one, removed afterwards)")
    args = parser.parse_args()
    with open(os.path.join(HERE, "cycles", "renders.json"), encoding="utf-8") as f:
        manifest = json.load(f)
    with tempfile.TemporaryDirectory() as temporary:
        out_dir = args.out or temporary
        os.makedirs(out_dir, exist_ok=True)
        failed = False
        for reference in REFERENCES:
            if args.scene and reference.name not in args.scene:
                continue
            row = compare(args.lightscope, reference, manifest.get(reference.name, {}), out_dir)
            print(json.dumps(row), flush=True)
            failed |= not row["pass"]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
