"""The feature set: the one contract between ``raster/`` and the kernels.

A kernel variant is compiled for one integer key built from these bits; the
raster kernel branches on ``key & BIT`` with the key a compile-time literal,
so the pieces a scene does not use are folded away, not tested per pixel.
Only what changes the code belongs here; everything else is a run-time
argument.
"""

DEPTH_TEST = 1 << 0  # compare against the depth buffer (GL_DEPTH_TEST)
DEPTH_WRITE = 1 << 1  # write depth where the test passes (GL_DEPTH_TEST and glDepthMask)
INTERP_COLOR = 1 << 2  # Gouraud: interpolate vertex colours; otherwise one colour per triangle
PERSPECTIVE = 1 << 3  # 1/w varies over a triangle: divide per pixel for perspective-correct attributes
DEPTH_FUNC_SHIFT = 4  # three bits: the depth comparison, one of DEPTH_FUNCS
DEPTH_FUNC_MASK = 7 << DEPTH_FUNC_SHIFT
SECONDARY = 1 << 7  # with INTERP_COLOR: attributes are rgba + specular rgb, added per pixel
PHONG = 1 << 8  # light per pixel: attributes are eye normal and eye position
PHONG_COLOR = 1 << 9  # with PHONG: the vertex colour follows (colour material)
PHONG_SEPARATE = 1 << 10  # with PHONG: clamp primary and specular apart before adding them
TEXTURE = 1 << 11  # sample the bound texture and combine it with the fragment colour
TEX_MIN_SHIFT = 12  # three bits: kernels.texture's minification filter code
TEX_MAG_LINEAR = 1 << 15  # magnification filter LINEAR (else NEAREST)
TEX_WRAP_S_SHIFT = 16  # two bits: kernels.texture's wrap code for s
TEX_WRAP_T_SHIFT = 18  # two bits: the same for t
TEX_ENV_SHIFT = 20  # two bits: the texture environment, one of TEX_ENVS
TEX_SEPARATE = 1 << 22  # with TEXTURE (Gouraud or flat): the specular colour is added after texturing
SAMPLES_SHIFT = 23  # two bits: kernels.multisample's sample-count code; 0 is one sample (none of its code)
SAMPLES_MASK = 3 << SAMPLES_SHIFT
SAMPLES_AT_CENTRE = 1 << 25  # with SAMPLES: every sample at the pixel centre (GL_MULTISAMPLE disabled)
# With INTERP_COLOR: a triangle's vertices share one alpha (unlit colours of one alpha, or lit
# without colour material on the diffuse colour): vertex 0's is the fragment's, not interpolated.
ONE_ALPHA = 1 << 26

TEX_ENVS = ("modulate", "replace", "decal", "blend")
MODULATE, REPLACE, DECAL, BLEND = range(4)

# The order matches GL's enums (GL_NEVER + i), so GL's value minus GL_NEVER is the code.
NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS = range(8)
DEPTH_FUNCS = ("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")


def depth_func_of(key: int) -> int:
    return (key >> DEPTH_FUNC_SHIFT) & 7


def describe(key: int) -> str:
    """A readable name for a key, for compile-time reports."""
    parts = []
    if key & DEPTH_TEST:
        parts.append("depth-" + DEPTH_FUNCS[depth_func_of(key)])
    if key & DEPTH_WRITE:
        parts.append("zwrite")
    if key & PHONG:
        parts.append("phong" + ("+colormaterial" if key & PHONG_COLOR else ""))
    else:
        parts.append("gouraud" if key & INTERP_COLOR else "flat")
    if key & (SECONDARY | PHONG_SEPARATE | TEX_SEPARATE):
        parts.append("separate-specular")
    if key & TEXTURE:
        parts.append(f"texture(min={(key >> TEX_MIN_SHIFT) & 7},mag={int(bool(key & TEX_MAG_LINEAR))},"
                     f"wrap={(key >> TEX_WRAP_S_SHIFT) & 3}{(key >> TEX_WRAP_T_SHIFT) & 3},"
                     f"{TEX_ENVS[(key >> TEX_ENV_SHIFT) & 3]})")
    if key & ONE_ALPHA:
        parts.append("one-alpha")
    if key & PERSPECTIVE:
        parts.append("perspective")
    if key & SAMPLES_MASK:
        parts.append(f"msaa{4 << (((key >> SAMPLES_SHIFT) & 3) - 1)}" + ("-centre" if key & SAMPLES_AT_CENTRE else ""))
    return "+".join(parts)
