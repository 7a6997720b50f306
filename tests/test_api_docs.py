"""docs/api.md lists every public name of raster, and nothing that is not one."""

import re
from pathlib import Path

import raster

API = (Path(__file__).resolve().parent.parent / "docs" / "api.md").read_text()


def test_every_public_name_has_an_entry_and_every_entry_is_public():
    documented = re.findall(r"^### `raster\.(\w+)`$", API, flags=re.M)
    missing = sorted(set(raster.__all__) - set(documented))
    assert not missing, f"not in docs/api.md (run python docs/make_api.py): {missing}"
    stale = sorted(set(documented) - set(raster.__all__))
    assert not stale, f"docs/api.md documents names raster no longer exports: {stale}"
    assert len(documented) == len(set(documented))


def test_raster_gl_points_to_its_own_page():
    assert re.search(r"^## raster\.gl$", API, flags=re.M)
    assert "[gl.md](gl.md)" in API
