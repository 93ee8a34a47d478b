# Owns running every example script of the Python client (clients/python/examples, one per
# tool) against a real server on the demo scene, and checking what each prints.
"""Run with Debian's Python, as test_python_client.py (same environment variables)."""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
EXAMPLES = os.path.join(ROOT, "clients", "python", "examples")
sys.path.insert(0, os.path.join(ROOT, "clients", "python"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
for name in ("LIGHTSCOPE_SERVER", "LIGHTSCOPE_CLI", "LIGHTSCOPE_PYTHON_PROTO"):
    if not os.environ.get(name):
        raise SystemExit("test_examples: set %s" % name)
    os.environ[name] = os.path.abspath(os.environ[name])  # the examples run in a scratch folder

from client_test_case import TestServer  # noqa: E402

PASSES = 3
PHOTONS = 20000


class ExamplesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="lightscope-examples-")
        cls.scene = os.path.join(cls.tmp, "cornell.glb")
        subprocess.run([os.environ["LIGHTSCOPE_CLI"], "demo-scene", "-o", cls.scene],
                       check=True, capture_output=True)
        cls.server = TestServer(os.path.join(cls.tmp, "data")).start()

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def run_example(self, script, *args):
        r = subprocess.run(
            [sys.executable, os.path.join(EXAMPLES, script), self.scene, "--server",
             self.server.address, "--passes", str(PASSES), "--photons", str(PHOTONS)]
            + list(args), capture_output=True, text=True, timeout=180, cwd=self.tmp)
        self.assertEqual(r.returncode, 0, "%s failed:\n%s%s" % (script, r.stdout, r.stderr))
        out = json.loads(r.stdout)
        self.assertEqual(out["passes"], PASSES)
        return out

    def test_probe(self):
        """Light reaches the box's centre: positive irradiance and illuminance (lx = 683 x
        the luminance of the W/m^2), from photons of every pass."""
        out = self.run_example("probe.py", "--at", "0,1,0")
        self.assertEqual(out["photons_emitted"], PASSES * PHOTONS)
        r, g, b = out["irradiance_W_per_m2"]
        self.assertGreater(min(r, g, b), 0.0)
        self.assertAlmostEqual(out["illuminance_lx"] / (683 * (0.2126 * r + 0.7152 * g
                                                               + 0.0722 * b)), 1.0, delta=1e-3)
        # Texels are indexed by the direction light travels (start of segment -> centre): the
        # ceiling light's own, straight down.
        self.assertEqual(out["brightest_texel"]["face"], "-Y")

    def test_light_paths(self):
        """Paths by decreasing share, none below epsilon, shares at most 1 in all, each
        ending at the probe's centre."""
        out = self.run_example("light_paths.py", "--epsilon", "0.05", "--cluster-by", "object")
        shares = [p["share"] for p in out["paths"]]
        self.assertTrue(shares)
        self.assertEqual(shares, sorted(shares, reverse=True))
        self.assertGreaterEqual(min(shares), 0.05)
        self.assertLessEqual(sum(shares), 1.0 + 1e-6)
        for p in out["paths"]:
            self.assertTrue(p["description"].endswith("→ probe"), p["description"])
            self.assertEqual([round(v, 4) for v in p["points"][-1]], [0.0, 1.0, 0.0])

    def test_spherical_plot(self):
        """A geodesic sphere of level 2: 10 x 4^2 + 2 vertices, 20 x 4^2 triangles, in the
        OBJ written."""
        out = self.run_example("spherical_plot.py", "--subdivisions", "2", "--output", "plot.obj")
        self.assertEqual((out["vertices"], out["triangles"]), (162, 320))
        with open(os.path.join(self.tmp, "plot.obj")) as f:
            lines = f.read().splitlines()
        self.assertEqual(sum(1 for line in lines if line.startswith("v ")), 162)
        self.assertEqual(sum(1 for line in lines if line.startswith("f ")), 320)

    def test_volume(self):
        """The whole box lit: every voxel has light; the peak bounds the mean."""
        out = self.run_example("volume.py", "--resolution", "32")
        self.assertEqual(out["resolution"], 32)
        self.assertGreater(out["lit_voxels"], 32 ** 3 // 2)
        self.assertLess(out["mean_luminance"], out["max_radiance"])
        self.assertGreater(out["mean_luminance"], 0.0)

    def test_particles(self):
        """Particles spawned, at most the limit alive, trails of positive length."""
        out = self.run_example("particles.py", "--attract")
        self.assertGreater(out["spawned"], 0)
        self.assertTrue(0 < out["alive"] <= 200)
        self.assertGreater(out["mean_trail_m"], 0.0)

    def test_false_colour(self):
        """An illuminance frame in lx with a 256-colour legend, ticks within its range, and a
        PNG file."""
        out = self.run_example("false_colour.py", "--colour-map", "heated_body",
                               "--output", "fc.png")
        self.assertEqual(out["unit"], "lx")
        self.assertEqual(out["legend_bytes"], 768)
        lo, hi = out["range"]
        self.assertLess(lo, hi)
        self.assertTrue(all(lo - 1e-6 <= t <= hi + 1e-6 for t in out["ticks"]), out)
        with open(os.path.join(self.tmp, "fc.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertFalse(math.isnan(hi))


if __name__ == "__main__":
    unittest.main(verbosity=2)
