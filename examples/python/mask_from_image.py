"""A mask from an image with PIL: dark pixels are the shape (python3 mask_from_image.py [IMAGE [OUT.png]])."""
import sys

import numpy as np
from PIL import Image, ImageDraw

import alphadecomp

image = Image.open(sys.argv[1]).convert("L") if len(sys.argv) > 1 else Image.new("L", (120, 80), 255)
if len(sys.argv) == 1:  # no file given: draw a dumbbell
    draw = ImageDraw.Draw(image)
    draw.ellipse((4, 8, 54, 72), fill=0), draw.ellipse((66, 8, 116, 72), fill=0), draw.rectangle((30, 32, 90, 48), fill=0)
mask = np.asarray(image) < 128                   # row 0 at the top; in the result y is up, a pixel is 1 x 1
result = alphadecomp.decompose(mask)             # origin=(x, y), pixel_size=s place it in other units
for part in result.components:
    print(f"part {part.index}: {part.area:.0f} pixels, cuts {list(part.cuts)}")
if len(sys.argv) > 2:
    result.plot().figure.savefig(sys.argv[2])    # matplotlib
