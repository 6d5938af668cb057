"""Tiled terrain: a grid of square tiles, each one geom with its own friction and roughness.

Why tiles: the paper's privileged parameters (friction μ, roughness) are properties of the patch
of ground under the feet, and the later vision work needs patches that look like what they are.

How per-robot variety works in a batch (``mujoco.batch`` shares one model among robots):

* **Roughness** is geometry. A heightfield cannot differ per simulation, so roughness comes from
  a fixed bank of heightfields built once per world (``roughness_levels`` x ``hfield_variants``);
  each rough tile is an hfield geom that references one of them, each flat tile is a box. A
  robot feels different roughness by where it spawns and walks.
* **Friction** is a geom parameter, expanded per robot (``Batch.expand('geom_friction')``), so
  every robot draws its own μ for every tile at every reset.

MuJoCo's contact takes the friction of the geom with the higher ``priority``. Tiles have
priority 1 and robot geoms 0, so the tile's μ governs the foot contact (tested by reading
``data.contact.friction`` back on every terrain type).

Roughness here is the peak-to-peak amplitude (m) of the height noise of a tile: smooth value
noise on a 0.1 m lattice, bilinearly interpolated onto the heightfield grid, with the surface
centred on z = 0 (the top of the flat tiles).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

TILE_PRIORITY = 1
# Heightfield sample spacing (m): the noise lattice's, so a finer grid would add triangles (more
# prisms under each foot) without adding roughness.
HFIELD_SPACING = 0.1
TERRAIN_CONTYPE, TERRAIN_CONAFFINITY = 0, 1


@dataclass(frozen=True)
class TerrainType:
    """A named kind of ground: its friction and its look."""

    name: str
    friction: float
    base_rgb: tuple[float, float, float]
    detail_rgb: tuple[float, float, float]
    pattern: str


# Friction defaults: the paper's Appendix C values for ice, gravel, brick and grass; pavement and
# dirt are ours, placed between them.
TERRAIN_TYPES: dict[str, TerrainType] = {
    t.name: t
    for t in (
        TerrainType("ice", 0.25, (0.78, 0.88, 0.95), (0.97, 0.99, 1.0), "cracks"),
        TerrainType("gravel", 1.17, (0.52, 0.50, 0.47), (0.30, 0.29, 0.27), "pebbles"),
        TerrainType("brick", 2.08, (0.62, 0.24, 0.16), (0.80, 0.78, 0.72), "bricks"),
        TerrainType("grass", 3.0, (0.22, 0.48, 0.16), (0.45, 0.70, 0.25), "blades"),
        TerrainType("pavement", 1.6, (0.36, 0.36, 0.38), (0.22, 0.22, 0.24), "slabs"),
        TerrainType("dirt", 0.8, (0.45, 0.32, 0.20), (0.30, 0.20, 0.12), "blotches"),
    )
}
TYPE_NAMES = tuple(TERRAIN_TYPES)


def terrain_type_index(name: str) -> int:
    """Index of a terrain type by name, with an error that lists the known names."""
    if name not in TERRAIN_TYPES:
        raise ValueError(f"unknown terrain type {name!r}; known types: {', '.join(TYPE_NAMES)}")
    return TYPE_NAMES.index(name)


@dataclass
class TileWorld:
    """The fixed part of a terrain world: tile grid, types (looks), roughness, heightfield bank.

    Row ``i`` runs along +y and column ``j`` along +x; tile ``(i, j)`` has flat id ``i*cols + j``
    and its centre at ``tile_centers[id]``. The world is centred on the origin.
    """

    rows: int
    cols: int
    tile_size: float
    types: np.ndarray  # (rows, cols) int, index into TYPE_NAMES
    roughness: np.ndarray  # (rows, cols) float, peak-to-peak height noise (m)
    hfield_levels: tuple[float, ...]  # roughness of each bank level (nonzero levels only)
    hfield_variants: int
    seed: int
    hfield_of_tile: np.ndarray = field(init=False)  # (rows, cols) int, -1 for a flat tile

    def __post_init__(self) -> None:
        rng = np.random.default_rng([self.seed, 1])
        self.hfield_of_tile = np.full((self.rows, self.cols), -1, dtype=int)
        for i in range(self.rows):
            for j in range(self.cols):
                r = self.roughness[i, j]
                if r > 0:
                    level = self.hfield_levels.index(float(r))
                    self.hfield_of_tile[i, j] = level * self.hfield_variants + int(rng.integers(self.hfield_variants))

    @property
    def num_tiles(self) -> int:
        return self.rows * self.cols

    @property
    def extent(self) -> tuple[float, float]:
        """Half-size of the tiled area along x and y (m)."""
        return self.cols * self.tile_size / 2, self.rows * self.tile_size / 2

    @property
    def tile_centers(self) -> np.ndarray:
        """(num_tiles, 2) xy centre of every tile, in flat-id order."""
        jj, ii = np.meshgrid(np.arange(self.cols), np.arange(self.rows))
        x = (jj.ravel() + 0.5) * self.tile_size - self.extent[0]
        y = (ii.ravel() + 0.5) * self.tile_size - self.extent[1]
        return np.stack([x, y], axis=1)

    def tile_at(self, xy: np.ndarray) -> np.ndarray:
        """Flat tile id under each xy point (..., 2); points outside clip to the border tile."""
        xy = np.asarray(xy)
        j = np.floor((xy[..., 0] + self.extent[0]) / self.tile_size).astype(int)
        i = np.floor((xy[..., 1] + self.extent[1]) / self.tile_size).astype(int)
        return np.clip(i, 0, self.rows - 1) * self.cols + np.clip(j, 0, self.cols - 1)

    def type_frictions(self) -> np.ndarray:
        """(num_tiles,) the default μ of each tile's terrain type."""
        mus = np.array([TERRAIN_TYPES[n].friction for n in TYPE_NAMES])
        return mus[self.types.ravel()]


def make_tile_world(
    rows: int = 16,
    cols: int = 16,
    tile_size: float = 2.0,
    roughness_levels: tuple[float, ...] | None = None,
    layout: list[list[str]] | np.ndarray | None = None,
    roughness: list[list[float]] | np.ndarray | None = None,
    hfield_variants: int = 2,
    seed: int = 0,
) -> TileWorld:
    """Build a world. ``layout`` (grid of type names) and ``roughness`` (grid of amplitudes)
    override the sampled ones; otherwise types and roughness are drawn from ``seed``.

    ``roughness_levels=None`` makes a flat world. Explicit roughness values must be levels.
    """
    if rows < 1 or cols < 1:
        raise ValueError(f"the tile grid needs at least 1x1 tiles, got {rows}x{cols}")
    if not tile_size > 0:
        raise ValueError(f"tile_size must be > 0 m, got {tile_size}")
    rng = np.random.default_rng([seed, 0])
    if layout is not None:
        names = np.asarray(layout, dtype=object)
        if names.ndim != 2:
            raise ValueError(f"layout must be a 2-D grid of type names, got shape {names.shape}")
        rows, cols = names.shape
        types = np.vectorize(terrain_type_index, otypes=[int])(names)
    else:
        types = rng.integers(len(TYPE_NAMES), size=(rows, cols))
    levels = tuple(sorted({float(x) for x in (roughness_levels or ()) if x > 0}))
    if any(x < 0 for x in (roughness_levels or ())):
        raise ValueError(f"roughness levels must be >= 0 m, got {roughness_levels}")
    if roughness is not None:
        rough = np.asarray(roughness, dtype=float)
        if rough.shape != (rows, cols):
            raise ValueError(f"roughness grid must be {rows}x{cols}, got shape {rough.shape}")
        if (rough < 0).any():
            raise ValueError("roughness values must be >= 0 m")
        levels = tuple(sorted(set(levels) | {float(x) for x in rough.ravel() if x > 0}))
    elif levels:
        choices = np.array((0.0, *levels))
        rough = choices[rng.integers(len(choices), size=(rows, cols))]
    else:
        rough = np.zeros((rows, cols))
    return TileWorld(rows, cols, tile_size, types, rough, levels, hfield_variants, seed)


def tile_geom_name(tile_id: int) -> str:
    return f"tile_{tile_id}"


def add_terrain(spec: mujoco.MjSpec, world: TileWorld, texture_variants: int = 3) -> list[str]:
    """Add textures, materials, the heightfield bank and one geom per tile; return geom names.

    Each terrain type gets ``texture_variants`` textures with the same pattern and different
    random detail, so that a tile's type cannot be read off a single colour.
    """
    for t_index, name in enumerate(TYPE_NAMES):
        for v in range(texture_variants):
            img = terrain_texture(TERRAIN_TYPES[name], seed=1000 * t_index + v)
            tex = spec.add_texture(
                name=f"tex_{name}_{v}",
                type=mujoco.mjtTexture.mjTEXTURE_2D,
                width=img.shape[1],
                height=img.shape[0],
                nchannel=3,
            )
            tex.data = img.tobytes()
            mat = spec.add_material(name=f"mat_{name}_{v}")
            mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = tex.name
            mat.specular = 0.3 if name == "ice" else 0.1
            mat.shininess = 0.5 if name == "ice" else 0.1

    half = world.tile_size / 2
    n_samples = int(round(world.tile_size / HFIELD_SPACING)) + 1
    for level_index, amplitude in enumerate(world.hfield_levels):
        for v in range(world.hfield_variants):
            data = roughness_heights(n_samples, world.tile_size, seed=(world.seed, level_index, v))
            spec.add_hfield(
                name=f"hfield_{level_index}_{v}",
                size=[half, half, amplitude, 0.1],
                nrow=n_samples,
                ncol=n_samples,
                userdata=data.ravel().tolist(),
            )

    rng = np.random.default_rng([world.seed, 2])
    names = []
    centers = world.tile_centers
    for tile_id in range(world.num_tiles):
        i, j = divmod(tile_id, world.cols)
        type_name = TYPE_NAMES[world.types[i, j]]
        material = f"mat_{type_name}_{int(rng.integers(texture_variants))}"
        hf = world.hfield_of_tile[i, j]
        geom = spec.worldbody.add_geom(name=tile_geom_name(tile_id), material=material)
        if hf < 0:
            geom.type = mujoco.mjtGeom.mjGEOM_BOX
            geom.size = [half, half, 0.1]
            geom.pos = [centers[tile_id, 0], centers[tile_id, 1], -0.1]
        else:
            level, v = divmod(int(hf), world.hfield_variants)
            geom.type = mujoco.mjtGeom.mjGEOM_HFIELD
            geom.hfieldname = f"hfield_{level}_{v}"
            geom.pos = [centers[tile_id, 0], centers[tile_id, 1], -world.roughness[i, j] / 2]
        geom.friction = [TERRAIN_TYPES[type_name].friction, 0.005, 0.0001]
        geom.priority = TILE_PRIORITY
        geom.contype = TERRAIN_CONTYPE
        geom.conaffinity = TERRAIN_CONAFFINITY
        geom.condim = 3
        names.append(geom.name)
    return names


def roughness_heights(n: int, size: float, seed: tuple[int, ...], cell: float = 0.1) -> np.ndarray:
    """(n, n) heights in [0, 1]: uniform noise on a ``cell`` lattice, bilinearly interpolated."""
    rng = np.random.default_rng(list(seed))
    m = int(round(size / cell)) + 1
    coarse = rng.uniform(size=(m, m))
    u = np.linspace(0, m - 1, n)
    i0 = np.clip(np.floor(u).astype(int), 0, m - 2)
    f = u - i0
    rows = coarse[i0] * (1 - f)[:, None] + coarse[i0 + 1] * f[:, None]
    out = rows[:, i0] * (1 - f)[None, :] + rows[:, i0 + 1] * f[None, :]
    return (out - out.min()) / max(out.max() - out.min(), 1e-9)


def _value_noise(rng: np.random.Generator, size: int, cells: int) -> np.ndarray:
    """Smooth noise in [0, 1] on a size x size image from a cells x cells random lattice."""
    coarse = rng.uniform(size=(cells + 1, cells + 1))
    u = np.linspace(0, cells, size, endpoint=False)
    i0 = np.floor(u).astype(int)
    f = u - i0
    f = f * f * (3 - 2 * f)
    rows = coarse[i0] * (1 - f)[:, None] + coarse[i0 + 1] * f[:, None]
    return rows[:, i0] * (1 - f)[None, :] + rows[:, i0 + 1] * f[None, :]


def terrain_texture(t: TerrainType, seed: int, size: int = 128) -> np.ndarray:
    """A procedural (size, size, 3) uint8 texture with the type's colours and pattern."""
    rng = np.random.default_rng(seed)
    base = np.array(t.base_rgb)
    detail = np.array(t.detail_rgb)
    yy, xx = np.mgrid[0:size, 0:size]
    low = _value_noise(rng, size, 4)
    mix = np.zeros((size, size))
    if t.pattern == "cracks":
        for _ in range(6):
            x0, y0, ang = rng.uniform(0, size), rng.uniform(0, size), rng.uniform(0, np.pi)
            d = np.abs((xx - x0) * np.sin(ang) - (yy - y0) * np.cos(ang))
            mix = np.maximum(mix, (d < 0.8) * rng.uniform(0.5, 1.0))
        mix = np.maximum(mix, 0.3 * low)
    elif t.pattern == "pebbles":
        mix = 0.3 * _value_noise(rng, size, 32)
        for _ in range(220):
            x0, y0, r = rng.uniform(0, size), rng.uniform(0, size), rng.uniform(1.5, 4.0)
            mix[(xx - x0) ** 2 + (yy - y0) ** 2 < r * r] = rng.uniform(0.2, 1.0)
    elif t.pattern == "bricks":
        bh, bw = size // 8, size // 4
        row = yy // bh
        col = (xx + (row % 2) * (bw // 2)) // bw
        jitter = rng.uniform(-0.15, 0.15, size=(9, 6))[row % 9, col % 6]
        mortar = ((yy % bh) < 2) | (((xx + (row % 2) * (bw // 2)) % bw) < 2)
        img = np.clip(base[None, None] * (1 + jitter[..., None] + 0.1 * (low[..., None] - 0.5)), 0, 1)
        img[mortar] = detail
        return (255 * img).astype(np.uint8)
    elif t.pattern == "blades":
        streak = _value_noise(rng, size, 48)
        streak = np.repeat(streak[::4], 4, axis=0)[:size]
        mix = np.clip(0.6 * streak + 0.4 * low, 0, 1)
    elif t.pattern == "slabs":
        mix = 0.5 * _value_noise(rng, size, 64) + 0.2 * low
        mix[(yy % (size // 2)) < 2] = 1.0
        mix[(xx % (size // 2)) < 2] = 1.0
    elif t.pattern == "blotches":
        mix = np.clip(1.4 * _value_noise(rng, size, 8) - 0.3, 0, 1)
        mix = np.maximum(mix, (rng.uniform(size=(size, size)) > 0.985) * 1.0)
    img = base[None, None] * (1 - mix[..., None]) + detail[None, None] * mix[..., None]
    img *= 0.9 + 0.2 * low[..., None]
    return (255 * np.clip(img, 0, 1)).astype(np.uint8)
