"""Block-by-block comparison of two linear RGB images: the luminance of each block, and the
relative error of each block's luminance against the reference's."""

import numpy

# Rec. 709 luminance weights (both renderers work in linear Rec. 709 RGB).
LUMINANCE = numpy.array([0.2126, 0.7152, 0.0722])

# Blocks darker than this share of the reference's mean block luminance are measured against
# it instead of against their own luminance, so near-black blocks (a shadow, the sky beyond the
# floor) count in absolute terms rather than as large relative errors of noise.
DARK = 0.02


def block_luminance(image, block):
    """Mean luminance of each block x block tile of an (H, W, 3) image, as an (H/b, W/b) array."""
    h, w, _ = image.shape
    y = image @ LUMINANCE
    return y.reshape(h // block, block, w // block, block).mean(axis=(1, 3))


def relative_errors(image, reference, block):
    """|Y - Y_ref| / max(Y_ref, DARK x mean Y_ref) per block, flattened, and the ratio of the two
    images' mean luminances (image over reference)."""
    if image.shape != reference.shape:
        raise ValueError(f"image {image.shape} and reference {reference.shape} differ in size")
    y, y_ref = block_luminance(image, block), block_luminance(reference, block)
    floor = DARK * y_ref.mean()
    return (numpy.abs(y - y_ref) / numpy.maximum(y_ref, floor)).ravel(), y.mean() / y_ref.mean()
