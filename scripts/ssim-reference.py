#!/usr/bin/env python3
"""scikit-image's values for the SSIM proof in apps/api/src/grading/similarity.test.ts.

Run from the repository root (Python 3 with numpy and scikit-image; 0.26 made the committed file):

    python3 scripts/ssim-reference.py                  # expected.json from the committed PNGs
    python3 scripts/ssim-reference.py --make-fixtures  # redraw the PNGs (seeded) first, then the same
    python3 scripts/ssim-reference.py --grids          # print the values hard-coded in packages/renderer/src/image/ssim.test.ts

It reads the image pairs listed in PAIRS from apps/api/src/grading/fixtures/ssim/ (8-bit RGBA, the grader's
kind of image: a rendering on a uniform background) and writes expected.json beside them, formatted by the
repository's prettier when node_modules has it. The TypeScript test reads only the PNGs and the JSON.

Per pair (reference, student) it records:
- "ssim": structural_similarity(reference, student, gaussian_weights=True, sigma=1.5,
  use_sample_covariance=False, data_range=255, channel_axis=-1) over the RGB channels. With channel_axis,
  scikit-image computes each channel's SSIM on its own and returns their mean, so alpha is dropped first (it
  would otherwise count as a fourth channel). With these arguments the window is 11x11 (truncate 3.5) and the
  mean is taken over the "valid" windows only (a 5-pixel border cropped), as in Wang et al. 2004.
- "ssimPerChannel": the three channel values.
- "foreground": the foreground-weighted score of apps/api/src/grading/similarity.ts, computed here
  independently: the per-channel SSIM maps of the same call with full=True, cropped to the valid windows,
  averaged over the channels, then averaged over the windows whose 11x11 footprint holds a pixel that differs
  from the pair's background by more than THRESHOLD levels in some channel, in either image. Neither image
  covering anything gives 1 (they are identical backgrounds); only one covering anything gives 0.
"""

import argparse
import json
import pathlib
import shutil
import subprocess

import numpy as np
import skimage
from numpy.lib.stride_tricks import sliding_window_view
from PIL import Image
from scipy.ndimage import gaussian_filter
from skimage.metrics import structural_similarity

ROOT = pathlib.Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "apps/api/src/grading/fixtures/ssim"
SIZE = 128
RADIUS = 5  # the 11x11 window's radius
THRESHOLD = 8  # DEFAULT_COVERAGE_THRESHOLD in apps/api/src/grading/similarity.ts
WHITE = (255, 255, 255)
BLACK = (0, 0, 0)

# (name, reference file, student file, background)
PAIRS = [
    ("white: identical", "blob-white.png", "blob-white.png", WHITE),
    ("white: rotated 4 degrees", "blob-white.png", "blob-white-rotated.png", WHITE),
    ("white: shifted 1 px", "blob-white.png", "blob-white-shifted.png", WHITE),
    ("white: empty", "blob-white.png", "empty-white.png", WHITE),
    ("white: small wrong object", "blob-white.png", "speck-white.png", WHITE),
    ("white: both empty", "empty-white.png", "empty-white.png", WHITE),
    ("black: recolored", "blob-black.png", "blob-black-recolored.png", BLACK),
    ("black: blurred", "blob-black.png", "blob-black-blurred.png", BLACK),
    ("black: noise", "blob-black.png", "noise.png", BLACK),
    ("black: empty", "blob-black.png", "empty-black.png", BLACK),
    ("generic: distorted texture", "texture.png", "texture-distorted.png", BLACK),
]


def ssim_call(reference, student, full=False):
    return structural_similarity(
        reference,
        student,
        gaussian_weights=True,
        sigma=1.5,
        use_sample_covariance=False,
        data_range=255,
        channel_axis=-1,
        full=full,
    )


def covered(rgb, background):
    return (np.abs(rgb.astype(np.int32) - np.array(background)).max(axis=-1)) > THRESHOLD


def foreground(reference, student, background):
    ref_covered = covered(reference, background)
    stu_covered = covered(student, background)
    windows = sliding_window_view(ref_covered | stu_covered, (2 * RADIUS + 1, 2 * RADIUS + 1)).any(axis=(-2, -1))
    _, full_map = ssim_call(reference, student, full=True)
    valid = full_map[RADIUS:-RADIUS, RADIUS:-RADIUS, :].mean(axis=-1)
    assert valid.shape == windows.shape
    if not ref_covered.any() and not stu_covered.any():
        score = 1.0
    elif not ref_covered.any() or not stu_covered.any():
        score = 0.0
    else:
        score = float(valid[windows].mean())
    return {
        "score": score,
        "coverage": float(windows.mean()),
        "referenceCovered": float(ref_covered.mean()),
        "studentCovered": float(stu_covered.mean()),
    }


def read_rgb(name):
    rgba = np.asarray(Image.open(FIXTURES / name))
    assert rgba.dtype == np.uint8 and rgba.shape == (SIZE, SIZE, 4), (name, rgba.dtype, rgba.shape)
    return rgba[..., :3]


def write_expected():
    pairs = []
    for name, ref_file, stu_file, background in PAIRS:
        reference, student = read_rgb(ref_file), read_rgb(stu_file)
        per_channel = [
            float(ssim_call(reference[..., c : c + 1], student[..., c : c + 1])) for c in range(3)
        ]
        pairs.append(
            {
                "name": name,
                "reference": ref_file,
                "student": stu_file,
                "background": list(background),
                "ssim": float(ssim_call(reference, student)),
                "ssimPerChannel": per_channel,
                "foreground": foreground(reference, student, background),
            }
        )
    out = FIXTURES / "expected.json"
    out.write_text(
        json.dumps(
            {
                "generatedBy": "scripts/ssim-reference.py",
                "scikitImage": skimage.__version__,
                "call": "structural_similarity(reference, student, gaussian_weights=True, sigma=1.5, "
                "use_sample_covariance=False, data_range=255, channel_axis=-1) on RGB",
                "coverageThreshold": THRESHOLD,
                "pairs": pairs,
            },
            indent=2,
        )
        + "\n"
    )
    prettier = ROOT / "node_modules/.bin/prettier"
    if prettier.exists() and shutil.which("node"):
        subprocess.run([str(prettier), "--write", str(out)], check=True, capture_output=True)
    for p in pairs:
        f = p["foreground"]
        print(f"{p['name']:32} ssim {p['ssim']:.6f}  foreground {f['score']:.6f}  coverage {f['coverage']:.3f}")


# The fixtures: a shaded, mottled blob as a volume renderer draws one (dome-shaped normals, ambient + diffuse +
# specular, albedo varied by a smooth texture, antialiased silhouette), and a generic cloud texture.

YY, XX = np.mgrid[0:SIZE, 0:SIZE].astype(np.float64) + 0.5
WAVES = np.random.default_rng(7).uniform(size=(8, 3))


def blob(background, albedo, angle_deg=0.0, shift=(0.0, 0.0)):
    """The blob drawn in object coordinates, so a rotation or a shift moves shape and texture together."""
    samples = 4  # supersampling per axis for the silhouette
    color = np.zeros((SIZE, SIZE, 3))
    for sy in range(samples):
        for sx in range(samples):
            x = XX + (sx + 0.5) / samples - 0.5 - SIZE / 2 - shift[0]
            y = YY + (sy + 0.5) / samples - 0.5 - SIZE / 2 - shift[1]
            t = np.deg2rad(angle_deg)
            u, v = np.cos(t) * x + np.sin(t) * y, -np.sin(t) * x + np.cos(t) * y
            theta = np.arctan2(v, u)
            extent = 40 * (1 + 0.16 * np.cos(3 * theta) + 0.07 * np.sin(2 * theta + 1))
            rho = np.hypot(u, v) / extent
            inside = rho < 1
            height = np.sqrt(np.clip(1 - rho**2, 1e-6, None))
            # Normal of the dome z = height(rho), in screen space, lit from the upper left and the viewer.
            nx, ny = x / (extent**2 * height) * 40, y / (extent**2 * height) * 40
            n = np.stack([nx, ny, np.ones_like(nx)], axis=-1)
            n /= np.linalg.norm(n, axis=-1, keepdims=True)
            light = np.array([-0.45, -0.5, 0.74])
            light /= np.linalg.norm(light)
            diffuse = np.clip(n @ light, 0, None)
            half = light + np.array([0, 0, 1.0])
            half /= np.linalg.norm(half)
            specular = np.clip(n @ half, 0, None) ** 24
            texture = sum(
                np.sin(2 * np.pi * (np.cos(a * 2 * np.pi) * u + np.sin(a * 2 * np.pi) * v) / (12 + 14 * w) + 6 * p)
                for a, w, p in WAVES
            ) / np.sqrt(len(WAVES) / 2)
            shade = np.asarray(albedo) * (1 + 0.22 * texture[..., None]) * (0.25 + 0.75 * diffuse[..., None])
            lit = np.clip(shade + 90 * specular[..., None], 0, 255)
            color += np.where(inside[..., None], lit, np.asarray(background, dtype=np.float64))
    return color / samples**2


def rgba(rgb):
    out = np.empty((SIZE, SIZE, 4), dtype=np.uint8)
    out[..., :3] = np.clip(np.rint(rgb), 0, 255)
    out[..., 3] = 255
    return out


def cloud(rng):
    """1/f^2 noise (a natural-looking texture) over a color gradient."""
    f = np.hypot(*np.meshgrid(np.fft.fftfreq(SIZE), np.fft.fftfreq(SIZE)))
    f[0, 0] = 1
    field = np.real(np.fft.ifft2(np.fft.fft2(rng.normal(size=(SIZE, SIZE))) / f**1.8))
    field = (field - field.mean()) / field.std()
    ramp = XX[..., None] / SIZE * np.array([120, 40, -60]) + np.array([60, 110, 170])
    return ramp + 38 * field[..., None] * np.array([1.0, 0.8, 0.6])


def make_fixtures():
    FIXTURES.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(2004)
    orange, teal = (226, 128, 62), (70, 170, 190)
    white_blob = blob(WHITE, orange)
    black_blob = blob(BLACK, teal)
    speck = np.full((SIZE, SIZE, 3), 255.0)
    speck[20:26, 100:106] = (90, 90, 220)
    texture = cloud(rng)
    distorted = 0.85 * gaussian_filter(texture, sigma=(0.8, 0.8, 0)) + 20 + rng.normal(scale=9, size=texture.shape)
    images = {
        "blob-white.png": white_blob,
        "blob-white-rotated.png": blob(WHITE, orange, angle_deg=4),
        "blob-white-shifted.png": blob(WHITE, orange, shift=(1, 0)),
        "empty-white.png": np.full((SIZE, SIZE, 3), 255.0),
        "speck-white.png": speck,
        "blob-black.png": black_blob,
        "blob-black-recolored.png": blob(BLACK, (84, 160, 200)),
        "blob-black-blurred.png": gaussian_filter(black_blob, sigma=(1.2, 1.2, 0)),
        "noise.png": rng.integers(0, 256, size=(SIZE, SIZE, 3)),
        "empty-black.png": np.zeros((SIZE, SIZE, 3)),
        "texture.png": texture,
        "texture-distorted.png": distorted,
    }
    for name, rgb in images.items():
        Image.fromarray(rgba(rgb), mode="RGBA").save(FIXTURES / name, optimize=True)


def print_grids():
    """The three values in packages/renderer/src/image/ssim.test.ts, from the formulas written there."""
    y, x = np.mgrid[0:31, 0:40]
    a = (x * 37 + y * 91 + ((x * y) % 17) * 13) % 256
    others = {
        "b1": np.clip(a + ((x * 7 + y * 3) % 11) * 5 - 25, 0, 255),
        "b2": np.floor(np.clip(255 - a * 0.5, 0, 255)),
        "b3": (x * 5 + y * 9) % 256,
    }
    for name, b in others.items():
        value = structural_similarity(
            a.astype(np.float64),
            b.astype(np.float64),
            gaussian_weights=True,
            sigma=1.5,
            use_sample_covariance=False,
            data_range=255,
        )
        print(name, repr(float(value)))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--make-fixtures", action="store_true", help="redraw the PNGs first")
    parser.add_argument("--grids", action="store_true", help="print the values of ssim.test.ts and stop")
    args = parser.parse_args()
    if args.grids:
        print_grids()
    else:
        if args.make_fixtures:
            make_fixtures()
        write_expected()
