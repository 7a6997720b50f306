"""Write docs/api.md: every name in ``raster.__all__``, its signature and its docstring.

    python docs/make_api.py          # from the repository root

The page is made from the code, so a name added to ``raster.__all__`` shows
up the next time this runs (in the section ``SECTIONS`` gives it, else in
"Other names"); tests/test_api_docs.py checks that none is missing.
"""

from __future__ import annotations

import inspect
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import raster  # noqa: E402

SECTIONS = [
    ("Scenes and rendering", "What is drawn, and the call that draws it.",
     ["render", "Frame", "Scene", "Mesh", "Material", "Light", "Texture", "load", "models"]),
    ("Cameras and transforms", "4x4 float64 matrices on column vectors, named by the spaces they map between.",
     ["Camera", "look_at", "view_from_vrp", "perspective", "frustum", "ortho", "oblique", "translate", "rotate",
      "scale", "viewport", "normal_matrix"]),
    ("Outputs and notebooks", "Depth, normals and ids beside colour; pictures side by side.",
     ["outputs", "preview", "frames_grid"]),
    ("Animations", "Camera paths and the files they are rendered to (docs/animation.md).",
     ["turntable", "keyframes", "animate"]),
    ("Many frames at once", "Batches here, in local processes or on a Dask cluster (docs/batch.md).",
     ["render_many", "iter_frames", "Job"]),
    ("Texture mappings", "Texture coordinates for meshes.", ["texmap"]),
    ("Lower level", "The pieces ``render`` and ``raster.gl`` share.", ["Framebuffer", "DrawState"]),
]


def _md(text: str) -> str:
    """reST's ``literal`` as Markdown's `literal`."""
    return re.sub(r"``(.+?)``", r"`\1`", text)


def _doc(obj) -> str:
    return _md(inspect.cleandoc(obj.__doc__)) if obj.__doc__ else "(no docstring)"


def _first_paragraph(obj) -> str:
    return " ".join(_doc(obj).split("\n\n")[0].split())


def _signature(obj, method: bool = False) -> str:
    """The call's parameters and defaults, without annotations (the docstrings say the types), without self."""
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return "(...)"
    params = [p.replace(annotation=inspect.Parameter.empty) for p in sig.parameters.values()]
    if method and params and params[0].name in ("self", "cls"):
        params = params[1:]
    return str(sig.replace(parameters=params, return_annotation=inspect.Signature.empty))


def _members(cls) -> list[tuple[str, object]]:
    """Public methods, class methods and properties that ``cls`` itself defines."""
    out = []
    for name, value in vars(cls).items():
        if name.startswith("_"):
            continue
        if isinstance(value, (classmethod, staticmethod)):
            value = value.__func__
        if inspect.isfunction(value) or isinstance(value, property):
            out.append((name, value))
    return out


def _module_names(module) -> list[str]:
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n, v in vars(module).items()
                 if not n.startswith("_") and getattr(v, "__module__", None) == module.__name__
                 and (inspect.isfunction(v) or inspect.isclass(v))]
    return list(names)


def entry(name: str) -> str:
    obj = getattr(raster, name)
    lines = [f"### `raster.{name}`", ""]
    if inspect.ismodule(obj):
        lines += [_doc(obj).split("\n\n")[0], ""]
        for sub in _module_names(obj):
            value = getattr(obj, sub)
            if callable(value):
                doc = f": {_first_paragraph(value)}" if value.__doc__ else ""
                lines.append(f"- `{name}.{sub}{_signature(value)}`{doc}")
            else:
                lines.append(f"- `{name}.{sub}`")
    elif inspect.isclass(obj):
        lines += ["```python", f"raster.{name}{_signature(obj)}", "```", "", _doc(obj), ""]
        for member, value in _members(obj):
            doc = value.fget if isinstance(value, property) else value
            what = f"`.{member}`" if isinstance(value, property) else f"`.{member}{_signature(value, method=True)}`"
            lines.append(f"- {what}" + (f": {_first_paragraph(doc)}" if doc.__doc__ else ""))
    else:
        lines += ["```python", f"raster.{name}{_signature(obj)}", "```", "", _doc(obj)]
    return "\n".join(lines).rstrip() + "\n"


def page() -> str:
    placed = [n for _, _, names in SECTIONS for n in names]
    public = list(raster.__all__)
    other = [n for n in public if n not in placed]
    sections = [(title, blurb, [n for n in names if n in public]) for title, blurb, names in SECTIONS]
    if other:
        sections.append(("Other names", "Names not yet given a section in docs/make_api.py.", other))
    out = ["# API reference", "",
           "Every public name of `raster` (`raster.__all__`), with its signature and docstring. "
           "Made from the code by `python docs/make_api.py`; the README has a tour and the pages under "
           "docs/ the background.", ""]
    for title, _, names in sections:
        if names:
            out.append(f"- [{title}](#{title.lower().replace(' ', '-')}): " + ", ".join(f"`{n}`" for n in names))
    out += ["- [`raster.gl`](#rastergl): the fixed-function GL front end, PyOpenGL's names", ""]
    for title, blurb, names in sections:
        if not names:
            continue
        out += [f"## {title}", "", _md(blurb), ""]
        out += [entry(n) for n in names]
    out += ["## raster.gl", "",
            "`import raster.gl as gl`: the names of PyOpenGL's `OpenGL.GL` and `OpenGL.GLU` for the "
            "fixed-function subset (`glBegin`, `glDrawElements`, `glLightfv`, `glTexImage2D`, `gluLookAt`, ...), "
            "plus `gl.Context(width, height)` to draw into and read back. Its names, errors and differences "
            "from GL are listed in [gl.md](gl.md).", ""]
    return "\n".join(out)


if __name__ == "__main__":
    target = ROOT / "docs" / "api.md"
    target.write_text(page())
    print(f"wrote {target} ({len(raster.__all__)} names)")
