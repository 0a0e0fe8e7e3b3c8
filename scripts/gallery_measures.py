# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Numbers that say whether a gallery picture shows what its caption claims.

Used by scripts/gallery.py (the numbers printed under the gallery's figures) and by
Testing/Docs/check_gallery_effects.py (the same measures on small scenes, as tests).  Images
are 8-bit RGB PNGs written by the `obscurance` program; every measure is in 8-bit levels or
a ratio, over the *visible* pixels: those that differ from the background colour.
"""
import numpy as np
from PIL import Image


def load(path):
    """The image as a float array (height, width, 3) in 8-bit levels."""
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float64)


def visible(*images):
    """Pixels that differ from the background (the corner pixel) in any of the images."""
    mask = np.zeros(images[0].shape[:2], dtype=bool)
    for image in images:
        background = image[0, 0]
        mask |= np.abs(image - background).max(axis=2) > 2.0
    return mask


def difference(a, b, mask=None):
    """Mean and 99th percentile of |a - b| (grey levels, largest channel) and the PSNR (dB)
    over the visible pixels."""
    if mask is None:
        mask = visible(a, b)
    d = np.abs(a - b).max(axis=2)[mask]
    if d.size == 0:
        return {"mean": 0.0, "p99": 0.0, "psnr_db": float("inf"), "pixels": 0}
    mse = float(((a - b)[mask] ** 2).mean())
    psnr = float("inf") if mse == 0 else 10.0 * np.log10(255.0 ** 2 / mse)
    return {"mean": float(d.mean()), "p99": float(np.percentile(d, 99)), "psnr_db": psnr,
            "pixels": int(mask.sum())}


def panels_apart(paths, noise_pair=None):
    """Pairwise differences of panels of the same view (grey levels over the pixels visible
    in any of them); noise_pair: two renders that should look alike (the renderer's noise)."""
    images = [load(p) for p in paths]
    mask = visible(*images)
    pairs = []
    for i in range(len(images)):
        for j in range(i + 1, len(images)):
            d = difference(images[i], images[j], mask)
            pairs.append({"a": i, "b": j, "mean": d["mean"], "p99": d["p99"]})
    result = {"pairs": pairs, "smallest_mean": min(p["mean"] for p in pairs)}
    if noise_pair:
        a, b = (load(p) for p in noise_pair)
        result["noise_mean"] = difference(a, b, visible(a, b))["mean"]
    return result


def _distance_to(mask, targets):
    """For each pixel of mask, the distance (pixels) to the nearest pixel of targets."""
    from scipy import ndimage
    if not targets.any():
        return np.full(mask.sum(), np.inf)
    return ndimage.distance_transform_edt(~targets)[mask]


def colour_bleeding(plain_path, spectral_path):
    """How much the blue wall tints the white floor of the cube phantom.

    From the plain image: blue-wall pixels (blue clearly above red and green), green-wall
    pixels, floor pixels (grey: channels within 12% of each other, not dark).  Near: floor
    within 6% of the image's width of the blue wall; far: floor more than 25% from both walls.
    The tint is the spectral image's blue/red ratio near over far, divided by the same ratio
    in the plain image (which has no obscurance, so any tint there is not bleeding)."""
    plain, spectral = load(plain_path), load(spectral_path)
    r, g, b = plain[..., 0] + 1, plain[..., 1] + 1, plain[..., 2] + 1
    blue = (b > 1.4 * r) & (b > 1.2 * g)
    green = (g > 1.4 * r) & (g > 1.2 * b)
    grey = (np.abs(r - b) < 0.12 * (r + g + b) / 3) & (np.abs(r - g) < 0.12 * (r + g + b) / 3)
    floor = grey & ((r + g + b) / 3 > 40) & visible(plain)
    size = plain.shape[1]
    to_blue = _distance_to(floor, blue)
    to_green = _distance_to(floor, green)
    near = to_blue <= 0.06 * size
    far = (to_blue > 0.25 * size) & (to_green > 0.25 * size)

    def ratio(image, channel, select):
        pixels = image[floor][select]
        return float(((pixels[:, channel] + 1) / (pixels[:, 0] + 1)).mean())

    if near.sum() < 20 or far.sum() < 20:
        return {"near_pixels": int(near.sum()), "far_pixels": int(far.sum()), "tint": None}
    spectral_ratio = ratio(spectral, 2, near) / ratio(spectral, 2, far)
    plain_ratio = ratio(plain, 2, near) / ratio(plain, 2, far)
    return {"near_pixels": int(near.sum()), "far_pixels": int(far.sum()),
            "spectral_blue_red_near_over_far": spectral_ratio,
            "plain_blue_red_near_over_far": plain_ratio,
            "tint": spectral_ratio / plain_ratio}


def contrast(path):
    """RMS contrast: the standard deviation of the luminance over the visible pixels."""
    image = load(path)
    mask = visible(image)
    luminance = image[..., :3] @ np.array([0.2126, 0.7152, 0.0722])
    return float(luminance[mask].std())
