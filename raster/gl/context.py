"""A GL context: the fixed-function state, the matrix stacks, the framebuffer
and the batch of draws not yet sent to the pipeline.

GL entry points (``raster.gl.api``) act on the *current* context, the one a
``with Context(w, h):`` block (or ``make_current()``) selected.  Draws are
deferred: each ``glEnd``/``glDrawArrays``/``glDrawElements`` appends a
*segment* (its vertices, colours and triangles) to the pending batch, and the
batch goes through ``raster.pipeline.draw`` in one call when the next draw
needs other state, or before anything that looks at pixels (``glClear``,
``glReadPixels``, ``glFlush``/``glFinish``, ``read_color``/``read_depth``).

Segments of one batch may have different modelview matrices (a scene that
pushes, translates and draws many objects is still one batch): a batch whose
segments share one modelview is drawn with it, otherwise each segment is
taken to eye space here, in ``float64`` as the pipeline would, and the batch
is drawn with an identity modelview.

With GL_LIGHTING on, the lighting state (enabled lights, light model,
materials, colour material, normal mode, Phong) is part of what a batch
shares, and a segment carries its normals.  When the modelviews differ the
normals go to eye space here too, each segment through its own inverse
transpose with GL_NORMALIZE or GL_RESCALE_NORMAL applied with its own factor
(``raster.lighting.normal_transform``, the pipeline's), and the batch is
drawn with an identity modelview and the normals as given: the same
arithmetic the pipeline does per vertex, moved ahead.  Lights are already
in eye space (GL transforms them when they are set), so merging modelviews
does not touch them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kernels import matrix as matrix_kernel

from .. import lighting as lowering
from .. import pipeline
from ..framebuffer import Framebuffer
from ..state import DrawState
from . import constants as c
from . import lightstate, texstate
from .errors import NoContext

__all__ = ["Context", "current_context"]

# Stack depths as Mesa 22 reports them (GL's minimums are 32, 2, 2).
MAX_STACK_DEPTH = {c.GL_MODELVIEW: 32, c.GL_PROJECTION: 32, c.GL_TEXTURE: 10}
# glViewport clamps its size to GL_MAX_VIEWPORT_DIMS (Mesa: 16384).
MAX_VIEWPORT = 16384

DEPTH_FUNCS = {
    c.GL_NEVER: "never", c.GL_LESS: "less", c.GL_EQUAL: "equal", c.GL_LEQUAL: "lequal",
    c.GL_GREATER: "greater", c.GL_NOTEQUAL: "notequal", c.GL_GEQUAL: "gequal", c.GL_ALWAYS: "always",
}
CULL_FACES = {c.GL_BACK: "back", c.GL_FRONT: "front", c.GL_FRONT_AND_BACK: "front_and_back"}
FRONT_FACES = {c.GL_CCW: "ccw", c.GL_CW: "cw"}
# GL_PHONG_RASTER (raster's extension) interpolates like GL_SMOOTH and lights per pixel.
SHADE_MODELS = {c.GL_SMOOTH: "smooth", c.GL_FLAT: "flat", c.GL_PHONG_RASTER: "smooth"}

# Every capability glEnable knows, with GL's initial value.
CAPABILITIES = {
    cap: False
    for cap in (
        c.GL_ALPHA_TEST, c.GL_AUTO_NORMAL, c.GL_BLEND, c.GL_COLOR_LOGIC_OP, c.GL_COLOR_MATERIAL,
        c.GL_CULL_FACE, c.GL_DEPTH_TEST, c.GL_FOG, c.GL_LIGHTING, c.GL_LINE_SMOOTH,
        c.GL_LINE_STIPPLE, c.GL_NORMALIZE, c.GL_POINT_SMOOTH, c.GL_POLYGON_OFFSET_FILL,
        c.GL_POLYGON_OFFSET_LINE, c.GL_POLYGON_OFFSET_POINT, c.GL_POLYGON_SMOOTH,
        c.GL_POLYGON_STIPPLE, c.GL_RESCALE_NORMAL, c.GL_SCISSOR_TEST, c.GL_STENCIL_TEST,
        c.GL_TEXTURE_1D, c.GL_TEXTURE_2D, c.GL_TEXTURE_GEN_S, c.GL_TEXTURE_GEN_T,
        c.GL_TEXTURE_GEN_R, c.GL_TEXTURE_GEN_Q,
        c.GL_CLIP_PLANE0, c.GL_CLIP_PLANE1, c.GL_CLIP_PLANE2, c.GL_CLIP_PLANE3,
        c.GL_CLIP_PLANE4, c.GL_CLIP_PLANE5,
        c.GL_LIGHT0, c.GL_LIGHT1, c.GL_LIGHT2, c.GL_LIGHT3, c.GL_LIGHT4, c.GL_LIGHT5,
        c.GL_LIGHT6, c.GL_LIGHT7,
    )
}
CAPABILITIES[c.GL_DITHER] = True
CAPABILITIES[c.GL_MULTISAMPLE] = True

# Capabilities that change the picture and that raster does not implement yet:
# a draw with one of them enabled raises NotImplementedError rather than
# render something Mesa would not.  (The stencil test is absent because a
# context without a stencil buffer passes it always, as GL says; dithering
# and the texgen enables change nothing while texturing is off, and
# GL_MULTISAMPLE nothing in a one-sample context.)
UNIMPLEMENTED = {
    c.GL_ALPHA_TEST: "GL_ALPHA_TEST", c.GL_BLEND: "GL_BLEND",
    c.GL_COLOR_LOGIC_OP: "GL_COLOR_LOGIC_OP", c.GL_FOG: "GL_FOG",
    c.GL_POLYGON_OFFSET_FILL: "GL_POLYGON_OFFSET_FILL", c.GL_POLYGON_SMOOTH: "GL_POLYGON_SMOOTH",
    c.GL_POLYGON_STIPPLE: "GL_POLYGON_STIPPLE", c.GL_TEXTURE_1D: "GL_TEXTURE_1D",
    **{c.GL_CLIP_PLANE0 + i: f"GL_CLIP_PLANE{i}" for i in range(6)},
}

_LIGHTING = c.GL_LIGHTING
CLIENT_ARRAYS = (c.GL_VERTEX_ARRAY, c.GL_COLOR_ARRAY, c.GL_NORMAL_ARRAY, c.GL_TEXTURE_COORD_ARRAY)

_current: "Context | None" = None


def current_context() -> "Context":
    """The current context; ``NoContext`` if none is."""
    if _current is None:
        raise NoContext("no raster.gl context is current: use `with raster.gl.Context(w, h):`")
    return _current


@dataclass
class ClientArray:
    """A client-side array as glVertexPointer/glColorPointer/glNormalPointer left it."""

    size: int
    gl_type: int
    stride: int  # in bytes, as given (0: tightly packed)
    data: np.ndarray  # the caller's array (a view when its dtype matched), 1-D
    snapshot: tuple | None = None  # (count, the array's bytes, converted rows): raster.gl.geometry._snapshot


def keep_pointer(ctx, which, spec: ClientArray) -> None:
    """Make ``spec`` the client array ``which``, with the previous one's snapshot if laid out alike.

    A program sets its pointers again every frame; the snapshot is checked
    against the array's bytes at each draw (``raster.gl.geometry._snapshot``),
    so carrying it over can only save a conversion, never keep a stale one.
    """
    old = ctx.arrays.get(which)
    if old is not None and old.snapshot is not None and (old.size, old.gl_type, old.stride) == (
            spec.size, spec.gl_type, spec.stride) and old.data.nbytes == spec.data.nbytes:
        spec.snapshot = old.snapshot
    ctx.arrays[which] = spec

_NO_NORMAL, _NO_TEXCOORD = (0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0)  # _Segment's defaults


@dataclass(slots=True)
class _Segment:
    # Arrays are the context's own and may be shared between segments (raster.gl.geometry keeps
    # one read-only copy of a client array while its contents stay the same); never written to.
    eye_from_object: np.ndarray  # (4, 4) float64, the stack's own matrix (never changed in place)
    positions: np.ndarray  # (N, 4) float64, object space
    colors: np.ndarray | None  # (N, 4) float32, not yet clamped (the context's own copy), or None
    color: tuple  # the constant colour when ``colors`` is None (clamped unless lit)
    triangles: np.ndarray  # (M, 3) integers into this segment's vertices (int64, or a GL_TRIANGLES list's own type)
    normals: np.ndarray | None = None  # (N, 3) float64 object-space normals (lit draws), or None
    normal: tuple = (0.0, 0.0, 1.0)  # the constant normal when ``normals`` is None (unread when unlit)
    texcoords: np.ndarray | None = None  # (N, 4) float64 texture coordinates (textured draws), or None
    texcoord: tuple = (0.0, 0.0, 0.0, 1.0)  # the constant coordinate when ``texcoords`` is None
    # A run of draws of these same arrays one after another (a cube per object), one modelview
    # each, the first being ``eye_from_object``; None for a single draw.
    modelviews: list | None = None


class Context:
    """An offscreen GL context of ``width`` x ``height`` RGBA8 pixels with a depth buffer.

    ``with Context(w, h) as ctx:`` makes it current for the block (the
    previously current context, if any, is current again after it).
    ``error_checking=False`` turns off the PyOpenGL-style exceptions: errors
    are then only recorded, the first one sticking until ``glGetError``.
    ``samples`` (1, 4, 8 or 16) chooses a multisample framebuffer, as a
    visual's sample count is chosen when a window context is made:
    GL_MULTISAMPLE (on by default) then covers and depth-tests per sample
    and shades once per pixel; glReadPixels reads the resolved image.
    """

    def __init__(self, width: int, height: int, *, samples: int = 1, error_checking: bool = True):
        self.framebuffer = Framebuffer(width, height, samples=samples)
        self.samples = self.framebuffer.samples
        self.width = self.framebuffer.width
        self.height = self.framebuffer.height
        self.error_checking = bool(error_checking)
        self._previous: list[Context | None] = []
        # Statistics a test (or a curious user) can read.
        self.pipeline_draws = 0  # calls of raster.pipeline.draw
        self.segments_drawn = 0  # glEnd/glDrawArrays/glDrawElements that reached the pipeline

        # -- errors; PyOpenGL's checker is off between glBegin and glEnd
        self.error = c.GL_NO_ERROR
        self.checking = True

        # -- state, with GL's initial values
        self.viewport = (0, 0, self.width, self.height)
        self.depth_range = (0.0, 1.0)
        self.scissor_box = (0, 0, self.width, self.height)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_depth = 1.0
        self.enabled = dict(CAPABILITIES)
        self.client_enabled = {a: False for a in CLIENT_ARRAYS}
        self.depth_func = c.GL_LESS
        self.depth_write = True
        self.cull_face_mode = c.GL_BACK
        self.front_face = c.GL_CCW
        self.shade_model = c.GL_SMOOTH
        self.color = (1.0, 1.0, 1.0, 1.0)  # current colour, unclamped as GL keeps it
        self.normal = (0.0, 0.0, 1.0)  # current normal, as given
        self.pack_alignment = 4
        self.unpack_alignment = 4
        self.hints: dict[int, int] = {}

        self.matrix_mode = c.GL_MODELVIEW
        self.stacks = {mode: [np.eye(4)] for mode in MAX_STACK_DEPTH}  # the lists are never replaced
        # The stacks the per-object calls and draws read, looked up once (glMatrixMode sets the first two).
        self.stack = self.stacks[c.GL_MODELVIEW]  # the current one
        self.stack_depth = MAX_STACK_DEPTH[c.GL_MODELVIEW]
        self.modelview_stack = self.stacks[c.GL_MODELVIEW]
        self.projection_stack = self.stacks[c.GL_PROJECTION]
        self.texture_stack = self.stacks[c.GL_TEXTURE]

        self.arrays: dict[int, ClientArray] = {}
        # (mode, count, index type) -> (the indices' bytes, triangles, vertex count) of long
        # index lists (raster.gl.geometry._long_elements)
        self.element_lists: dict = {}
        self.last_elements = None  # the last short list's (mode, count, type, dtype, bytes, triangles, n)

        # -- lighting (raster.gl.lightstate): lights in eye space, GL's defaults
        self.lights = [lightstate.default_light(i) for i in range(lightstate.MAX_LIGHTS)]
        self.light_model_ambient = lightstate.f32((0.2, 0.2, 0.2, 1.0))
        self.local_viewer = False
        self.two_side = False
        self.color_control = c.GL_SINGLE_COLOR
        self.materials = {c.GL_FRONT: lightstate.default_material(), c.GL_BACK: lightstate.default_material()}
        self.color_indexes = {c.GL_FRONT: (0.0, 1.0, 1.0), c.GL_BACK: (0.0, 1.0, 1.0)}
        self.color_material_face = c.GL_FRONT_AND_BACK
        self.color_material_mode = c.GL_AMBIENT_AND_DIFFUSE
        self._lighting_key = None  # lightstate.lighting_key, cached until lighting_changed()

        # -- texturing (raster.gl.texstate)
        self.tex = texstate.TexState()
        self.texcoord = (0.0, 0.0, 0.0, 1.0)  # current texture coordinate (s, t, r, q)

        # -- glBegin/glEnd
        self.in_begin = False
        self.begin_mode = None
        self.begin_positions: list = []
        self.begin_colors: list = []
        self.begin_normal = self.normal  # the current normal at glBegin
        self.begin_normal_changes: list = []  # (vertex index, normal) of glNormal calls inside
        self.begin_material_changes: list = []  # (vertex index, face, field, value) of glMaterial calls inside
        self.begin_texcoord = self.texcoord  # the current texture coordinate at glBegin
        self.begin_texcoord_changes: list = []  # (vertex index, coordinate) of glTexCoord calls inside

        # -- the pending batch
        self._batch_key = None
        self._batch_state: DrawState | None = None
        self._segments: list[_Segment] = []
        # Bumped by every GL call that may change what _draw_key reads (raster.gl.entry); with
        # the identity of the matrices it reads, it lets submit reuse the last key.
        self.state_serial = 0
        self._key_cache = None  # (serial, projection, texture matrix, modelview or None, lit, key)
        self._finite_positions = None  # the last positions array found all finite
        self._kept_colors = None  # (snapshot, prepare, prepared colours): _prepared_colors
        # (submit's arguments, the current normal and texture coordinate, the modelviews of the
        # run they extended): submit's shortcut for the same draw again, None when it may not apply
        self._run = None

    # -- being current --------------------------------------------------------

    def make_current(self) -> None:
        """Make this the context GL calls act on."""
        global _current
        _current = self

    def __enter__(self) -> "Context":
        global _current
        self._previous.append(_current)
        _current = self
        return self

    def __exit__(self, *exc) -> None:
        global _current
        if exc[0] is None:
            self.flush()
        _current = self._previous.pop()

    # -- reading the picture ------------------------------------------------------

    def read_color(self) -> np.ndarray:
        """The colour buffer, (H, W, 4) uint8, row 0 at the top."""
        self.flush()
        return self.framebuffer.read_color()

    def read_depth(self) -> np.ndarray:
        """The depth buffer, (H, W) float32 window depth, row 0 at the top."""
        self.flush()
        return self.framebuffer.read_depth()

    # -- errors ----------------------------------------------------------------------

    def record(self, code: int) -> None:
        """Record a GL error; as in GL, the first one sticks until glGetError."""
        if self.error == c.GL_NO_ERROR:
            self.error = code

    def take_error(self) -> int:
        code, self.error = self.error, c.GL_NO_ERROR
        return code

    # -- matrices --------------------------------------------------------------------

    def set_matrix_mode(self, mode: int) -> None:
        """Make ``mode``'s stack the one matrix calls act on (``mode`` already validated)."""
        self.matrix_mode = mode
        self.stack = self.stacks[mode]
        self.stack_depth = MAX_STACK_DEPTH[mode]

    @property
    def modelview(self) -> np.ndarray:
        return self.modelview_stack[-1]

    @property
    def projection(self) -> np.ndarray:
        return self.projection_stack[-1]

    def set_matrix(self, m: np.ndarray) -> None:
        """Replace the top of the current stack (C-order float64, as kernels.matrix takes it)."""
        self.stack[-1] = np.ascontiguousarray(m, dtype=np.float64)

    # -- drawing -----------------------------------------------------------------------

    def lighting_changed(self) -> None:
        """Forget the cached lighting key: some lighting state changed."""
        self._lighting_key = None
        self.state_serial += 1

    @property
    def lit(self) -> bool:
        return self.enabled[c.GL_LIGHTING]

    def _draw_key(self, lit: bool):
        """Everything but the modelview that a batch must share, hashable."""
        cull = CULL_FACES[self.cull_face_mode] if self.enabled[c.GL_CULL_FACE] else None
        scissor = self.scissor_box if self.enabled[c.GL_SCISSOR_TEST] else None
        lighting = None
        if lit:
            if self._lighting_key is None:
                self._lighting_key = lightstate.lighting_key(self)
            lighting = self._lighting_key
        return (
            self.projection.tobytes(), self.viewport, self.depth_range,
            self.enabled[c.GL_DEPTH_TEST], self.depth_func, self.depth_write, cull,
            self.front_face, self.shade_model, scissor, self.enabled[c.GL_MULTISAMPLE], lighting,
            texstate.texture_key(self),
        )

    def _check_implemented(self) -> None:
        missing = [name for cap, name in UNIMPLEMENTED.items() if self.enabled[cap]]
        if missing:
            raise NotImplementedError(
                f"raster.gl cannot draw with {', '.join(missing)} enabled yet "
                "(see docs/gl.md for the supported subset)"
            )

    def _current_key(self, lit: bool):
        """The draw key, or None when the state draws nothing at all; checked once per state.

        Reused while no GL call that may change draw state was made (``state_serial``) and
        the projection, texture matrix and (when texgen reads it) modelview on top of their
        stacks are the same objects: matrices are replaced, never changed in place.
        """
        projection, texture_matrix = self.projection_stack[-1], self.texture_stack[-1]
        cache = self._key_cache
        if (cache is not None and cache[0] == self.state_serial and cache[1] is projection
                and cache[2] is texture_matrix and cache[4] == lit
                and (cache[3] is None or cache[3] is self.modelview_stack[-1])):
            return cache[5]
        self._check_implemented()
        key = self._draw_key(lit)
        if (self.viewport[2] == 0 or self.viewport[3] == 0  # a viewport without area draws nothing
                or (self.enabled[c.GL_SCISSOR_TEST] and (self.scissor_box[2] == 0 or self.scissor_box[3] == 0))
                or not np.isfinite(projection).all()):  # every vertex non-finite in clip space: dropped
            key = None
        texgen_mv = key is not None and key[-1] is not None and key[-1][3] is not None
        mv = self.modelview_stack[-1] if texgen_mv else None
        self._key_cache = (self.state_serial, projection, texture_matrix, mv, lit, key)
        return key

    def submit(self, positions: np.ndarray, triangles: np.ndarray, colors, normals=None,
               unlit: bool = False, texcoords=None) -> None:
        """Queue one draw.

        ``positions`` (N, 4) float64 in object space, ``triangles`` (M, 3)
        int64 into them, ``colors`` (N, 4) float RGBA per vertex or one RGBA
        tuple for all (unclamped, as GL's current colour is kept);
        ``normals`` (N, 3) float64 object-space normals, one tuple for all,
        or None for the current normal (read only with GL_LIGHTING on or a
        sphere-mapped texture); ``texcoords`` (N, 4) float64 texture
        coordinates, one tuple for all, or None for the current one (read
        only while texturing).
        ``unlit`` draws without lighting whatever GL_LIGHTING says (colours
        lit already, see raster.gl.geometry's per-vertex materials).
        """
        lit = self.enabled[_LIGHTING] and not unlit
        key = self._current_key(lit)
        run = self._run
        if (run is not None and key is self._batch_key and positions is run[0] and triangles is run[1]
                and colors is run[2] and normals is run[3] and texcoords is run[4]
                and self.normal is run[5] and self.texcoord is run[6]):
            # The same arguments and state as the draw that extended the last run: one more of it.
            run[7].append(self.modelview_stack[-1])
            return
        given = (positions, triangles, colors, normals, texcoords, self.normal, self.texcoord)
        self._run = None
        # Primitives with a non-finite vertex are dropped, as Mesa drops them.
        if positions is not self._finite_positions:
            bad = ~np.isfinite(positions).all(axis=1)
            if bad.any():
                if len(triangles):
                    triangles = triangles[~bad[triangles].any(axis=1)]
            elif not positions.flags.writeable:  # a snapshot that cannot change: remember it
                self._finite_positions = positions
        if len(triangles) == 0 or key is None:
            return
        # A non-finite modelview draws nothing either: flush drops those segments.
        mv = self.modelview_stack[-1]
        if key is not self._batch_key:
            if key != self._batch_key:
                self.flush()
                self._batch_key = key
                self._batch_state = self._draw_state(lit)
            self._batch_key = key  # an equal key made anew: the same batch
        color_array = color = None
        if lit and not self.enabled[c.GL_COLOR_MATERIAL]:
            color = (1.0, 1.0, 1.0, 1.0)  # lighting ignores the colour without colour material
        elif isinstance(colors, tuple):
            color = _nan_to_one(colors) if lit else _clamp_color(colors)
        else:  # clamped (unlit) at flush, over the whole batch at once
            color_array = colors
        normal_array, normal = None, _NO_NORMAL
        if lit or (key[-1] is not None and texstate.sphere_mapped(self)):
            if normals is None:
                normals = self.normal
            if isinstance(normals, tuple):
                normal = normals
            else:
                normal_array = normals
        texcoord_array, texcoord = None, _NO_TEXCOORD
        if key[-1] is not None:
            if texcoords is None:
                texcoords = self.texcoord
            if isinstance(texcoords, tuple):
                texcoord = texcoords
            else:
                texcoord_array = texcoords
        segments = self._segments
        if segments:
            last = segments[-1]
            if (last.positions is positions and last.triangles is triangles and last.colors is color_array
                    and last.normals is normal_array and last.texcoords is texcoord_array
                    and last.color == color and last.normal == normal and last.texcoord == texcoord):
                # The same mesh again (under another modelview, or the same): one more of its run.
                if last.modelviews is None:
                    last.modelviews = [last.eye_from_object, mv]
                else:
                    last.modelviews.append(mv)
                if positions is self._finite_positions and triangles is given[1]:
                    self._run = given + (last.modelviews,)  # the next such draw takes the path above
                return
        segments.append(_Segment(mv, positions, color_array, color, triangles, normal_array, normal,
                                 texcoord_array, texcoord))

    def _prepared_colors(self, colors: np.ndarray, prepare) -> np.ndarray:
        """``prepare(colors)`` (clamped, or NaN as 1), kept for a snapshot: a read-only array
        raster.gl owns holds the same colours as long as it exists (a big mesh redrawn each
        frame prepares its colours once)."""
        kept = self._kept_colors
        if kept is not None and kept[0] is colors and kept[1] is prepare:
            return kept[2]
        out = prepare(colors)
        if not colors.flags.writeable:
            self._kept_colors = (colors, prepare, out)
        return out

    def _draw_state(self, lit: bool) -> DrawState:
        key = self._batch_key
        return DrawState(
            eye_from_object=np.eye(4),
            clip_from_eye=self.projection.copy(),
            viewport=self.viewport,
            depth_range=self.depth_range,
            depth_test=key[3],
            depth_func=DEPTH_FUNCS[self.depth_func],
            depth_write=self.depth_write,
            cull_face=key[6],
            front_face=FRONT_FACES[self.front_face],
            shade_model=SHADE_MODELS[self.shade_model],
            scissor=key[9],
            multisample=key[10],
            lighting=lightstate.lighting_state(self) if lit else None,
            texture=texstate.texture_state(self) if key[-1] is not None else None,
        )

    def flush(self) -> None:
        """Send the pending batch through the pipeline (one call)."""
        segments = self._segments
        if not segments:
            return
        state = self._batch_state
        self._segments = []
        self._batch_key = None
        self._batch_state = None
        self._run = None

        segments, eye_from_object = _finite_segments(*_per_draw(segments))
        if not segments:
            return
        lit = state.lighting
        one_modelview = eye_from_object.ndim == 2
        # One mesh drawn many times (a cube per object): the same arrays in every segment.
        first = segments[0]
        instanced = len(segments) > 1 and all(
            s is first or (s.positions is first.positions and s.triangles is first.triangles
                           and s.colors is first.colors)
            for s in segments)
        if instanced:
            counts = np.full(len(segments), len(first.positions), dtype=np.int64)
        else:
            counts = np.fromiter((len(s.positions) for s in segments), dtype=np.int64, count=len(segments))
        if one_modelview:
            state.eye_from_object = eye_from_object
            positions = first.positions if len(segments) == 1 else np.concatenate([s.positions for s in segments])
        else:
            # Different modelviews in one batch: to eye space here, in float64, with the
            # pipeline's own arithmetic (kernels.vertex.transform's eye step).
            # The batch's arrays live in the pipeline's workspace (fresh ones cost page faults every frame).
            positions = pipeline.workspace.get("gl_pos_eye", (int(counts.sum()), 4), np.float64)
            if instanced:
                matrix_kernel.eye_instances(np.ascontiguousarray(first.positions, dtype=np.float64),
                                            eye_from_object, positions)
            else:
                which = np.repeat(np.arange(len(segments), dtype=np.int64), counts)
                matrix_kernel.eye_positions(np.ascontiguousarray(np.concatenate([s.positions for s in segments]),
                                                                 dtype=np.float64),
                                            which, eye_from_object, positions)

        normals = None
        if lit is not None:
            if one_modelview:
                if all(s.normals is None for s in segments) and len({s.normal for s in segments}) == 1:
                    state.normal = segments[0].normal
                else:
                    normals = _joined_normals(segments)
            else:
                normals = _eye_normals(segments, eye_from_object, lit.normals)
                lit.normals = "as_given"  # done here, per segment

        # Each segment's triangles index its own vertices: shifted by where those start.
        if len(segments) == 1:
            triangles = first.triangles
        elif instanced:
            shift = np.arange(0, len(positions), len(first.positions), dtype=np.int64)
            per = first.triangles.shape[0]
            triangles = pipeline.workspace.get("gl_triangles", (len(segments) * per, 3), np.int64)
            np.add(first.triangles[None, :, :], shift[:, None, None], out=triangles.reshape(len(segments), per, 3))
        else:
            starts = np.cumsum(counts) - counts
            tri_counts = np.fromiter((len(s.triangles) for s in segments), dtype=np.int64, count=len(segments))
            triangles = (np.concatenate([s.triangles for s in segments])
                         + np.repeat(starts, tri_counts)[:, None])

        colors = None
        if all(s.colors is None for s in segments) and len({s.color for s in segments}) == 1:
            state.color = first.color
        else:
            # GL clamps colours for rasterization, but a colour that colour material
            # takes into the lighting equation enters it unclamped.
            prepare = _clamp_colors if lit is None else _nan_to_one_array
            if instanced and first.colors is not None:  # prepared once, then repeated
                one = prepare(first.colors)
                colors = pipeline.workspace.get("gl_colors", (len(segments) * len(one), 4), np.float32)
                colors.reshape(len(segments), len(one), 4)[:] = one
            else:
                parts = []
                for s in segments:
                    if s.colors is None:
                        parts.append(np.broadcast_to(np.asarray(s.color, np.float32), (len(s.positions), 4)))
                    else:
                        parts.append(s.colors)
                colors = (self._prepared_colors(parts[0], prepare) if len(parts) == 1
                          else prepare(np.concatenate(parts)))

        texcoords = None
        tex = state.texture
        if tex is not None:
            if all(s.texcoords is None for s in segments) and len({s.texcoord for s in segments}) == 1:
                state.texcoord = segments[0].texcoord
            elif len(segments) == 1:
                texcoords = first.texcoords
            else:
                texcoords = np.concatenate([
                    s.texcoords if s.texcoords is not None
                    else np.broadcast_to(np.asarray(s.texcoord, np.float64), (len(s.positions), 4))
                    for s in segments])
            if lit is None and any(g is not None and g[0] == "sphere_map" for g in tex.gen):
                # Sphere mapping reads the normals; texgen batches share one modelview (the draw key).
                if all(s.normals is None for s in segments) and len({s.normal for s in segments}) == 1:
                    state.normal = segments[0].normal
                else:
                    normals = _joined_normals(segments)

        self.pipeline_draws += 1
        self.segments_drawn += len(segments)
        # The writeable bases of shared read-only snapshots (a one-segment batch): the kernels
        # are compiled for writeable arrays, and a read-only one would compile another variant.
        positions = _writeable(np.ascontiguousarray(positions))
        triangles = _writeable(np.ascontiguousarray(triangles))  # any integer type the pipeline takes
        if normals is not None:
            normals = _writeable(normals)
        if texcoords is not None:
            texcoords = _writeable(texcoords)
        if tex is not None:
            pipeline.draw(self.framebuffer, state, positions, triangles, colors, normals=normals,
                          texcoords=texcoords)
        elif lit is None:
            pipeline.draw(self.framebuffer, state, positions, triangles, colors)
        else:
            pipeline.draw(self.framebuffer, state, positions, triangles, colors, normals=normals)


def _writeable(a: np.ndarray) -> np.ndarray:
    """``a`` as a writeable array for the pipeline (which only reads it): the writeable base of
    one of raster.gl's read-only views (``geometry.read_only``), else a copy."""
    if a.flags.writeable:
        return a
    base = a.base
    if (type(base) is np.ndarray and base.flags.writeable and base.shape == a.shape
            and base.strides == a.strides and base.dtype == a.dtype
            and base.__array_interface__["data"][0] == a.__array_interface__["data"][0]):
        return base
    return a.copy()


def _per_draw(segments: list):
    """(segments, modelviews), one of each per draw: a run (``_Segment.modelviews``) repeats its segment."""
    if len(segments) == 1 and segments[0].modelviews is not None:  # one mesh, many modelviews
        return [segments[0]] * len(segments[0].modelviews), segments[0].modelviews
    draws, modelviews = [], []
    for s in segments:
        if s.modelviews is None:
            draws.append(s)
            modelviews.append(s.eye_from_object)
        else:
            draws.extend([s] * len(s.modelviews))
            modelviews.extend(s.modelviews)
    return draws, modelviews


def _finite_segments(segments: list, modelviews: list):
    """The segments whose modelview is finite (the others draw nothing), and their modelview:
    one (4, 4) matrix when they share it, else (S, 4, 4) one per segment."""
    first = modelviews[0]
    if all(m is first for m in modelviews):  # pushed and popped, or never changed
        return (segments, first) if np.isfinite(first).all() else ([], first)
    mats = np.array(modelviews, dtype=np.float64)  # (S, 4, 4); faster than np.stack
    finite = np.isfinite(mats).all(axis=(1, 2))
    if not finite.all():
        segments = [s for s, ok in zip(segments, finite.tolist()) if ok]
        if not segments:
            return segments, first
        mats = np.ascontiguousarray(mats[finite])
    if (mats == mats[0]).all():
        return segments, mats[0]
    return segments, mats


def _joined_normals(segments: list) -> np.ndarray:
    """The segments' object-space normals, one after another (a lone segment's as they are)."""
    if len(segments) == 1:
        return _object_normals(segments[0])
    return np.concatenate([_object_normals(s) for s in segments])


def _object_normals(s: _Segment) -> np.ndarray:
    if s.normals is not None:
        return s.normals
    return np.broadcast_to(np.asarray(s.normal, dtype=np.float64), (len(s.positions), 3))


def _eye_normals(segments: list, eye_from_object: np.ndarray, mode: str) -> np.ndarray:
    """The segments' normals in eye space as the pipeline's vertex stage makes them, each for its
    own modelview (``eye_from_object`` (S, 4, 4)): the inverse transpose, then GL_NORMALIZE or
    GL_RESCALE_NORMAL (``mode``).

    ``raster.lighting.normal_transform`` per segment, vectorised over them: one stacked
    inverse (the same LAPACK solve per matrix) unless one is singular.
    """
    m3 = np.ascontiguousarray(eye_from_object[:, :3, :3])
    try:
        inv = np.linalg.inv(m3)
        nm = inv.transpose(0, 2, 1)
        rows = np.linalg.norm(inv[:, 2], axis=1)
        rescale = np.divide(1.0, rows, out=np.zeros_like(rows), where=rows > 0)
    except np.linalg.LinAlgError:  # a singular one among them: the pipeline's rule for each
        parts = [lowering.normal_transform(np.ascontiguousarray(m), mode) for m in eye_from_object]
        nm = np.stack([p[0] for p in parts])
        rescale = np.array([p[2] for p in parts])
    counts = np.array([len(s.positions) for s in segments])
    which = np.repeat(np.arange(len(segments)), counts)
    given = np.concatenate([_object_normals(s) for s in segments])
    eye = np.einsum("nij,nj->ni", nm[which], given)
    if mode == "normalize":
        length = np.sqrt(np.einsum("ij,ij->i", eye, eye))[:, None]
        eye = np.divide(eye, length, out=eye.copy(), where=length > 0.0)
    elif mode == "rescale":
        eye *= rescale[which][:, None]
    return eye


def _nan_to_one(rgba) -> tuple:
    return tuple(1.0 if v != v else float(v) for v in rgba)


def _nan_to_one_array(colors: np.ndarray) -> np.ndarray:
    out = np.array(colors, dtype=np.float32)
    out[np.isnan(out)] = 1.0
    return out


def _clamp_color(rgba) -> tuple:
    """GL clamps vertex colours to [0, 1] before rasterization; NaN becomes 1 as on llvmpipe."""
    out = []
    for v in rgba:
        v = float(v)
        out.append(1.0 if v != v else min(max(v, 0.0), 1.0))
    return tuple(out)


def _clamp_colors(colors: np.ndarray) -> np.ndarray:
    """Clamped to [0, 1] as a new contiguous float32 array, NaN as 1 (see _clamp_color)."""
    out = np.clip(colors, 0.0, 1.0, dtype=np.float32)
    out[np.isnan(out)] = 1.0
    return out
