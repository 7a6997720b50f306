"""The README's gallery: each picture is in docs/images, named in raster.gallery, and is what its command makes."""

import re
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from raster import gallery

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text()


def test_every_gallery_picture_is_in_the_readme_and_committed_and_no_other():
    shown = set(re.findall(r"\(docs/images/gallery-([a-z_]+)\.png\)", README))
    assert shown == set(gallery.GALLERY)
    for name in gallery.GALLERY:
        image = iio.imread(ROOT / "docs" / "images" / f"gallery-{name}.png")
        assert image.ndim == 3 and image.shape[2] in (3, 4) and image.std() > 10  # a picture, not a blank
        assert (ROOT / "docs" / "images" / f"gallery-{name}.png").stat().st_size < 200_000


@pytest.mark.parametrize("name", ["shading", "gl", "spin"])
def test_the_committed_picture_is_what_the_command_makes(name, tmp_path):
    assert gallery.main(["--out", str(tmp_path), name]) == 0
    made = iio.imread(tmp_path / f"gallery-{name}.png").astype(int)
    committed = iio.imread(ROOT / "docs" / "images" / f"gallery-{name}.png").astype(int)
    assert made.shape == committed.shape
    # Within rounding, so that a small change to the rasterizer does not call for new pictures at once.
    assert np.abs(made - committed).mean() < 1.0, f"regenerate: python -m raster.gallery {name}"


def test_unknown_names_are_refused(capsys):
    with pytest.raises(SystemExit):
        gallery.main(["nosuch"])
    assert "no gallery picture named nosuch" in capsys.readouterr().err
